package volvis.bench;

import java.util.Locale;
import volvis.render.RenderOptions;
import volvis.volume.Filter;

/**
 * One point of the matrix: a filter, a step in voxels (of the smallest spacing), the interactive
 * block size, the early-termination threshold (1 = off) and whether iso hits are bisected.
 * {@code family} names the knob the row varies: step, block, early-termination or no-bisection.
 */
public record BenchSetting(String family, Filter filter, double stepVoxels, int block, double earlyTermination,
                           boolean bisection) {

    public static final String STEP = "step";
    public static final String BLOCK = "block";
    public static final String EARLY_TERMINATION = "early-termination";
    public static final String NO_BISECTION = "no-bisection";

    /** The render options of this setting on {@code threads} threads (blocks are upsampled bilinearly). */
    public RenderOptions options(int threads) {
        return new RenderOptions(1, block, block > 1, earlyTermination, threads);
    }

    /** The early-termination threshold as the report writes it. */
    public String earlyTerminationText() {
        if (earlyTermination >= 1) {
            return "off";
        }
        if (earlyTermination == RenderOptions.DEFAULT_EARLY_TERMINATION) {
            return "1-1/512";
        }
        return String.format(Locale.ROOT, "%.2f", earlyTermination);
    }

    /** A short label for plots and tables, e.g. "trilinear step 0.5" or "tricubic block 2". */
    public String label() {
        String step = String.format(Locale.ROOT, "%s", trim(stepVoxels));
        return switch (family) {
            case BLOCK -> filter.key() + " step " + step + " block " + block;
            case EARLY_TERMINATION -> filter.key() + " step " + step + " ET " + earlyTerminationText();
            case NO_BISECTION -> filter.key() + " step " + step + " no bisection";
            default -> filter.key() + " step " + step;
        };
    }

    static String trim(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }
}
