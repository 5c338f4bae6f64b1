package volvis.gui;

import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * The joint histogram of voxel value × gradient magnitude behind the 2-D transfer-function editor:
 * {@code valueBins} columns over [min, max], {@code gradientBins} rows over [0, G], G the largest
 * magnitude. Computed once per (volume, spacing), off the event thread.
 */
public record GradientHistogram(long[] counts, int valueBins, int gradientBins, double valueMin, double valueMax,
                                double maxGradient) {

    public static GradientHistogram compute(Volume v, int valueBins, int gradientBins) {
        GradientVolume g = v.gradients();
        double lo = v.min();
        double hi = Math.max(v.max(), lo + 1);
        double gmax = Math.max(g.maxMagnitude(), 1e-12);
        long[] counts = new long[valueBins * gradientBins];
        for (int z = 0; z < v.dimZ(); z++) {
            for (int y = 0; y < v.dimY(); y++) {
                for (int x = 0; x < v.dimX(); x++) {
                    int col = (int) Math.min(valueBins - 1, (v.value(x, y, z) - lo) / (hi - lo) * valueBins);
                    int row = (int) Math.min(gradientBins - 1, g.magnitude(x, y, z) / gmax * gradientBins);
                    counts[row * valueBins + col]++;
                }
            }
        }
        return new GradientHistogram(counts, valueBins, gradientBins, lo, hi, g.maxMagnitude());
    }

    /** The count in column {@code col} (value) and row {@code row} (magnitude, 0 = smallest). */
    public long count(int col, int row) {
        return counts[row * valueBins + col];
    }

    public long total() {
        long t = 0;
        for (long c : counts) {
            t += c;
        }
        return t;
    }
}
