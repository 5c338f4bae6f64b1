package volvis.render;

import java.util.List;

/**
 * A transfer function with SCENE.md's opacity correction α' = 1 − (1 − α)^p (p = step / h0) baked in,
 * for the value range a frame's samples can take (every filter keeps samples inside the volume's
 * [min, max]). It is a uniform table with linear interpolation when one of at most {@link #MAX_INTERVALS}
 * intervals keeps every channel within {@link #MAX_ERROR} of the exact value, else exact evaluation.
 *
 * <p>The bound is checked, not hoped for: within one interval each channel is monotone between the
 * interval's ends and the control points inside it (linear pieces, and α ↦ α' is monotone), so the
 * interpolated value and the exact one both lie in the range spanned by those nodes; the table is used
 * only where that range is below the bound in every interval. Immutable and thread-safe.
 */
final class TransferTable {
    /** SCENE.md allows a table whose error stays below 1/1024; the check keeps it below half of that. */
    static final double MAX_ERROR = 1.0 / 2048;
    static final int MAX_INTERVALS = 1 << 18;

    private final TransferFunction tf;
    private final double lo;
    private final double hi;
    private final double exponent;
    private final float[] table;    // r, g, b, α' per node, or null: exact evaluation
    private final double invDelta;
    private final int intervals;
    /** opaqueBefore[i]: how many of the nodes 0 … i − 1 have a non-zero α' (for {@link #transparent}). */
    private final int[] opaqueBefore;
    /** {@link #interpolationNodes}, made on first use (a benign race: every thread makes the same array). */
    private volatile double[] interpolationNodes;

    private TransferTable(TransferFunction tf, double lo, double hi, double exponent, float[] table, int intervals) {
        this.tf = tf;
        this.lo = lo;
        this.hi = hi;
        this.exponent = exponent;
        this.table = table;
        this.intervals = intervals;
        this.invDelta = table == null || hi <= lo ? 0 : intervals / (hi - lo);
        this.opaqueBefore = table == null ? null : new int[intervals + 2];
        for (int i = 0; table != null && i <= intervals; i++) {
            opaqueBefore[i + 1] = opaqueBefore[i] + (table[4 * i + 3] != 0 ? 1 : 0);
        }
    }

    /**
     * Whether {@link #lookup} gives α' = 0 for every value in [from, to]. Tabulated: a lookup interpolates
     * the two nodes around its value, so it is 0 when every node from floor(x(from)) to floor(x(to)) + 1 is 0.
     * Exact: the opacity is linear between control points, so it is 0 on the range when it is 0 at both ends
     * and at every control point between them.
     */
    boolean transparent(double from, double to) {
        if (table != null) {
            int i0 = node(from);
            int i1 = Math.min(node(to) + 1, intervals);
            return opaqueBefore[i1 + 1] - opaqueBefore[i0] == 0;
        }
        double[] rgba = new double[4];
        tf.evaluate(from, rgba);
        if (rgba[3] > 0) {
            return false;
        }
        tf.evaluate(to, rgba);
        if (rgba[3] > 0) {
            return false;
        }
        for (ControlPoint p : tf.points()) {
            if (p.value() > from && p.value() < to && p.opacity() > 0) {
                return false;
            }
        }
        return true;
    }

    /**
     * {@link #transparent} for whole-number ranges within [lowest, highest] (8- and 16-bit voxels), as two
     * counts looked up by value: the same nodes are tested, so the answer is the same. Tabulated tables only.
     */
    VoxelRanges voxelRanges(int lowest, int highest) {
        int n = highest - lowest + 1;
        int[] before = new int[n];
        int[] through = new int[n];
        for (int v = lowest; v <= highest; v++) {
            int i = node(v);
            before[v - lowest] = opaqueBefore[i];
            through[v - lowest] = opaqueBefore[Math.min(i + 1, intervals) + 1];
        }
        return new VoxelRanges(lowest, before, through);
    }

    /** Whether the table is transparent on [min, max] for whole voxel values (see {@link #voxelRanges}). */
    record VoxelRanges(int lowest, int[] before, int[] through) {
        boolean transparent(int min, int max) {
            return through[max - lowest] == before[min - lowest];
        }
    }

    /**
     * The table as {@link #lookup} reads it, for loops that inline it: per interval i, at 8·i, the
     * r, g, b, α' of node i each followed by its difference to node i + 1, that difference taken in
     * float as lookup takes it, so that {@code n[8i + 2c] + f · n[8i + 2c + 1]} is lookup's very value.
     * Built on first use (tabulated tables only).
     */
    double[] interpolationNodes() {
        double[] n = interpolationNodes;
        if (n == null) {
            n = new double[8 * intervals];
            for (int i = 0; i < intervals; i++) {
                for (int c = 0; c < 4; c++) {
                    n[8 * i + 2 * c] = table[4 * i + c];
                    n[8 * i + 2 * c + 1] = table[4 * i + 4 + c] - table[4 * i + c];
                }
            }
            interpolationNodes = n;
        }
        return n;
    }

    /** The value of node 0: a lookup's position is (value − lo)·invDelta. */
    double lo() {
        return lo;
    }

    double invDelta() {
        return invDelta;
    }

    /** The number of intervals (nodes − 1). */
    int intervals() {
        return intervals;
    }

    /**
     * The fraction of the table nodes that lookups over [from, to] interpolate whose α' is non-zero (0 for
     * exact evaluation): how much of a value range is visible, as a cheap guess of how many samples are.
     */
    double opaqueFraction(double from, double to) {
        if (table == null) {
            return 0;
        }
        int i0 = node(from);
        int i1 = Math.min(node(to) + 1, intervals);
        return (opaqueBefore[i1 + 1] - opaqueBefore[i0]) / (double) (i1 + 1 - i0);
    }

