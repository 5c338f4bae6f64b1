package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.render.RenderOptions;
import volvis.render.Scene;

/** The adaptation rule of the drag frames' block size, checked against a brute-force search of its definition. */
class InteractiveSettingsTest {
    /** Independent count of the rays of a w×h frame cast one per k×k block: the blocks that touch the image. */
    private static long bruteForceRays(int w, int h, int k) {
        long n = 0;
        for (int y = 0; y < h; y += k) {
            for (int x = 0; x < w; x += k) {
                n++;
            }
        }
        return n;
    }

    @Test
    void countsTheRaysOfEveryBlockIncludingPartialOnes() {
        for (int[] wh : new int[][] {{512, 512}, {500, 333}, {1, 1}, {7, 640}}) {
            for (int k = 1; k <= 9; k++) {
                assertEquals(bruteForceRays(wh[0], wh[1], k), InteractiveSettings.rays(wh[0], wh[1], k),
                        wh[0] + "x" + wh[1] + " k=" + k);
            }
        }
    }

    @Test
    void picksTheSmallestBlockWhosePredictedTimeFitsTheTarget() {
        int w = 512;
        int h = 384;
        for (double fullMillis : new double[] {20, 60, 111, 335, 648, 5000}) {
            for (double multiplier : new double[] {1, 2, 3}) {
                double perSampledRay = fullMillis / (w * h); // a full frame: multiplier 1, k = 1
                int k = InteractiveSettings.chooseBlockSize(perSampledRay, w, h, multiplier,
                        InteractiveSettings.MAX_ADAPTIVE_BLOCK + 1, 30);
                int expected = InteractiveSettings.MAX_ADAPTIVE_BLOCK;
                for (int j = InteractiveSettings.MAX_ADAPTIVE_BLOCK; j >= 1; j--) {
                    double predicted = fullMillis / multiplier * bruteForceRays(w, h, j) / (w * h);
                    if (predicted <= InteractiveSettings.FINER_MARGIN * 30) {
                        expected = j;
                    }
                }
                assertEquals(expected, k, "full " + fullMillis + " ms, multiplier " + multiplier);
            }
        }
    }

    @Test
    void keepsTheCurrentBlockUnlessAFinerOneFitsWithMargin() {
        int w = 512;
        int h = 512;
        // per-ray cost such that k = 2 is predicted at exactly 0.9 × target: fits, but not with the margin
        double target = 30;
        double perRay = 0.9 * target / bruteForceRays(w, h, 2);
        assertEquals(3, InteractiveSettings.chooseBlockSize(perRay, w, h, 1, 3, target));
        assertEquals(2, InteractiveSettings.chooseBlockSize(perRay, w, h, 1, 2, target));
        perRay = 0.7 * target / bruteForceRays(w, h, 2);
        assertEquals(2, InteractiveSettings.chooseBlockSize(perRay, w, h, 1, 3, target));
        // too slow even for the coarsest block: the coarsest
        assertEquals(InteractiveSettings.MAX_ADAPTIVE_BLOCK,
                InteractiveSettings.chooseBlockSize(1.0, w, h, 1, 3, target));
    }

    @Test
    void aSlowDragFrameMakesTheNextOneCoarserAndAFastOneFiner() {
        InteractiveSettings s = new InteractiveSettings();
        assertEquals(3, s.options(true).blockSize()); // nothing measured: the user's block size
        Scene scene = Scene.builder(Path.of("v.fld")).image(512, 512).build();
        RenderOptions drag = s.options(true);
        s.frameDone(new Frame(new int[512 * 512], scene, drag, true, 111));
        // 111 ms at k = 3 (171² rays) and step ×2: k = 6 (86² rays) is predicted at 28 ms, k = 5 (103²) at 40 ms
        assertEquals(6, s.options(true).blockSize());
        s.frameDone(new Frame(new int[512 * 512], scene, s.options(true), true, 10));
        // 10 ms at k = 6: k = 3 is predicted at 39.5 ms, k = 4 (128²) at 22 ms ≤ 0.8 × 30
        assertEquals(4, s.options(true).blockSize());
        s.frameDone(new Frame(new int[512 * 512], scene, s.options(false), false, 900)); // full frames teach nothing
        assertEquals(4, s.options(true).blockSize());
        assertEquals(2, s.options(true).stepMultiplier());
        s.setAdaptive(false);
        assertEquals(3, s.options(true).blockSize());
        assertEquals(1, s.options(false).blockSize());
    }
}
