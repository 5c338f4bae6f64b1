package volvis.volume;

import java.util.regex.Pattern;

/**
 * Text that comes from a user's file or command line, as error messages quote it and as numbers are
 * read from it. Quoting keeps a message one short line whatever the file holds (a binary line in a
 * text header, a 100 KB value); numbers are plain decimals only, so hex floats ({@code 0x1p3}), Java
 * suffixes ({@code 1d}) and {@code NaN}/{@code Infinity} are refused the same way in every format.
 */
public final class UserText {
    /** The longest quoted value a message shows; longer ones end in "…". */
    public static final int MAX_QUOTED = 40;
    private static final Pattern DECIMAL = Pattern.compile("[+-]?+(?:\\d++(?:\\.\\d*+)?+|\\.\\d++)(?:[eE][+-]?+\\d++)?+");

    private UserText() {
    }

    /** {@code 'text'} with control characters escaped and at most {@link #MAX_QUOTED} characters shown. */
    public static String quote(String text) {
        return "'" + shorten(text) + "'";
    }

    /** {@code text} with control characters escaped and at most {@link #MAX_QUOTED} characters shown. */
    public static String shorten(String text) {
        StringBuilder s = new StringBuilder();
        int shown = 0;
        for (int i = 0; i < text.length(); i++) {
            if (shown == MAX_QUOTED) {
                s.append("…");
                break;
            }
            char c = text.charAt(i);
            if (!Character.isISOControl(c) && !Character.isSurrogate(c)) {
                s.append(c);
            } else {
                s.append(c <= 0xFF ? String.format("\\x%02X", (int) c) : String.format("\\u%04X", (int) c));
            }
            shown++;
        }
        return s.toString();
    }

    /** A number as a message shows it: {@code 3}, {@code 0.5}, {@code 1e+308}, {@code 1e-320}, {@code Infinity}. */
    public static String number(double d) {
        if (!Double.isFinite(d)) {
            return Double.toString(d);
        }
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return new java.math.BigDecimal(Double.toString(d)).stripTrailingZeros().toString().toLowerCase(java.util.Locale.ROOT);
    }

    /** {@code d} rounded up to three significant digits, as a message suggests a bound. */
    public static String roundedUp(double d) {
        java.math.BigDecimal b = new java.math.BigDecimal(d).round(new java.math.MathContext(3, java.math.RoundingMode.CEILING));
        return number(b.doubleValue());
    }

    /**
     * The value of a plain decimal number ({@code 12}, {@code -0.5}, {@code 1.5e-3}), or NaN when the text
     * is not one or its value is not finite (an overflow such as {@code 1e400}).
     */
    public static double parseDecimal(String text) {
        String t = text.trim();
        if (!DECIMAL.matcher(t).matches()) {
            return Double.NaN;
        }
        double d = Double.parseDouble(t);
        return Double.isFinite(d) ? d : Double.NaN;
    }
}
