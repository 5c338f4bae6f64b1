package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * The fused composite loop where rays are at their edges: samples outside the volume (SCENE.md lets the last
 * sample lie up to 1e-6·step beyond the exit; rays traced from outside), the deferred shading of per-sample
 * gradients with a background that shows through, a normal exactly perpendicular to the light, and a ray whose
 * opacity reaches the early-termination threshold exactly. The truths: the general loop (within the fast path's
 * 1e-5) and closed forms.
 */
class TrilinearCompositeRayEdgeTest {
    private static final double TOLERANCE = 1e-5;
    private static final TransferFunction RAMP = tf(point(0, 0, 0, 0, 0), point(60, 0.2, 0.3, 0.9, 0.1),
            point(150, 0.9, 0.6, 0.2, 0.5), point(255, 1, 1, 1, 0.8));

    private static Frame frame(Volume v, Scene s, RenderOptions options) {
        Frame f = new FramePreparation(v).frame(s, options);
        assertTrue(TrilinearCompositeRay.applies(f), "the fused loop applies");
        return f;
    }

    @Test
    void raysThatStartOrEndOutsideTheVolumeGiveTheGeneralLoopsColours() {
        Random random = new Random(19);
        Volume narrow = bytes(21, 17, 13, (i, j, k) -> random.nextInt(4) == 0 ? random.nextInt(256) : 30 + random.nextInt(20));
        Volume wide = shorts(21, 17, 13, (i, j, k) -> random.nextInt(4) == 0 ? random.nextInt(65536) : 9000);
        double[] a = new double[3];
        double[] b = new double[3];
        for (Volume v : new Volume[] {narrow, wide}) {
            double top = v.max();
            TransferFunction f = tf(point(0, 0, 0, 0, 0), point(0.2 * top, 0, 0, 0, 0), point(0.5 * top, 0.9, 0.6, 0.2, 0.4),
                    point(top, 1, 1, 1, 0.7));
            for (Shading shading : new Shading[] {Shading.NONE, Shading.of(ShadingModel.PHONG)}) {
                Frame frame = frame(v, scene(Mode.COMPOSITE, 4, 4).transferFunction(f).shading(shading)
                        .background(new Color3(0.2, 0.3, 0.4)).build(), exact());
                TrilinearCompositeRay fused = new TrilinearCompositeRay(frame);
                CompositeRay general = new CompositeRay(frame);
                double[] max = {20, 16, 12};
                for (int trial = 0; trial < 300; trial++) {
                    // a chord from a point near one face to a point near another, both up to a voxel outside, or
                    // hanging over by a hair (1e-7 voxel) as SCENE.md's last sample may
                    double[] from = new double[3];
                    double[] to = new double[3];
                    int axis = trial % 3;
                    for (int i = 0; i < 3; i++) {
                        from[i] = random.nextDouble() * max[i];
                        to[i] = random.nextDouble() * max[i];
                    }
                    double over = trial % 2 == 0 ? 1e-7 : random.nextDouble();
                    from[axis] = trial % 4 < 2 ? -over : max[axis] + over;
                    to[axis] = trial % 4 < 2 ? max[axis] + over : -over;
                    int count = 10 + random.nextInt(60);
                    double dx = (to[0] - from[0]) / (count - 1);
                    double dy = (to[1] - from[1]) / (count - 1);
                    double dz = (to[2] - from[2]) / (count - 1);
                    general.trace(from[0], from[1], from[2], dx, dy, dz, count, a);
                    fused.trace(from[0], from[1], from[2], dx, dy, dz, count, b);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(a[c], b[c], TOLERANCE, v + " " + shading.model() + " trial " + trial + " channel " + c);
                    }
                }
            }
        }
    }

    @Test
    void deferredShadingLetsTheBackgroundThroughAsTheGeneralLoopDoes() {
        Random random = new Random(23);
        Volume v = bytes(24, 20, 18, (i, j, k) -> (int) (127 + 120 * Math.sin(0.5 * i + random.nextDouble()) * Math.cos(0.4 * j + 0.3 * k)));
        Color3 background = new Color3(0.9, 0.6, 0.3);
        for (ShadingModel model : new ShadingModel[] {ShadingModel.PHONG, ShadingModel.BLINN, ShadingModel.SCHLICK}) {
            for (double stop : new double[] {1, RenderOptions.DEFAULT_EARLY_TERMINATION}) {
                Scene s = scene(Mode.COMPOSITE, 20, 18).view(new View(40, -25, 15, 1.1, 0, 0)).transferFunction(RAMP)
                        .shading(Shading.of(model)).background(background).step(0.8).build();
                RenderOptions perSample = exact().withGradientStorage(GradientStorage.PER_SAMPLE).withEarlyTermination(stop);
                Frame frame = frame(v, s, perSample);
                int shown = RaycastRendererFixtures.compareEveryPixel(frame, new RayTracer(frame, new CompositeRay(frame)),
                        new RayTracer(frame, new TrilinearCompositeRay(frame)),
                        (expected, actual, where) -> assertEquals(expected, actual, TOLERANCE, model + " stop " + stop + where));
                assertTrue(shown > 50, "shown " + shown);
            }
        }
    }

    @Test
    void aNormalPerpendicularToTheLightIsShadedNotLeftUnshadedInEveryLoop() {
        // a ramp along x seen down −z: N·L = 0 exactly, so Phong leaves ka·c and no specular, with the gradients
        // stored, per sample (deferred) and in the general loop; opacity is unchanged
        Volume ramp = bytes(20, 4, 4, (i, j, k) -> 2 * i + 50);
        TransferFunction flat = tf(point(0, 1, 0.5, 0.25, 0.3), point(255, 1, 0.5, 0.25, 0.3));
        Shading phong = new Shading(ShadingModel.PHONG, 0.25, 0.7, 0.2, 10);
        Scene plain = scene(Mode.COMPOSITE, 7, 7).transferFunction(flat).step(1.0).build();
        Scene shaded = plain.toBuilder().shading(phong).build();
        int centre = 3 * (3 * 7 + 3);
        double[] unshaded = new RaycastRenderer(ramp).renderColors(plain, exact());
        for (RenderOptions options : new RenderOptions[] {exact(), exact().withGradientStorage(GradientStorage.PER_SAMPLE),
                exact().withCompositeFastPath(false)}) {
            double[] c = new RaycastRenderer(ramp).renderColors(shaded, options);
            for (int ch = 0; ch < 3; ch++) {
                assertEquals(0.25 * unshaded[centre + ch], c[centre + ch], 1e-6, options + " channel " + ch);
            }
        }
    }

    @Test
    void aRayStopsAtTheSampleWhoseOpacityReachesTheThresholdExactly() {
        // α' = 1/2 per sample (p = 1): after two samples A = 3/4 exactly, the threshold; the third is not composited.
        // One corner voxel of 0 gives the volume a range (else there is no table, and no fused loop); the centre ray
        // (x = y = 1) reads only the cells of x, y ≥ 1
        Volume slab = bytes(3, 3, 11, (i, j, k) -> i + j + k == 0 ? 0 : 100);
        TransferFunction half = tf(point(0, 1, 0.5, 0.25, 0.5), point(255, 1, 0.5, 0.25, 0.5));
        Color3 bg = new Color3(0.2, 0.4, 0.8);
        Scene s = scene(Mode.COMPOSITE, 3, 3).transferFunction(half).step(1.0).background(bg).build();
        double[] expected = {0.75 * 1 + 0.25 * 0.2, 0.75 * 0.5 + 0.25 * 0.4, 0.75 * 0.25 + 0.25 * 0.8};
        RenderOptions stop = exact().withEarlyTermination(0.75);
        assertTrue(TrilinearCompositeRay.applies(new FramePreparation(slab).frame(s, stop)));
        for (RenderOptions options : new RenderOptions[] {stop, stop.withCompositeFastPath(false)}) {
            for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST}) {
                double[] c = new RaycastRenderer(slab).renderColors(s.toBuilder().interpolation(filter).build(), options);
                for (int ch = 0; ch < 3; ch++) {
                    assertEquals(expected[ch], c[3 * 4 + ch], 1e-12, filter + " fast " + options.compositeFastPath() + " channel " + ch);
                }
            }
        }
    }
}
