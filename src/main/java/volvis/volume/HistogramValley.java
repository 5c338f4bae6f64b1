package volvis.volume;

/**
 * The iso value a user would pick first: the histogram's first clear valley above the background. The background
 * (air around a CT, the dark surround of an MRI) is the tallest peak of the lower half of the value range; walking
 * up from it, the histogram falls to a valley and rises again towards the first tissue. The valley is clear once the
 * histogram has climbed back to {@link #CLEAR_RISE} times its lowest point; its value is the middle of that lowest
 * stretch. The histogram is first gathered into at most {@link #BINS} bins over [min, max] and smoothed, so that
 * single empty values (a 16-bit file that uses every 4th value) are no valleys.
 */
public final class HistogramValley {
    /** Bins over [min, max]: 8-bit data keeps one bin per value. */
    static final int BINS = 256;
    /** How far the histogram must climb again above its lowest point for the valley to count. */
    static final double CLEAR_RISE = 1.5;
    /** Radius of each of the three box passes that smooth the binned counts (≈ a Gaussian of σ 2.4 bins). */
    private static final int SMOOTHING_RADIUS = 2;

    private HistogramValley() {
    }

    /** The first clear valley of {@code v}'s histogram above the background, or the middle of its range if none. */
    public static double of(Volume v) {
        return of(v.histogram(), v.min(), v.max());
    }

    /**
     * The first clear valley of {@code histogram} (counts per value, index = value) over [{@code min}, {@code max}]
     * above the background peak; (min + max) / 2 when the histogram shows no clear valley.
     */
    public static double of(long[] histogram, int min, int max) {
        if (max <= min) {
            return min;
        }
        int bins = Math.min(BINS, max - min + 1);
        double width = (max - min + 1) / (double) bins;
        double[] counts = new double[bins];
        for (int value = min; value <= max && value < histogram.length; value++) {
            counts[Math.min(bins - 1, (int) ((value - min) / width))] += histogram[value];
        }
        double[] smooth = counts;
        for (int pass = 0; pass < 3; pass++) {
            smooth = boxSmoothed(smooth, SMOOTHING_RADIUS);
        }
        int background = 0;
        for (int b = 1; b < (bins + 1) / 2; b++) {
            if (smooth[b] > smooth[background]) {
                background = b;
            }
        }
        int lowest = background;
        for (int b = background + 1; b < bins; b++) {
            if (smooth[b] < smooth[lowest]) {
                lowest = b;
            } else if (smooth[b] >= CLEAR_RISE * smooth[lowest] && smooth[b] > 0 && lowest > background) {
                int end = lowest;
                while (end + 1 < b && smooth[end + 1] == smooth[lowest]) {
                    end++; // a flat bottom (a gap with no voxels): its middle
                }
                return min + ((lowest + end) / 2.0 + 0.5) * width;
            }
        }
        return (min + max) / 2.0;
    }

    private static double[] boxSmoothed(double[] in, int radius) {
        double[] out = new double[in.length];
        for (int i = 0; i < in.length; i++) {
            double sum = 0;
            int n = 0;
            for (int j = Math.max(0, i - radius); j <= Math.min(in.length - 1, i + radius); j++) {
                sum += in[j];
                n++;
            }
            out[i] = sum / n;
        }
        return out;
    }
}
