package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.volume.Filter;
import volvis.volume.OnTheFlyGradients;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * The fused loop on a volume one voxel thick along one axis. The renderer refuses such volumes (SCENE.md: two
 * voxels or more per axis), but the loop is written for them (its cells are then not whole: no x + 1, y + 1 or
 * z + 1 to read along that axis, the limit there is 0), and a frame made by hand reaches it. The truth: every
 * sample taken by brute force with the volume's own trilinear sampler (clamp to edge), a linear transfer function
 * evaluated here with the step equal to the spacing (α' = α), composited front to back as SCENE.md writes it.
 * With shading, the general loop over the same frame.
 */
class TrilinearCompositeRayThinVolumeTest {
    private static final Color3 BACKGROUND = new Color3(0.3, 0.2, 0.1);

    private static List<Volume> thinVolumes() {
        Random random = new Random(5);
        List<Volume> volumes = new ArrayList<>();
        int[][] dims = {{1, 5, 6}, {5, 1, 6}, {5, 6, 1}};
        for (int[] d : dims) {
            volumes.add(bytes(d[0], d[1], d[2], (i, j, k) -> random.nextInt(256)));
            volumes.add(shorts(d[0], d[1], d[2], (i, j, k) -> random.nextInt(65536)));
        }
        return volumes;
    }

    /**
     * Linear over the whole table: its two points lie 1000 beyond the voxel range, so no table interval holds a
     * kink of the TF and the table interpolates it exactly (to float rounding).
     */
    private static TransferFunction linear(Volume v) {
        return tf(point(v.min() - 1000, 0.1, 0.9, 0.3, 0.05), point(v.max() + 1000, 0.9, 0.2, 0.6, 0.45));
    }

    /** The linear TF's colour and opacity at value s, exactly. */
    private static double[] exactTf(Volume v, double s) {
        double t = (s - v.min() + 1000) / (v.max() - v.min() + 2000);
        return new double[] {0.1 + t * 0.8, 0.9 - t * 0.7, 0.3 + t * 0.3, 0.05 + t * 0.4};
    }

    private static Frame frame(Volume v, Shading shading, boolean stored) {
        Scene s = scene(Mode.COMPOSITE, 4, 4).transferFunction(linear(v)).shading(shading).background(BACKGROUND)
                .step(1.0).build();
        TransferTable table = TransferTable.build(s.effectiveTransferFunction(v), v.min(), v.max(), 1.0);
        assertTrue(table.tabulated());
        Frame frame = shading.enabled()
                ? new Frame(s, exact(), v, table, stored ? v.gradients() : new OnTheFlyGradients(v), 0, null)
                : new Frame(s, exact(), v, table);
        assertTrue(TrilinearCompositeRay.applies(frame), "the fused loop takes it");
        assertEquals(1, frame.opacityExponent, 0);
        return frame;
    }

    /** A random chord across the volume's box, from up to half a voxel outside to up to half a voxel outside. */
    private static double[] chord(Volume v, Random random) {
        double[] from = new double[3];
        double[] to = new double[3];
        for (int a = 0; a < 3; a++) {
            double max = v.dims()[a] - 1;
            from[a] = -0.5 + random.nextDouble() * (max + 1);
            to[a] = -0.5 + random.nextDouble() * (max + 1);
        }
        return new double[] {from[0], from[1], from[2], to[0], to[1], to[2]};
    }

    @Test
    void unshadedRaysGiveTheBruteForceComposite() {
        Random random = new Random(11);
        double[] rgb = new double[3];
        for (Volume v : thinVolumes()) {
            Sampler truth = Sampler.of(Filter.TRILINEAR, v);
            TrilinearCompositeRay fused = new TrilinearCompositeRay(frame(v, Shading.NONE, true));
            for (int trial = 0; trial < 120; trial++) {
                double[] c = chord(v, random);
                int count = 2 + random.nextInt(12);
                double dx = (c[3] - c[0]) / (count - 1);
                double dy = (c[4] - c[1]) / (count - 1);
                double dz = (c[5] - c[2]) / (count - 1);
                double r = 0;
                double g = 0;
                double b = 0;
                double a = 0;
                for (int k = 0; k < count; k++) {
                    double[] q = exactTf(v, truth.sample(c[0] + k * dx, c[1] + k * dy, c[2] + k * dz));
                    r += (1 - a) * q[3] * q[0];
                    g += (1 - a) * q[3] * q[1];
                    b += (1 - a) * q[3] * q[2];
                    a += (1 - a) * q[3];
                }
                fused.trace(c[0], c[1], c[2], dx, dy, dz, count, rgb);
                String what = v + " " + java.util.Arrays.toString(v.dims()) + " trial " + trial;
                assertEquals(r + (1 - a) * BACKGROUND.r(), rgb[0], 1e-5, what);
                assertEquals(g + (1 - a) * BACKGROUND.g(), rgb[1], 1e-5, what);
                assertEquals(b + (1 - a) * BACKGROUND.b(), rgb[2], 1e-5, what);
            }
        }
    }

    @Test
    void shadedRaysGiveTheGeneralLoopsColours() {
        Random random = new Random(12);
        double[] expected = new double[3];
        double[] actual = new double[3];
        for (Volume v : thinVolumes()) {
            for (ShadingModel model : new ShadingModel[] {ShadingModel.PHONG, ShadingModel.GOOCH}) {
                for (boolean stored : new boolean[] {true, false}) {
                    Frame frame = frame(v, Shading.of(model), stored);
                    TrilinearCompositeRay fused = new TrilinearCompositeRay(frame);
                    CompositeRay general = new CompositeRay(frame);
                    for (int trial = 0; trial < 60; trial++) {
                        double[] c = chord(v, random);
                        int count = 2 + random.nextInt(12);
                        double dx = (c[3] - c[0]) / (count - 1);
                        double dy = (c[4] - c[1]) / (count - 1);
                        double dz = (c[5] - c[2]) / (count - 1);
                        general.trace(c[0], c[1], c[2], dx, dy, dz, count, expected);
                        fused.trace(c[0], c[1], c[2], dx, dy, dz, count, actual);
                        for (int ch = 0; ch < 3; ch++) {
                            assertEquals(expected[ch], actual[ch], 1e-5, v + " " + java.util.Arrays.toString(v.dims()) + " "
                                    + model + " stored " + stored + " trial " + trial + " channel " + ch);
                        }
                    }
                }
            }
        }
    }

    @Test
    void framesThatSkipEmptySpaceGiveTheGeneralLoopsColours() {
        // a TF transparent over the lower half of the range: bricks and cells of every kind (invisible, mixed,
        // dense), unshaded and shaded with stored gradients (read directly in dense bricks) and per sample
        Random random = new Random(13);
        double[] expected = new double[3];
        double[] actual = new double[3];
        int visible = 0;
        for (Volume v : thinVolumes()) {
            double mid = (v.min() + v.max()) / 2;
            TransferFunction half = tf(point(v.min(), 0, 0, 0, 0), point(mid, 0.2, 0.4, 0.9, 0),
                    point(v.max(), 0.9, 0.6, 0.1, 0.8));
            for (ShadingModel model : new ShadingModel[] {ShadingModel.NONE, ShadingModel.PHONG}) {
                for (boolean stored : new boolean[] {true, false}) {
                    Scene s = scene(Mode.COMPOSITE, 4, 4).transferFunction(half).shading(Shading.of(model))
                            .background(BACKGROUND).step(1.0).build();
                    TransferTable table = TransferTable.build(s.effectiveTransferFunction(v), v.min(), v.max(), 1.0);
                    EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR).visibleWhereOpaque(table);
                    Frame frame = new Frame(s, exact(), v, table, model == ShadingModel.NONE ? null
                            : stored ? v.gradients() : new OnTheFlyGradients(v), 0, space);
                    assertTrue(TrilinearCompositeRay.applies(frame), "the fused loop takes it");
                    TrilinearCompositeRay fused = new TrilinearCompositeRay(frame);
                    CompositeRay general = new CompositeRay(frame);
                    for (int trial = 0; trial < 60; trial++) {
                        double[] c = chord(v, random);
                        int count = 2 + random.nextInt(12);
                        double dx = (c[3] - c[0]) / (count - 1);
                        double dy = (c[4] - c[1]) / (count - 1);
                        double dz = (c[5] - c[2]) / (count - 1);
                        general.trace(c[0], c[1], c[2], dx, dy, dz, count, expected);
                        fused.trace(c[0], c[1], c[2], dx, dy, dz, count, actual);
                        visible += expected[0] != BACKGROUND.r() ? 1 : 0;
                        for (int ch = 0; ch < 3; ch++) {
                            assertEquals(expected[ch], actual[ch], 1e-5, v + " " + java.util.Arrays.toString(v.dims()) + " "
                                    + model + " stored " + stored + " trial " + trial + " channel " + ch);
                        }
                    }
                }
            }
        }
        assertTrue(visible > 500, "visible rays " + visible);
    }
}