    /** The table node at or below {@code value}, clamped to 0 … intervals. */
    private int node(double value) {
        double x = (value - lo) * invDelta;
        return x > 0 ? (x < intervals ? (int) x : intervals) : 0;
    }

    /** The table for {@code tf} over values [lo, hi] with opacity exponent p = step / h0. */
    static TransferTable build(TransferFunction tf, double lo, double hi, double exponent) {
        if (!(hi > lo)) {
            return new TransferTable(tf, lo, hi, exponent, null, 0);
        }
        int n = initialIntervals(tf, lo, hi, exponent);
        double[] node = new double[4];
        while (n <= MAX_INTERVALS) {
            float[] t = tabulate(tf, lo, hi, exponent, n, node);
            if (t != null) {
                return new TransferTable(tf, lo, hi, exponent, t, n);
            }
            n *= 2;
        }
        return new TransferTable(tf, lo, hi, exponent, null, 0);
    }

    /** Whether this table is the one {@link #build} would make for these arguments. */
    boolean matches(TransferFunction other, double otherLo, double otherHi, double otherExponent) {
        return tf.equals(other) && lo == otherLo && hi == otherHi && exponent == otherExponent;
    }

    /** Whether lookups interpolate a table (false: exact evaluation). */
    boolean tabulated() {
        return table != null;
    }

    /** Colour and corrected opacity at {@code value}, written to rgba[0..3]; no allocation. */
    void lookup(double value, double[] rgba) {
        if (table == null) {
            evaluateExact(tf, exponent, value, rgba);
            return;
        }
        double x = (value - lo) * invDelta;
        x = x > 0 ? (x < intervals ? x : intervals) : 0; // also maps NaN to the first node
        int i = (int) x;
        if (i == intervals) {
            i--;
        }
        double f = x - i;
        int o = 4 * i;
        float[] t = table;
        rgba[0] = t[o] + f * (t[o + 4] - t[o]);
        rgba[1] = t[o + 1] + f * (t[o + 5] - t[o + 1]);
        rgba[2] = t[o + 2] + f * (t[o + 6] - t[o + 2]);
        rgba[3] = t[o + 3] + f * (t[o + 7] - t[o + 3]);
    }

    /** The exact colour and corrected opacity: TF evaluation and α' = 1 − (1 − α)^p. */
    static void evaluateExact(TransferFunction tf, double exponent, double value, double[] rgba) {
        tf.evaluate(value, rgba);
        rgba[3] = correctOpacity(rgba[3], exponent);
    }

    /** α' = 1 − (1 − α)^p, exact at α = 0 and α = 1 and for p = 1. */
    static double correctOpacity(double alpha, double exponent) {
        if (exponent == 1 || alpha <= 0) {
            return alpha <= 0 ? 0 : alpha;
        }
        if (alpha >= 1) {
            return 1;
        }
        if (exponent == 0.5) {
            return 1 - Math.sqrt(1 - alpha); // the common step of half the spacing, without pow
        }
        if (exponent == 2) {
            return alpha * (2 - alpha);
        }
        return 1 - Math.pow(1 - alpha, exponent);
    }

    /** A first guess from the steepest segment; the check in {@link #tabulate} decides. */
    private static int initialIntervals(TransferFunction tf, double lo, double hi, double exponent) {
        List<ControlPoint> p = tf.points();
        double steepest = 0;
        for (int i = 1; i < p.size(); i++) {
            ControlPoint a = p.get(i - 1);
            ControlPoint b = p.get(i);
            double change = Math.max(Math.abs(b.opacity() - a.opacity()) * Math.max(exponent, 1),
                    Math.max(Math.abs(b.color().r() - a.color().r()),
                            Math.max(Math.abs(b.color().g() - a.color().g()), Math.abs(b.color().b() - a.color().b()))));
            steepest = Math.max(steepest, change / (b.value() - a.value()));
        }
        double guess = Math.ceil((hi - lo) * steepest / MAX_ERROR);
        int n = 64;
        while (n < guess && n < MAX_INTERVALS) {
            n *= 2;
        }
        return n;
    }

    /** The table with n intervals, or null when some interval breaks the error bound. */
    private static float[] tabulate(TransferFunction tf, double lo, double hi, double exponent, int n, double[] node) {
        float[] t = new float[4 * (n + 1)];
        double delta = (hi - lo) / n;
        for (int i = 0; i <= n; i++) {
            evaluateExact(tf, exponent, i == n ? hi : lo + i * delta, node);
            for (int c = 0; c < 4; c++) {
                t[4 * i + c] = (float) node[c];
            }
        }
        double[] min = new double[4];
        double[] max = new double[4];
        List<ControlPoint> points = tf.points();
        int next = 0; // first control point not yet below the current interval's start
        for (int i = 0; i < n; i++) {
            double start = lo + i * delta;
            double end = i == n - 1 ? hi : lo + (i + 1) * delta;
            for (int c = 0; c < 4; c++) {
                min[c] = Math.min(t[4 * i + c], t[4 * i + 4 + c]);
                max[c] = Math.max(t[4 * i + c], t[4 * i + 4 + c]);
            }
            while (next < points.size() && points.get(next).value() <= start) {
                next++;
            }
            for (int k = next; k < points.size() && points.get(k).value() < end; k++) {
                evaluateExact(tf, exponent, points.get(k).value(), node);
                for (int c = 0; c < 4; c++) {
                    min[c] = Math.min(min[c], node[c]);
                    max[c] = Math.max(max[c], node[c]);
                }
            }
            for (int c = 0; c < 4; c++) {
                if (max[c] - min[c] > MAX_ERROR) {
                    return null;
                }
            }
        }
        return t;
    }
}
