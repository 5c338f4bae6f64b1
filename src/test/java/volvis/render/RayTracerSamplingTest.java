package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import java.math.BigDecimal;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * The samples of a ray (SCENE.md): t0 + k·step for k = 0, 1, … while k·step ≤ (t1 − t0) + 1e-6·step, counted here
 * by brute force in exact decimal arithmetic; and the ray function each mode's frame traces with.
 */
class RayTracerSamplingTest {
    /** The number of k ≥ 0 with k·step ≤ length + 1e-6·step, in exact arithmetic on the given doubles. */
    private static long bruteForceCount(double length, double step) {
        BigDecimal s = new BigDecimal(step);
        BigDecimal limit = new BigDecimal(length).add(new BigDecimal(1e-6).multiply(s));
        // from a little below the estimate, the largest k with k·step ≤ limit, each comparison exact
        long k = Math.max(0, (long) (length / step) - 3);
        while (s.multiply(BigDecimal.valueOf(k + 1)).compareTo(limit) <= 0) {
            k++;
        }
        return k + 1;
    }

    @Test
    void sampleCountsFollowTheRuleAtAndAroundWholeMultiplesOfTheStep() {
        double[] steps = {1, 0.5, 0.1, 0.3, 0.7, 1.3, 2.5, 1e-3};
        for (double step : steps) {
            for (int m = 0; m <= 40; m++) {
                double whole = m * step;
                for (double length : new double[] {whole, Math.nextUp(whole), Math.nextDown(Math.max(whole, Double.MIN_VALUE)),
                        whole + 0.4e-6 * step, whole + 2e-6 * step, Math.max(0, whole - 2e-6 * step), whole + 0.5 * step}) {
                    if (length < 0) {
                        continue;
                    }
                    assertEquals(bruteForceCount(length, step), RayTracer.sampleCount(length, step),
                            "length " + length + " step " + step);
                }
            }
        }
        Random random = new Random(4);
        for (int n = 0; n < 2000; n++) {
            double step = 0.01 + random.nextDouble() * 3;
            double length = random.nextDouble() * 60;
            assertEquals(bruteForceCount(length, step), RayTracer.sampleCount(length, step), "length " + length + " step " + step);
        }
        assertEquals(1, RayTracer.sampleCount(0, 0.5), "a ray touching an edge has its one sample");
        assertThrows(IllegalArgumentException.class, () -> RayTracer.sampleCount(1e10, 1e-3));
    }

    /** The rule in the arithmetic the renderer works in: the k ≥ 0 with fl(k·step) ≤ fl(length + fl(1e-6·step)). */
    private static long doubleCount(double length, double step) {
        double limit = length + 1e-6 * step;
        long k = Math.max(0, (long) (limit / step) - 3);
        while ((k + 1) * step <= limit) {
            k++;
        }
        return k + 1;
    }

    @Test
    void sampleCountsAtTheRoundingEdgesOfTheRule() {
        // lengths a hair below a whole number of steps: limit / step rounds to the other side of a whole number
        // (the first estimate is one too high or one too low), or a sample lands exactly on the limit
        double[][] edges = {{109.63046960309036, 2.068499465501695}, {952.2280559224737, 2.5597528453823295},
                {430.34861657406196, 1.6615776765854815}, {1400.5298052952717, 3.581917669762633},
                {131.9913670383102, 0.3557718797684153}, {38.4549783946205, 1.3260337834708373},
                {9.0999999, 0.1}, {33.8999999, 0.1}, {19.06543265639465, 0.35306357424922635}, {340.9782992166288, 1.3749125023852473}};
        for (double[] e : edges) {
            assertEquals(doubleCount(e[0], e[1]), RayTracer.sampleCount(e[0], e[1]), e[0] + " / " + e[1]);
            assertTrue(Math.abs(doubleCount(e[0], e[1]) - (Math.floor((e[0] + 1e-6 * e[1]) / e[1]) + 1)) == 1
                    || (doubleCount(e[0], e[1]) - 1) * e[1] == e[0] + 1e-6 * e[1], "an edge case: " + e[0] + " / " + e[1]);
        }
        assertEquals(92, RayTracer.sampleCount(9.0999999, 0.1), "k = 91 lands on the limit 9.1 exactly");
        // the largest count an int holds, and one more
        assertEquals(Integer.MAX_VALUE, RayTracer.sampleCount(Integer.MAX_VALUE - 1, 1));
        assertThrows(IllegalArgumentException.class, () -> RayTracer.sampleCount(Integer.MAX_VALUE, 1));
    }

    /** f = i + 2j + 3k on 9 × 7 × 5 voxels: trilinear reproduces it, so every sample's value is known. */
    private static final Volume LINEAR = bytes(9, 7, 5, (i, j, k) -> i + 2 * j + 3 * k);
    private static final double[] SPACING = {0.5, 2, 1.25};

    /** f at the physical point p with the anisotropic spacing: voxel coordinates are p / spacing. */
    private static double linear(double[] p) {
        return p[0] / SPACING[0] + 2 * p[1] / SPACING[1] + 3 * p[2] / SPACING[2];
    }

