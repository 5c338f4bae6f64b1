package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/** The first clear valley above the background, on histograms whose valley is known and on a real CT. */
class HistogramValleyTest {

    /** An 8-bit volume of n voxels drawn from two normal peaks (weights wA : 1 − wA). */
    private static Volume bimodal(double meanA, double sdA, double weightA, double meanB, double sdB, long seed) {
        Random random = new Random(seed);
        int n = 64 * 64 * 64;
        byte[] data = new byte[n];
        for (int i = 0; i < n; i++) {
            boolean a = random.nextDouble() < weightA;
            double x = a ? meanA + sdA * random.nextGaussian() : meanB + sdB * random.nextGaussian();
            data[i] = (byte) Math.max(0, Math.min(255, Math.round(x)));
        }
        return Volume.ofBytes("bimodal", new int[] {64, 64, 64}, new double[] {1, 1, 1}, data);
    }

    @Test
    void twoEqualPeaksMeetHalfWay() {
        // symmetric peaks at 60 and 180: the density's minimum is at 120 by symmetry
        double valley = HistogramValley.of(bimodal(60, 15, 0.5, 180, 15, 1));
        assertEquals(120, valley, 4);
    }

    @Test
    void aLargeBackgroundAndASmallTissuePeakMeetWhereTheDensityIsLowest() {
        // background 0.8 at 30 (sd 8), tissue 0.2 at 150 (sd 20): the mixture density's minimum, found here by
        // scanning its closed form, is where the user wants the surface
        double best = 0;
        double lowest = Double.MAX_VALUE;
        for (double x = 30; x <= 150; x += 0.01) {
            double d = 0.8 / 8 * Math.exp(-0.5 * Math.pow((x - 30) / 8, 2))
                    + 0.2 / 20 * Math.exp(-0.5 * Math.pow((x - 150) / 20, 2));
            if (d < lowest) {
                lowest = d;
                best = x;
            }
        }
        double valley = HistogramValley.of(bimodal(30, 8, 0.8, 150, 20, 2));
        assertEquals(best, valley, 8, "closed-form minimum at " + best);
    }

    @Test
    void aGapWithNoVoxelsGivesItsMiddle() {
        long[] h = new long[256];
        for (int v = 0; v <= 40; v++) {
            h[v] = 1000 - 20 * v;
        }
        for (int v = 161; v <= 255; v++) {
            h[v] = 300;
        }
        // nothing in 41..160: smoothing spreads the borders by a few bins, the middle of the gap is 100.5
        assertEquals(100.5, HistogramValley.of(h, 0, 255), 1);
    }

    @Test
    void aSinglePeakHasNoValleyAndGivesTheMiddleOfTheRange() {
        double valley = HistogramValley.of(bimodal(100, 10, 1, 0, 1, 3));
        Volume v = bimodal(100, 10, 1, 0, 1, 3);
        assertEquals((v.min() + v.max()) / 2.0, valley, 1e-9);
    }

    @Test
    void sixteenBitValuesInUseOnlyEveryFourthValueAreNoValleys() {
        long[] h = new long[4000];
        for (int v = 0; v < 4000; v += 4) { // two broad peaks at 500 and 3000, only multiples of 4 in use
            h[v] = Math.round(1e5 * Math.exp(-0.5 * Math.pow((v - 500) / 150.0, 2))
                    + 1e5 * Math.exp(-0.5 * Math.pow((v - 3000) / 150.0, 2)));
        }
        assertEquals(1750, HistogramValley.of(h, 0, 3999), 40);
    }

    @Test
    void onTheHeadCtTheValleyLiesBetweenTheAirAroundTheHeadAndItsTissue() throws Exception {
        Path file = Path.of("..", "shared", "datasets", "real", "ct_vtk_headsq_64x64x93_uint16.fld");
        Assumptions.assumeTrue(Files.isRegularFile(file), "shared datasets not present");
        Volume v = VolumeIO.read(file);
        // air: the 6×6 columns at the four corners of every slice (outside the head); tissue: a block inside the
        // head low in the scan (slices 16–23), below the sinuses, whose air cells lie higher up
        int airMax = 0;
        for (int z = 0; z < v.dimZ(); z++) {
            for (int y = 0; y < 6; y++) {
                for (int x = 0; x < 6; x++) {
                    airMax = Math.max(airMax, Math.max(Math.max(v.value(x, y, z), v.value(63 - x, y, z)),
                            Math.max(v.value(x, 63 - y, z), v.value(63 - x, 63 - y, z))));
                }
            }
        }
        int[] tissue = new int[8 * 16 * 24];
        int n = 0;
        for (int z = 16; z < 24; z++) {
            for (int y = 24; y < 40; y++) {
                for (int x = 20; x < 44; x++) {
                    tissue[n++] = v.value(x, y, z);
                }
            }
        }
        Arrays.sort(tissue);
        double valley = HistogramValley.of(v);
        assertTrue(valley > airMax, "valley " + valley + " above the air's largest value " + airMax);
        assertTrue(valley < tissue[tissue.length / 10], "valley " + valley + " below most tissue ("
                + tissue[tissue.length / 10] + " is its 10th percentile)");
    }
}
