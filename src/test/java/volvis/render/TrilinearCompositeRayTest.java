package volvis.render;

import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import volvis.volume.Filter;
import volvis.volume.GradientField;
import volvis.volume.OnTheFlyGradients;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * The fused composite loop against the general one ({@link CompositeRay} over {@link VoxelCursor}), ray by
 * ray on the same frame: every channel within {@link #TOLERANCE}, with and without shading (every model,
 * stored and per-sample gradients), skipping, early termination, on real and synthetic volumes.
 */
class TrilinearCompositeRayTest {
    private static final Path DATA = Path.of("..", "shared", "datasets", "real");

    /**
     * 1/400 of an output level. The fused loop interpolates values in fixed point (weights exact to 2^-23, so a
     * value is off by at most its cell's corner range · 3·2^-23) where the general loop works in double; the
     * largest difference seen here is 1.5e-6. A sample read from the wrong cell, or a weight or an interval
     * off by one, moves a channel by far more.
     */
    private static final double TOLERANCE = 1e-5;

    private double differenceSum;
    private long channels;

    @Test
    void equalsTheGeneralLoopOnSyntheticVolumes() {
        Random random = new Random(42);
        List<Volume> volumes = List.of(
                RaycastRendererFixtures.bytes(23, 17, 11, (i, j, k) -> random.nextInt(3) == 0 ? random.nextInt(256) : 90),
                RaycastRendererFixtures.shorts(19, 2, 14, (i, j, k) -> (i * 977 + j * 3001 + k * k * 211) % 4096),
                // the full 16-bit range between neighbours: the fixed-point products' largest case
                RaycastRendererFixtures.shorts(13, 12, 11, (i, j, k) -> ((i + j + k) & 1) == 0 ? 0 : 65535),
                RaycastRendererFixtures.bytes(30, 30, 30, (i, j, k) -> {
                    double r = Math.sqrt((i - 14.5) * (i - 14.5) + (j - 15) * (j - 15) + (k - 13) * (k - 13));
                    return r < 11 ? 200 : (r < 13 ? 120 : 0);
                }));
        int compared = 0;
        for (Volume v : volumes) {
            compared += compareOn(v, random, 6, 36);
        }
        assertTrue(compared > 20000, "too few visible rays compared: " + compared);
        // no drift either: on average the two loops agree far below the tolerance (truncated weights, biased
        // towards each cell's lower corner, failed this on the full-range 16-bit volume)
        assertTrue(differenceSum / channels < 1e-8, "mean difference " + differenceSum / channels);
        // both paths of the loop ran: bricks read per sample (dense) and per kept cell (mixed)
        assertTrue(denseBricks > 0 && mixedBricks > 0, "dense " + denseBricks + ", mixed " + mixedBricks);
    }

    @Test
    @Tag("slow") // real data: left out of the mutation run (see .ci/mutation)
    void equalsTheGeneralLoopOnRealVolumes() throws IOException {
        Path ct = DATA.resolve("ct_vtk_headsq_64x64x93_uint16.fld");
        Path chest = DATA.resolve("ct_lidc2_chest_256x256x133_uint8.fld");
        Assumptions.assumeTrue(Files.isRegularFile(ct) && Files.isRegularFile(chest), "shared datasets absent");
        Random random = new Random(7);
        compareOn(VolumeIO.read(ct), random, 6, 40);
        compareOn(VolumeIO.read(chest).withSpacing(new double[] {1.40625, 1.40625, 2.5}), random, 4, 40);
    }

    @Test
    void takesOnlyTheFramesItRendersExactly() {
        Volume v = RaycastRendererFixtures.bytes(8, 8, 8, (i, j, k) -> i * 30);
        TransferFunction t = tf(point(0, 0, 0, 0, 0), point(255, 1, 1, 1, 0.5));
        Scene base = scene(Mode.COMPOSITE, 8, 8).transferFunction(t).build();
        RenderOptions options = RenderOptions.full();
        assertTrue(TrilinearCompositeRay.applies(frame(base, options, v, null, true)));
        assertFalse(TrilinearCompositeRay.applies(frame(base, options.withCompositingOrder(CompositingOrder.BACK_TO_FRONT),
                v, null, true)), "back to front");
        for (Filter f : new Filter[] {Filter.NEAREST, Filter.TRICUBIC, Filter.BSPLINE}) {
            Scene s = base.toBuilder().interpolation(f).build();
            assertFalse(TrilinearCompositeRay.applies(frame(s, options, v, null, true)), f.toString());
        }
        assertFalse(TrilinearCompositeRay.applies(frame(base.toBuilder().mode(Mode.MIP).build(), options, v, null, true)));
    }

