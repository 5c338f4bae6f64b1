package volvis.gui;

import volvis.volume.GradientVolume;
import volvis.volume.OnTheFlyGradients;
import volvis.volume.Volume;

/**
 * The joint histogram of voxel value × gradient magnitude behind the 2-D transfer-function editor:
 * {@code valueBins} columns over [min, max], {@code gradientBins} rows over [0, G], G the largest
 * magnitude. Computed once per (volume, spacing), off the event thread.
 */
public record GradientHistogram(long[] counts, int valueBins, int gradientBins, double valueMin, double valueMax,
                                double maxGradient) {

    public static GradientHistogram compute(Volume v, int valueBins, int gradientBins) {
        // Stored gradients when the renderer has made them already; else differences per voxel, nothing stored
        // (a 512³ volume's stored gradients would take 1.6 GB just to draw this histogram).
        GradientVolume g = v.hasGradients() ? v.gradients() : null;
        OnTheFlyGradients differences = g == null ? new OnTheFlyGradients(v) : null;
        double maxGradient = g != null ? g.maxMagnitude() : differences.maxMagnitude();
        double[] d = new double[3];
        double lo = v.min();
        double hi = Math.max(v.max(), lo + 1);
        double gmax = Math.max(maxGradient, 1e-12);
        long[] counts = new long[valueBins * gradientBins];
        for (int z = 0; z < v.dimZ(); z++) {
            for (int y = 0; y < v.dimY(); y++) {
                for (int x = 0; x < v.dimX(); x++) {
                    int col = (int) Math.min(valueBins - 1, (v.value(x, y, z) - lo) / (hi - lo) * valueBins);
                    double magnitude;
                    if (g != null) {
                        magnitude = g.magnitude(x, y, z);
                    } else {
                        differences.voxelGradient(x, y, z, d);
                        magnitude = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    }
                    int row = (int) Math.min(gradientBins - 1, magnitude / gmax * gradientBins);
                    counts[row * valueBins + col]++;
                }
            }
        }
        return new GradientHistogram(counts, valueBins, gradientBins, lo, hi, maxGradient);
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
