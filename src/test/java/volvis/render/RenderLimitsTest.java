package volvis.render;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Volume;

/**
 * The sample budget of one ray, 2^24 samples: a scene is refused exactly when its step (times the options'
 * multiplier) gives more than that along the box diagonal, the diagonal taken with the scene's own spacing; the
 * message says how many samples and which step would do, and that step does. Also the options' own ranges.
 */
class RenderLimitsTest {
    private static final Volume V = bytes(9, 7, 5, (i, j, k) -> i + j + k);
    private static final double[] SPACING = {0.5, 3, 2};
    /** √((8·0.5)² + (6·3)² + (4·2)²) = √404. */
    private static final double DIAGONAL = Math.sqrt(404);
    private static final double AT_BUDGET = DIAGONAL / (RenderLimits.MAX_SAMPLES_PER_RAY - 1);

    private static Scene withStep(double step) {
        return scene(Mode.COMPOSITE, 2, 2).spacing(SPACING).step(step).build();
    }

    @Test
    void theBudgetIsTheDiagonalWithTheScenesSpacing() {
        assertDoesNotThrow(() -> RenderLimits.check(withStep(AT_BUDGET * (1 + 1e-9)), V, exact()));
        UnrenderableSceneException e = assertThrows(UnrenderableSceneException.class,
                () -> RenderLimits.check(withStep(AT_BUDGET * (1 - 1e-9)), V, exact()));
        assertEquals("step", e.key());
        // twice the step multiplier halves the step the scene may have
        RenderOptions doubled = exact().withStepMultiplier(2);
        assertDoesNotThrow(() -> RenderLimits.check(withStep(AT_BUDGET / 2 * (1 + 1e-9)), V, doubled));
        assertThrows(UnrenderableSceneException.class, () -> RenderLimits.check(withStep(AT_BUDGET / 2 * (1 - 1e-9)), V, doubled));
        // without the scene's spacing the volume's own (1, 1, 1) gives the diagonal √(64 + 36 + 16)
        double plain = Math.sqrt(116) / (RenderLimits.MAX_SAMPLES_PER_RAY - 1);
        Scene unspaced = scene(Mode.MIP, 2, 2).step(plain * (1 + 1e-9)).build();
        assertDoesNotThrow(() -> RenderLimits.check(unspaced, V, exact()));
        assertThrows(UnrenderableSceneException.class,
                () -> RenderLimits.check(unspaced.toBuilder().step(plain * (1 - 1e-9)).build(), V, exact()));
    }

    @Test
    void theMessageCountsTheSamplesAndSuggestsAStepThatWorks() {
        for (RenderOptions options : new RenderOptions[] {exact(), exact().withStepMultiplier(2), exact().withStepMultiplier(3.5)}) {
            double step = AT_BUDGET / options.stepMultiplier() / 7;
            UnrenderableSceneException e = assertThrows(UnrenderableSceneException.class,
                    () -> RenderLimits.check(withStep(step), V, options));
            String message = e.getMessage();
            double samples = DIAGONAL / (step * options.stepMultiplier()) + 1;
            assertTrue(message.contains(String.format(Locale.ROOT, "up to %.3g samples", samples)), message);
            assertTrue(message.contains(String.format(Locale.ROOT, "the box diagonal is %.4g", DIAGONAL)), message);
            Matcher m = Pattern.compile("use a step of at least (\\S+)$").matcher(message);
            assertTrue(m.find(), message);
            double suggested = Double.parseDouble(m.group(1));
            double needed = AT_BUDGET / options.stepMultiplier();
            assertTrue(suggested >= needed && suggested <= needed * 1.01, suggested + " for " + needed);
            assertDoesNotThrow(() -> RenderLimits.check(withStep(suggested), V, options));
        }
    }

    @Test
    void modesWithoutAStepTakeOneSampleARay() {
        Scene slicer = scene(Mode.SLICER, 2, 2).spacing(SPACING).step(1e-300).build();
        assertDoesNotThrow(() -> RenderLimits.check(slicer, V, exact()));
    }

    @Test
    void optionsRefuseAnEarlyTerminationOfZeroOrAboveOne() {
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 1, false, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 1, false, -0.5, 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 1, false, Math.nextUp(1.0), 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 1, false, Double.NaN, 1));
        assertEquals(Double.MIN_VALUE, new RenderOptions(1, 1, false, Double.MIN_VALUE, 1).earlyTermination(), 0);
        assertEquals(1, new RenderOptions(1, 1, false, 1, 1).earlyTermination(), 0);
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(Math.nextDown(1.0), 1, false, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(Double.POSITIVE_INFINITY, 1, false, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 0, false, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new RenderOptions(1, 1, false, 1, 0));
        assertThrows(NullPointerException.class,
                () -> new RenderOptions(1, 1, false, 1, 1, CompositingOrder.FRONT_TO_BACK, null, true));
        RenderOptions o = new RenderOptions(1.5, 2, true, 0.9, 3, CompositingOrder.BACK_TO_FRONT, GradientStorage.STORED, false);
        assertEquals(GradientStorage.PER_SAMPLE, o.withGradientStorage(GradientStorage.PER_SAMPLE).gradientStorage());
        assertEquals(true, o.withCompositeFastPath(true).compositeFastPath());
        assertEquals(5, o.withThreads(5).threads());
        assertEquals(0.5, o.withEarlyTermination(0.5).earlyTermination(), 0);
        assertEquals(4, o.withBlocks(4, false).blockSize());
        assertEquals(false, o.withBlocks(4, false).upsample());
        assertEquals(1.5, o.withThreads(5).stepMultiplier(), 0);
        assertEquals(GradientStorage.STORED, o.withBlocks(4, false).gradientStorage());
    }
}
