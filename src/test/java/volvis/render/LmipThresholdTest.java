package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * LMIP against SCENE.md's rule written out here: the first sample k with v[k] ≥ threshold·max, v[k] ≥ v[k−1] and
 * v[k] > v[k+1] (outside the ray −∞), else the largest sample. The edge cases are equalities: a sample exactly at
 * threshold·max, a plateau, a ray of one sample, and the ray's last sample, whose successor is outside the ray even
 * where the volume goes on.
 */
class LmipThresholdTest {
    /** SCENE.md's LMIP of the samples v in ray order. */
    private static double lmip(double[] v, double threshold) {
        double max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < v.length; k++) {
            double previous = k > 0 ? v[k - 1] : Double.NEGATIVE_INFINITY;
            double next = k + 1 < v.length ? v[k + 1] : Double.NEGATIVE_INFINITY;
            if (v[k] >= threshold && v[k] >= previous && v[k] > next) {
                return v[k];
            }
            max = Math.max(max, v[k]);
        }
        return max;
    }

    /**
     * A 3 × 3 × n volume whose centre column holds {@code ray} in ray order from z = n − 1 down to z = 0 and whose
     * corner voxel (0, 0, 0) holds {@code top}, the volume's maximum.
     */
    private static Volume column(int[] ray, int top) {
        int n = ray.length;
        return bytes(3, 3, n, (i, j, k) -> i == 1 && j == 1 ? ray[n - 1 - k] : (i == 0 && j == 0 && k == 0 ? top : 0));
    }

    /** LmipRay's value down the centre column, one sample per voxel, with the given filter. */
    private static double traced(Volume v, double threshold, Filter filter, int count) {
        Scene s = scene(Mode.LMIP, 3, 3).lmipThreshold(threshold).interpolation(filter).step(1.0).build();
        LmipRay ray = new LmipRay(new Frame(s, exact(), v, null));
        return ray.value(1, 1, v.dimZ() - 1, 0, 0, -1, count);
    }

    @Test
    void aLocalMaximumExactlyAtTheThresholdCounts() {
        // threshold·max = 0.5 · 200 = 100 exactly; the 100 is met first and is a local maximum
        int[] ray = {0, 100, 50, 200, 0};
        Volume v = column(ray, 200);
        assertEquals(100, traced(v, 0.5, Filter.NEAREST, ray.length), 0);
        assertEquals(100, traced(v, 0.5, Filter.TRILINEAR, ray.length), 0);
        // just above the threshold's value the 100 no longer counts: the next local maximum is 200
        assertEquals(200, traced(v, Math.nextUp(0.5), Filter.NEAREST, ray.length), 0);
        // a threshold of 1: only a sample at the volume's maximum counts
        assertEquals(200, traced(v, 1.0, Filter.NEAREST, ray.length), 0);
    }

    @Test
    void aPlateauCountsAtItsLastSampleAndARayOfOneSampleIsThatSample() {
        int[] ray = {10, 120, 120, 30, 250};
        Volume v = column(ray, 250);
        assertEquals(120, traced(v, 0.4, Filter.NEAREST, ray.length), 0);
        assertEquals(10, traced(v, 0.0, Filter.NEAREST, 1), 0, "one sample: its value, whatever the threshold");
        assertEquals(10, traced(v, 1.0, Filter.NEAREST, 1), 0);
        assertEquals(120, traced(v, 1.0, Filter.NEAREST, 3), 0, "no sample reaches 250: the largest of 10, 120, 120");
    }

    @Test
    void withoutAQualifyingMaximumTheLargestSampleIsShownWhereverItLies() {
        int[] ray = {10, 50, 20, 40, 30, 45};
        Volume v = column(ray, 200);
        assertEquals(50, traced(v, 1.0, Filter.NEAREST, ray.length), 0);
        int[] rising = {10, 20, 30, 40, 90};
        assertEquals(90, traced(column(rising, 200), 1.0, Filter.NEAREST, rising.length), 0, "the last sample");
        // rising to the ray's end: the last sample is a local maximum (beyond it is −∞)
        assertEquals(90, traced(column(rising, 200), 0.3, Filter.NEAREST, rising.length), 0);
    }

    @Test
    void randomProfilesFollowTheRule() {
        Random random = new Random(8);
        int[] levels = {0, 50, 100, 150, 200};
        double[] thresholds = {0, 0.25, 0.5, 0.75, 1};
        for (int trial = 0; trial < 300; trial++) {
            int n = 2 + random.nextInt(10);
            int[] ray = new int[n];
            double[] values = new double[n];
            for (int k = 0; k < n; k++) {
                ray[k] = levels[random.nextInt(levels.length)];
                values[k] = ray[k];
            }
            Volume v = column(ray, 200);
            double threshold = thresholds[random.nextInt(thresholds.length)];
            Filter filter = trial % 2 == 0 ? Filter.NEAREST : Filter.TRILINEAR;
            int count = 1 + random.nextInt(n);
            double[] taken = java.util.Arrays.copyOf(values, count);
            assertEquals(lmip(taken, threshold * 200), traced(v, threshold, filter, count), 0,
                    "trial " + trial + ": " + java.util.Arrays.toString(taken) + " threshold " + threshold);
        }
    }

    @Test
    void obliqueRaysThroughARandomVolumeFollowTheRule() {
        Random random = new Random(15);
        Volume v = bytes(12, 10, 9, (i, j, k) -> random.nextInt(6) * 40);
        for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST, Filter.TRICUBIC}) {
            Sampler truth = Sampler.of(filter, v);
            for (int trial = 0; trial < 150; trial++) {
                double threshold = random.nextInt(5) * 0.25;
                Scene s = scene(Mode.LMIP, 3, 3).lmipThreshold(threshold).interpolation(filter).build();
                LmipRay ray = new LmipRay(new Frame(s, exact(), v, null));
                double x0 = random.nextDouble() * 11;
                double y0 = random.nextDouble() * 9;
                double z0 = random.nextDouble() * 8;
                double dx = random.nextDouble() - 0.5;
                double dy = random.nextDouble() - 0.5;
                double dz = random.nextDouble() - 0.5;
                int count = 1 + random.nextInt(14);
                double[] samples = new double[count];
                for (int k = 0; k < count; k++) {
                    samples[k] = truth.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz);
                }
                assertEquals(lmip(samples, threshold * v.max()), ray.value(x0, y0, z0, dx, dy, dz, count), 0,
                        filter + " trial " + trial);
            }
        }
    }

    @Test
    void theLastSampleBeforeTheExitHasNothingAfterIt() {
        // v = 200 − 10z along z; the ray enters at z = 15 and at step 0.7 its last sample lies at z = 0.3, inside the
        // volume: that sample (197) is the answer, not the value at the exit face (200) a step further on
        Volume v = bytes(3, 3, 16, (i, j, k) -> 200 - 10 * k);
        Scene.Builder b = scene(Mode.LMIP, 3, 3).view(new View(0, 0, 0, 1, 0, 0)).step(0.7).interpolation(Filter.TRILINEAR);
        RaycastRenderer r = new RaycastRenderer(v);
        for (double threshold : new double[] {0, 0.5, 1}) {
            double[] c = r.renderColors(b.lmipThreshold(threshold).build(), exact());
            int centre = 3 * (3 + 1);
            assertEquals((200 - 10 * (15 - 21 * 0.7)) / 200, c[centre], 1e-12, "threshold " + threshold);
        }
    }
}
