package volvis.gui;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;

/** Round tick values (1, 2 or 5 times a power of ten apart) for an editor's axis, and plain labels for them. */
public final class AxisTicks {
    private AxisTicks() {
    }

    /** The round values in [lo, hi], about {@code wanted} of them (at least 2 apart from a degenerate range). */
    public static List<Double> ticks(double lo, double hi, int wanted) {
        List<Double> out = new ArrayList<>();
        if (!(hi > lo) || wanted < 1 || !Double.isFinite(hi - lo)) {
            out.add(lo);
            return out;
        }
        double spacing = niceSpacing((hi - lo) / wanted);
        long first = (long) Math.ceil(lo / spacing - 1e-9);
        for (long k = first; k * spacing <= hi + spacing * 1e-9; k++) {
            out.add(k * spacing);
        }
        return out;
    }

    /** The smallest of 1, 2, 5 × 10^n that is at least {@code raw}. */
    static double niceSpacing(double raw) {
        double power = Math.pow(10, Math.floor(Math.log10(raw)));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * power >= raw * (1 - 1e-12)) {
                return m * power;
            }
        }
        return 10 * power;
    }

    /**
     * A number as a user reads it: no grouping, '.' as the decimal point whatever the locale, at most
     * {@code decimals} places, no trailing zeros ("1351.196", "0.5", "4000").
     */
    public static String plain(double v, int decimals) {
        if (!Double.isFinite(v)) {
            return Double.toString(v);
        }
        BigDecimal d = BigDecimal.valueOf(v).setScale(decimals, java.math.RoundingMode.HALF_UP).stripTrailingZeros();
        String s = d.signum() == 0 ? "0" : d.toPlainString();
        return s;
    }
}
