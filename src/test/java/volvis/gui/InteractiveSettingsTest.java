package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.render.RenderOptions;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.View;

/** The adaptation rule of the drag frames' block size, checked against a search of its definition. */
class InteractiveSettingsTest {
    private static final int MAX = InteractiveSettings.MAX_ADAPTIVE_BLOCK;
    private static final Scene SCENE = Scene.builder(Path.of("v.fld")).image(512, 512).build();

    /** The definition, searched from the coarsest block down: the finest k whose predicted time fits its budget. */
    private static int expectedBlock(double millisAtFullQuality, double multiplier, int currentK, double target) {
        int best = MAX;
        for (int k = MAX; k >= 1; k--) {
            double budget = k < currentK ? InteractiveSettings.FINER_MARGIN * target : target;
            if (millisAtFullQuality / multiplier / (k * Math.sqrt(k)) <= budget) {
                best = k;
            }
        }
        return best;
    }

    @Test
    void picksTheSmallestBlockWhosePredictedTimeFitsTheTarget() {
        for (double fullMillis : new double[] {20, 60, 111, 335, 648, 5000}) {
            for (double multiplier : new double[] {1, 2, 3}) {
                for (int current : new int[] {1, 3, 5, MAX + 1}) {
                    assertEquals(expectedBlock(fullMillis, multiplier, current, 30),
                            InteractiveSettings.chooseBlockSize(fullMillis, multiplier, current, 30),
                            "full " + fullMillis + " ms, multiplier " + multiplier + ", current " + current);
                }
            }
        }
    }

    @Test
    void keepsTheCurrentBlockUnlessAFinerOneFitsWithMargin() {
        double target = 30;
        // k = 2 predicted at exactly 0.9 × target (full-quality time / 2^1.5): fits, but not with the margin
        double full = 2 * Math.sqrt(2) * 0.9 * target;
        assertEquals(3, InteractiveSettings.chooseBlockSize(full, 1, 3, target));
        assertEquals(2, InteractiveSettings.chooseBlockSize(full, 1, 2, target));
        full = 2 * Math.sqrt(2) * 0.7 * target;
        assertEquals(2, InteractiveSettings.chooseBlockSize(full, 1, 3, target));
        // too slow even for the coarsest block: the coarsest
        assertEquals(MAX, InteractiveSettings.chooseBlockSize(1e6, 1, 3, target));
    }

    @Test
    void aSlowDragFrameMakesTheNextOneCoarserAndAFastOneFiner() {
        InteractiveSettings s = new InteractiveSettings();
        s.setStepMultiplier(2);
        assertEquals(3, s.options(true).blockSize()); // nothing measured: the user's block size
        s.frameDone(new Frame(new int[512 * 512], SCENE, s.options(true), true, 60));
        // 60 ms at k = 3 and step ×2 (k^1.5 = 5.196: 623.5 ms at full quality): k = 5 is predicted at
        // 623.5 / (11.18 · 2) = 27.9 ms, k = 4 at 39 ms
        assertEquals(5, s.options(true).blockSize());
        s.frameDone(new Frame(new int[512 * 512], SCENE, s.options(true), true, 5));
        // 5 ms at k = 5 (111.8 ms): k = 2 is predicted at 19.8 ms ≤ 0.8 × 30, k = 1 at 55.9 ms
        assertEquals(2, s.options(true).blockSize());
        assertEquals(2, s.options(true).stepMultiplier());
        s.setAdaptive(false);
        assertEquals(3, s.options(true).blockSize());
        assertEquals(1, s.options(false).blockSize());
    }

    @Test
    void aFullFrameSetsTheFirstDragBlockOnlyWhenTheSceneChanged() {
        InteractiveSettings s = new InteractiveSettings();
        s.setStepMultiplier(2);
        double caution = InteractiveSettings.FULL_FRAME_CAUTION;
        // a first full frame of 300 ms counts as 450: k = 5 is the finest predicted within 0.8 × 30 ms
        // (450 / (11.18 · 2) = 20.1; k = 4: 28.1)
        assertEquals(1.5, caution);
        s.frameDone(new Frame(new int[512 * 512], SCENE, RenderOptions.full(), false, 300));
        assertEquals(5, s.options(true).blockSize());
        // the drag measures 12 ms at k = 5 (268 ms at full quality): k = 4 (16.8 ms ≤ 24; k = 3: 25.8)
        Scene turned = SCENE.toBuilder().view(new View(40, 10, 0, 1, 0, 0)).build();
        s.frameDone(new Frame(new int[512 * 512], turned, s.options(true), true, 12));
        assertEquals(4, s.options(true).blockSize());
        // the release frame, the same scene turned: the drag's measurement stands
        s.frameDone(new Frame(new int[512 * 512], turned, RenderOptions.full(), false, 50));
        assertEquals(4, s.options(true).blockSize());
        // shading switched on: the full frame predicts again (2000 ms, counted 3000: k = 8 is predicted at 66 ms,
        // beyond the budget, so the coarsest)
        Scene shaded = turned.toBuilder().shading(Shading.of(ShadingModel.PHONG)).build();
        s.frameDone(new Frame(new int[512 * 512], shaded, RenderOptions.full(), false, 2000));
        assertEquals(MAX, s.options(true).blockSize());
        // a zoom changes the cost too: 100 ms (150) gives k = 3 (14.4 ms; k = 2: 26.5)
        Scene zoomed = shaded.toBuilder().view(new View(40, 10, 0, 2, 0, 0)).build();
        s.frameDone(new Frame(new int[512 * 512], zoomed, RenderOptions.full(), false, 100));
        assertEquals(3, s.options(true).blockSize());
    }
}