    @Test
    void itsPrimerSkipsNothingAndGivesTheSameColours() {
        // a ball in air: the bricks at the faces are invisible, where the priming rays start
        Volume v = RaycastRendererFixtures.bytes(40, 36, 32, (i, j, k) -> {
            double r = Math.sqrt((i - 20) * (i - 20) + (j - 17.5) * (j - 17.5) + (k - 16) * (k - 16));
            return r < 12 ? (int) (250 - 12 * r) : 0;
        });
        TransferFunction t = tf(point(0, 0, 0, 0, 0), point(60, 0, 0, 0, 0), point(100, 0.8, 0.5, 0.2, 0.05),
                point(250, 1, 1, 1, 0.6));
        Scene s = scene(Mode.COMPOSITE, 40, 40).view(new View(33, 21, 0, 1, 0, 0)).transferFunction(t)
                .shading(Shading.of(ShadingModel.PHONG)).step(0.5).build();
        Frame frame = frame(s, RenderOptions.full(), v, v.gradients(), true);
        assertTrue(frame.emptySpace.invisibleCount() > 0, "the test needs bricks to skip");
        TrilinearCompositeRay fused = new TrilinearCompositeRay(frame);
        RayFunction primer = fused.primer();
        assertTrue(primer != fused && primer instanceof TrilinearCompositeRay, "a loop of its own");
        assertTrue(primer.primer() == primer, "without skipping it primes itself");
        // the same colours (dense bricks read the stored gradients in float, the primer in double: rounding)
        int visible = RaycastRendererFixtures.compareEveryPixel(frame, new RayTracer(frame, fused),
                new RayTracer(frame, primer), (expected, actual, where) -> assertEquals(expected, actual, TOLERANCE, where));
        assertTrue(visible > 150, "visible pixels: " + visible);
    }

    @Test
    void deferredShadingStopsWhereTheGeneralLoopStops() {
        // opaque noisy tissue: with per-sample gradients every Lit model defers each shaded sample; at the default
        // stop and at 0.9 the rays end early (T ≤ 1/512 after a few dozen samples), without early termination
        // (1) they run out of samples, so a sample lost, composited twice or after the stop would show; a
        // threshold under 2^-54 (1 − it rounds to 1) must not let the null sample before a ray's first stop it
        Random random = new Random(3);
        Volume v = RaycastRendererFixtures.shorts(28, 24, 20, (i, j, k) -> 900 + random.nextInt(400));
        TransferFunction t = tf(point(0, 0, 0, 0, 0), point(800, 0.9, 0.5, 0.4, 0.3), point(1400, 1, 1, 1, 0.6));
        int compared = 0;
        for (ShadingModel model : new ShadingModel[] {ShadingModel.PHONG, ShadingModel.BLINN, ShadingModel.SCHLICK}) {
            Scene s = scene(Mode.COMPOSITE, 32, 32).view(new View(25, 15, 0, 1, 0, 0)).transferFunction(t)
                    .shading(Shading.of(model)).step(0.5).build();
            for (double stop : new double[] {RenderOptions.DEFAULT_EARLY_TERMINATION, 0.9, 1, 0x1p-60}) {
                Frame frame = frame(s, RenderOptions.full().withEarlyTermination(stop), v, new OnTheFlyGradients(v), true);
                compared += compareRays(frame, model + " stop " + stop);
                // the priming loop defers too
                TrilinearCompositeRay fused = new TrilinearCompositeRay(frame);
                RaycastRendererFixtures.compareEveryPixel(frame, new RayTracer(frame, new CompositeRay(frame)),
                        new RayTracer(frame, fused.primer()),
                        (expected, actual, where) -> assertEquals(expected, actual, TOLERANCE, "primer " + model + where));
            }
        }
        assertTrue(compared > 2000, "visible rays: " + compared);
    }

