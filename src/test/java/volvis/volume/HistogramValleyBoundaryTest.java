package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/**
 * The valley on histograms built so that the answer follows by hand from the documented smoothing (three box
 * passes of radius 2, each a mean over the bins the window covers: an isolated count spreads exactly 6 bins either
 * way, a constant stretch stays exactly constant 6 bins in from its ends, and the centre weight of the three
 * passes is 19/125, the next ones 18/125 and 15/125). Bins are one value wide where the range has at most 256
 * values, so bin b is the value interval [min + b, min + b + 1) and its centre is min + b + 0.5.
 */
class HistogramValleyBoundaryTest {

    private static final double EXACT = 1e-9;

    @Test
    void anEmptyOrReversedRangeGivesItsMinimum() {
        long[] h = new long[16];
        h[5] = 10;
        assertEquals(5, HistogramValley.of(h, 5, 5), EXACT);
        assertEquals(7, HistogramValley.of(h, 7, 3), EXACT);
    }

    @Test
    void twoSpikesAtTheEndsOfTheRangeMeetHalfWay() {
        // spikes at 0 and at the last value 20: the gap between their spreads is bins 7..13, whose middle bin 10
        // has its centre at 10.5, half way between the spikes' centres 0.5 and 20.5
        long[] h = new long[21];
        h[0] = 1000;
        h[20] = 1000;
        assertEquals(10.5, HistogramValley.of(h, 0, 20), EXACT);
    }

    @Test
    void aRangeThatDoesNotStartAtZeroIsBinnedFromItsMinimum() {
        // values 10..60: 51 bins of one value; spikes at 10 and 40 (bins 0 and 30), nothing above 40
        long[] h = new long[61];
        h[10] = 1000;
        h[40] = 1000;
        assertEquals((10.5 + 40.5) / 2, HistogramValley.of(h, 10, 60), EXACT);
    }

    @Test
    void valuesBeyondTheHistogramCountAsNone() {
        // the histogram ends at 30 although the range goes to 60: the values above are empty, not an error
        long[] h = new long[31];
        h[10] = 1000;
        h[30] = 1000;
        assertEquals((10.5 + 30.5) / 2, HistogramValley.of(h, 10, 60), EXACT);
    }

    @Test
    void aValleyIsClearAtExactlyOneAndAHalfTimesItsBottom() {
        // 600 up to 39, a plateau of 200 over 40..119, then 300 = 1.5 x 200 to the end: the smoothed plateau is
        // exactly 200 over bins 46..113, the climb reaches exactly 300 at bin 127; the plateau's middle is 80,
        // the middle of the values 40..119
        long[] h = new long[256];
        for (int v = 0; v < 256; v++) {
            h[v] = v < 40 ? 600 : v < 120 ? 200 : 300;
        }
        assertEquals(80, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void aClimbJustBelowOneAndAHalfTimesIsNoValley() {
        long[] h = new long[256];
        for (int v = 0; v < 256; v++) {
            h[v] = v < 40 ? 600 : v < 120 ? 200 : 299;
        }
        assertEquals(127.5, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void aHistogramThatOnlyClimbsFromItsBackgroundHasNoValley() {
        // 100 up to 149, 1000 above: the lower half is flat (its first bin is the background), nothing falls
        // below it, so there is no valley however high the climb
        long[] h = new long[256];
        for (int v = 0; v < 256; v++) {
            h[v] = v < 150 ? 100 : 1000;
        }
        assertEquals(127.5, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void aRiseInTheTopBinsCountsWithTheirWindowsCutAtTheEnd() {
        // 600 up to 39, a plateau of 200 over 40..251, 400 in the last four bins: smoothed with windows cut at the
        // end of the range (means over the bins they cover) the last bins stay near 370, above 1.5 x 200, so the
        // plateau (values 40..251, middle 146) is a valley
        long[] h = new long[256];
        for (int v = 0; v < 256; v++) {
            h[v] = v < 40 ? 600 : v < 252 ? 200 : 400;
        }
        assertEquals(146, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void threeSmoothingPassesLeaveADipOfFourFifthsOverThreeBinsAValley() {
        // 1000 everywhere but 200 at 59..61: the three passes take 0.8 x (18 + 19 + 18) / 125 = 0.352 off bin 60,
        // leaving 648, and 1000 >= 1.5 x 648 = 972: a valley at bin 60 (a fourth pass would leave
        // 1000 x (1 - 0.8 x 245 / 625) = 686.4, too shallow)
        long[] h = new long[256];
        java.util.Arrays.fill(h, 1000);
        h[59] = 200;
        h[60] = 200;
        h[61] = 200;
        assertEquals(60.5, HistogramValley.of(h, 0, 255), EXACT);
        // 200 at 60..61 only: 1000 x (1 - 0.8 x (19 + 18) / 125) = 763.2, and 1.5 x 763.2 > 1000: no valley
        h[59] = 1000;
        assertEquals(127.5, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void theBackgroundIsSoughtInTheLowerHalfOnly() {
        // 256 bins: the lower half is bins 0..127. A spike of 1000 at 128 smooths to 152 at its own bin but only
        // 144 at bin 127; a spike of 970 at 20 smooths to 147.44. So the background is 20 (128 is not in the
        // lower half) and the valley is half way between the spikes: (20.5 + 128.5) / 2
        long[] h = new long[256];
        h[20] = 970;
        h[128] = 1000;
        assertEquals((20.5 + 128.5) / 2, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void theLastBinOfTheLowerHalfCanBeTheBackground() {
        // the spike of 1000 at 127 (152 at its bin) is taller than the one of 970 at 20 (147.44), which is taller
        // than what the first reaches at 126 (144): the background is 127, above it nothing rises again
        long[] h = new long[256];
        h[20] = 970;
        h[127] = 1000;
        assertEquals(127.5, HistogramValley.of(h, 0, 255), EXACT);
    }

    @Test
    void ofEqualBackgroundPeaksTheLowestValueIsTheBackground() {
        // equal spikes at 20 and 60 (lower half) and 200: the background is the first, 20; the valley lies
        // between 20 and 60, not between 60 and 200
        long[] h = new long[256];
        h[20] = 1000;
        h[60] = 1000;
        h[200] = 1000;
        assertEquals((20.5 + 60.5) / 2, HistogramValley.of(h, 0, 255), EXACT);
    }
}