    @Test
    void theSlicerSamplesThePlanePointInVoxelCoordinatesOfTheScenesSpacing() {
        View view = new View(20, 35, 10, 0.8, 0.3, -0.2);
        Scene s = scene(Mode.SLICER, 15, 13).view(view).spacing(SPACING).background(new Color3(0, 1, 0)).build();
        double[] colors = new RaycastRenderer(LINEAR).renderColors(s, exact());
        Camera camera = new Camera(view, new double[] {4, 12, 5}, 15, 13);
        double[] p = new double[3];
        int inside = 0;
        for (int py = 0; py < 13; py++) {
            for (int px = 0; px < 15; px++) {
                camera.worldFromImage(px + 0.5, py + 0.5, p);
                int o = 3 * (py * 15 + px);
                if (camera.contains(p[0], p[1], p[2])) {
                    inside++;
                    assertEquals(linear(p) / LINEAR.max(), colors[o], 1e-12, "pixel " + px + "," + py);
                } else {
                    assertEquals(1, colors[o + 1], 0, "background");
                }
            }
        }
        assertTrue(inside > 20 && inside < 15 * 13, "inside " + inside);
    }

    @Test
    void mipRaysRunFromTheEntryPointInStepsOfTheScenesSpacing() {
        // along a ray the linear field is largest at its first or its last sample
        double step = 0.37;
        for (View view : new View[] {new View(30, 25, 0, 1, 0, 0), new View(-120, -40, 75, 1.2, 0.5, 0.3)}) {
            Scene s = scene(Mode.MIP, 13, 11).view(view).spacing(SPACING).step(step).build();
            double[] colors = new RaycastRenderer(LINEAR).renderColors(s, exact());
            double[] extent = {4, 12, 5};
            Camera camera = new Camera(view, extent, 13, 11);
            double[] w = camera.w();
            double[] p = new double[3];
            int hits = 0;
            for (int py = 0; py < 11; py++) {
                for (int px = 0; px < 13; px++) {
                    camera.worldFromImage(px + 0.5, py + 0.5, p);
                    double t0 = Double.NEGATIVE_INFINITY;
                    double t1 = Double.POSITIVE_INFINITY;
                    for (int i = 0; i < 3; i++) {
                        double a = (0 - p[i]) / -w[i];
                        double b = (extent[i] - p[i]) / -w[i];
                        t0 = Math.max(t0, Math.min(a, b));
                        t1 = Math.min(t1, Math.max(a, b));
                    }
                    if (!(t0 < t1 - 1e-9)) {
                        continue;
                    }
                    hits++;
                    long count = bruteForceCount(t1 - t0, step);
                    double[] first = new double[3];
                    double[] last = new double[3];
                    for (int i = 0; i < 3; i++) {
                        first[i] = p[i] - t0 * w[i];
                        last[i] = first[i] - (count - 1) * step * w[i];
                    }
                    double expected = Math.max(linear(first), linear(last)) / LINEAR.max();
                    assertEquals(expected, colors[3 * (py * 13 + px)], 1e-9, view + " pixel " + px + "," + py);
                }
            }
            assertTrue(hits > 20, "hits " + hits);
        }
    }

    @Test
    void aZeroDirectionHasNoFiniteSpan() {
        double[] t = new double[2];
        assertEquals(false, Camera.intersectBox(1, 1, 1, 0, 0, 0, 2, 2, 2, t), "a point is not a ray");
        assertEquals(false, Camera.intersectBox(0, 1, 2, 0, 0, 0, 2, 2, 2, t), "also on the faces");
    }

    @Test
    void everyModesRayFunctionIsTheOneItsNeedsCreate() {
        Volume v = bytes(4, 4, 4, (i, j, k) -> i * 10 + j + k);
        for (Mode mode : Mode.values()) {
            Scene s = scene(mode, 4, 4).interpolation(Filter.TRILINEAR).levoy(new LevoySettings(20, 1, 0.5, Color3.WHITE))
                    .kniss(new KnissSettings(20, 5, 0, 100, 0.5, Color3.WHITE)).build();
            RayFunction f = RayFunction.create(new FramePreparation(v).frame(s, exact()));
            Class<?> expected = switch (mode) {
                case SLICER -> SlicerRay.class;
                case MIP -> MipRay.class;
                case LMIP -> LmipRay.class;
                case COMPOSITE -> TrilinearCompositeRay.class;
                case ISOSURFACE -> IsosurfaceRay.class;
                case LEVOY -> LevoyRay.class;
                case KNISS -> KnissRay.class;
            };
            assertEquals(expected, f.getClass(), mode.key());
            assertEquals(mode == Mode.SLICER, f.samplesPlane(), mode.key());
        }
        // composite's general loop where the fast one does not apply: the loop turned off, a nearest filter
        Scene composite = scene(Mode.COMPOSITE, 4, 4).build();
        assertEquals(CompositeRay.class, RayFunction.create(new FramePreparation(v).frame(composite,
                exact().withCompositeFastPath(false))).getClass());
        assertEquals(CompositeRay.class, RayFunction.create(new FramePreparation(v).frame(
                composite.toBuilder().interpolation(Filter.NEAREST).build(), exact())).getClass());
    }
}