    /** Compares both loops on random scenes over {@code v}; returns the number of rays that hit something visible. */
    private int compareOn(Volume v, Random random, int trials, int size) {
        ShadingModel[] models = ShadingModel.values();
        int visible = 0;
        for (int trial = 0; trial < trials; trial++) {
            double lo = v.min();
            double range = v.max() - v.min();
            double a = lo + random.nextDouble() * 0.6 * range;
            double w = (0.02 + random.nextDouble() * 0.3) * range;
            TransferFunction t = tf(point(lo, 0, 0, 0, 0), point(a, 0.3, 0.2, 0.1, 0),
                    point(a + w, random.nextDouble(), random.nextDouble(), 1, 0.05 + 0.9 * random.nextDouble()),
                    point(Math.min(a + 2 * w, v.max()), 1, 0.8, 0.6, random.nextDouble() * 0.2),
                    point(v.max() + 1, 1, 1, 1, random.nextInt(2) * 0.4));
            View view = new View(random.nextDouble() * 360, random.nextDouble() * 180 - 90, random.nextDouble() * 40,
                    0.8 + random.nextDouble(), 0, 0);
            ShadingModel model = models[trial % models.length];
            Scene s = scene(Mode.COMPOSITE, size, size).spacing(v.spacing()).view(view)
                    .step(0.3 + random.nextDouble() * 1.4).transferFunction(t).shading(Shading.of(model)).build();
            RenderOptions options = RenderOptions.full().withEarlyTermination(trial % 3 == 2 ? 1 : RenderOptions.DEFAULT_EARLY_TERMINATION);
            List<GradientField> fields = new ArrayList<>();
            if (model == ShadingModel.NONE) {
                fields.add(null);
            } else {
                fields.add(v.gradients());
                fields.add(new OnTheFlyGradients(v));
            }
            for (GradientField gradients : fields) {
                for (boolean skipping : new boolean[] {true, false}) {
                    Frame frame = frame(s, options, v, gradients, skipping);
                    countBricks(frame.emptySpace);
                    assertTrue(frame.transferTable.tabulated(), "test TFs must tabulate");
                    assertTrue(TrilinearCompositeRay.applies(frame));
                    visible += compareRays(frame, model + " trial " + trial + " skipping " + skipping
                            + (gradients == null ? "" : " " + gradients.getClass().getSimpleName()));
                }
            }
        }
        return visible;
    }

    private int denseBricks;
    private int mixedBricks;

    private void countBricks(EmptySpace space) {
        for (int i = 0; space != null && i < space.bricks().count(); i++) {
            denseBricks += space.visible(i) && space.dense(i) ? 1 : 0;
            mixedBricks += space.visible(i) && !space.dense(i) ? 1 : 0;
        }
    }

    private static Frame frame(Scene s, RenderOptions options, Volume v, GradientField gradients, boolean skipping) {
        double exponent = s.effectiveStep(v) * options.stepMultiplier() / Frame.smallestSpacing(v);
        TransferTable table = TransferTable.build(s.effectiveTransferFunction(v), v.min(), v.max(), exponent);
        double largest = gradients instanceof volvis.volume.GradientVolume g ? g.maxMagnitude() : 0;
        EmptySpace space = skipping ? EmptySpace.bounds(v, s.interpolation()).visibleWhereOpaque(table) : null;
        if (s.shading().enabled() && gradients == null) {
            gradients = v.gradients();
        }
        return new Frame(s, options, v, table, gradients, largest, space);
    }

    /** Traces every pixel with both loops; returns how many differ from the background. */
    private int compareRays(Frame frame, String what) {
        RayTracer general = new RayTracer(frame, new CompositeRay(frame));
        RayTracer fused = new RayTracer(frame, new TrilinearCompositeRay(frame));
        return RaycastRendererFixtures.compareEveryPixel(frame, general, fused, (expected, actual, where) -> {
            assertEquals(expected, actual, TOLERANCE, what + where);
            differenceSum += Math.abs(expected - actual);
            channels++;
        });
    }
}
