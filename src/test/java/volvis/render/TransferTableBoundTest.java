package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.ControlPoint;
import volvis.scene.TransferFunction;

/**
 * The tabulated transfer table against the exact corrected transfer function, written out here (piecewise linear
 * between control points, constant beyond them, α' = 1 − (1 − α)^p): every lookup, at four points in every table
 * interval and on both sides of every control point, stays within the documented 1/2048 (half of SCENE.md's 1/1024).
 * The functions are chosen so that the first, coarse grid of about 64 intervals fails that bound: the table passes
 * only through its refinement.
 */
class TransferTableBoundTest {
    /** The documented bound of every tabulated lookup: TransferTable's MAX_ERROR, written here on its own. */
    private static final double BOUND = 1.0 / 2048;

    /** Channel c (0..2 colour, 3 opacity) of the function at x: linear between points, constant beyond the ends. */
    static double channel(List<ControlPoint> points, double x, int c) {
        ControlPoint first = points.get(0);
        ControlPoint last = points.get(points.size() - 1);
        if (x <= first.value()) {
            return of(first, c);
        }
        if (x >= last.value()) {
            return of(last, c);
        }
        for (int i = 1; i < points.size(); i++) {
            ControlPoint b = points.get(i);
            if (x <= b.value()) {
                ControlPoint a = points.get(i - 1);
                double t = (x - a.value()) / (b.value() - a.value());
                return of(a, c) + t * (of(b, c) - of(a, c));
            }
        }
        throw new AssertionError("unreachable");
    }

    private static double of(ControlPoint p, int c) {
        return switch (c) {
            case 0 -> p.color().r();
            case 1 -> p.color().g();
            case 2 -> p.color().b();
            default -> p.opacity();
        };
    }

    /** The exact colour and corrected opacity at x, for exponent p. */
    static double[] exact(TransferFunction f, double p, double x) {
        List<ControlPoint> points = f.points();
        double[] out = new double[4];
        for (int c = 0; c < 4; c++) {
            out[c] = channel(points, x, c);
        }
        out[3] = 1 - Math.pow(1 - out[3], p);
        return out;
    }

    /**
     * The largest |lookup − exact| over both sides of every control point and, in every table interval, its start
     * and three points inside (only its middle where the function is constant: beyond the first and last point).
     */
    private static double worstError(TransferTable table, TransferFunction f, double lo, double hi, double p) {
        double spacing = 1 / table.invDelta();
        double first = f.points().get(0).value();
        double last = f.points().get(f.points().size() - 1).value();
        double[] got = new double[4];
        double worst = 0;
        for (int i = 0; i < table.intervals(); i++) {
            double start = table.origin() + i * spacing;
            boolean flat = start + spacing < first || start > last;
            for (int j = flat ? 2 : 0; j <= (flat ? 2 : 3); j++) {
                double x = Math.max(lo, Math.min(hi, start + j * spacing / 4));
                worst = Math.max(worst, error(table, f, p, x, got));
            }
        }
        for (ControlPoint cp : f.points()) {
            for (double x : new double[] {Math.nextDown(cp.value()), cp.value(), Math.nextUp(cp.value())}) {
                if (x >= lo && x <= hi) {
                    worst = Math.max(worst, error(table, f, p, x, got));
                }
            }
        }
        return worst;
    }

    private static double error(TransferTable table, TransferFunction f, double p, double x, double[] got) {
        table.lookup(x, got);
        double[] want = exact(f, p, x);
        double worst = 0;
        for (int c = 0; c < 4; c++) {
            worst = Math.max(worst, Math.abs(got[c] - want[c]));
        }
        return worst;
    }

    /** Builds, checks that the table is tabulated, refined beyond the first grid and within the bound; returns it. */
    private static TransferTable assertRefinedWithinBound(TransferFunction f, double lo, double hi, double p, String what) {
        TransferTable table = TransferTable.build(f, lo, hi, p);
        assertTrue(table.tabulated(), what + ": tabulated");
        int firstGrid = (int) Math.ceil((hi - Math.floor(lo)) / Math.scalb(1.0, Math.getExponent((hi - Math.floor(lo)) / 64)));
        assertTrue(table.intervals() > firstGrid, what + ": " + table.intervals() + " intervals, the first grid has " + firstGrid);
        double worst = worstError(table, f, lo, hi, p);
        assertTrue(worst <= BOUND, what + ": error " + worst + " with " + table.intervals() + " intervals");
        return table;
    }

    @Test
    void colourKinksBetweenNodesAreRefinedUntilTheyAreWithinTheBound() {
        // control points off every power-of-two grid: the colour kinks fall inside intervals, where the error of
        // linear interpolation is largest at the kink itself
        TransferFunction kinks = tf(point(10.3, 0, 0, 0, 0), point(60.7, 1, 0.2, 0, 0), point(61.9, 0, 1, 0.3, 0),
                point(200.1, 0.1, 0, 1, 0), point(230.45, 1, 1, 1, 0));
        assertRefinedWithinBound(kinks, 0, 255, 1, "8-bit kinks");
        TransferFunction narrow = tf(point(1000.5, 0, 0, 0, 0), point(1003.25, 1, 0.5, 0.1, 0.3),
                point(1006.75, 0, 0, 0, 0));
        assertRefinedWithinBound(narrow, 0, 65535, 1, "a narrow peak in 16 bits");
    }

    @Test
    void theCorrectedOpacitysCurvatureIsRefinedUntilItIsWithinTheBound() {
        // opacity linear between whole-number points (on nodes once the grid is 1 or finer): only the curvature of
        // α' = 1 − (1 − α)^p is left between nodes
        TransferFunction steep = tf(point(0, 1, 1, 1, 0), point(40, 1, 1, 1, 0.95), point(255, 1, 1, 1, 0.2));
        for (double p : new double[] {0.25, 0.5, 2, 3.7, 8}) {
            assertRefinedWithinBound(steep, 0, 255, p, "steep opacity, p = " + p);
        }
        TransferFunction wide = tf(point(100, 0.2, 0.4, 0.6, 0.05), point(3000, 0.2, 0.4, 0.6, 0.9));
        for (double p : new double[] {0.5, 0.3, 4}) {
            assertRefinedWithinBound(wide, 0, 4095, p, "a long opacity ramp, p = " + p);
        }
    }

    @Test
    void randomFunctionsWithinTheBoundAtEveryInterval() {
        Random random = new Random(20260);
        double[][] ranges = {{0, 255}, {0, 4095}, {12.5, 3000.25}, {0, 65535}};
        for (int trial = 0; trial < 16; trial++) {
            double[] range = ranges[trial % ranges.length];
            int count = 2 + random.nextInt(5);
            ControlPoint[] points = new ControlPoint[count];
            double v = range[0] + random.nextDouble() * 20;
            for (int i = 0; i < count; i++) {
                v += (range[1] - range[0]) * (0.001 + random.nextDouble() * 0.5) / count;
                points[i] = point(v, random.nextDouble(), random.nextDouble(), random.nextDouble(),
                        random.nextInt(3) == 0 ? 0 : random.nextDouble());
            }
            TransferFunction f = tf(points);
            double p = new double[] {0.5, 1, 2, 0.37, 3.1, 1.7}[trial % 6];
            TransferTable table = TransferTable.build(f, range[0], range[1], p);
            if (table.tabulated()) {
                double worst = worstError(table, f, range[0], range[1], p);
                assertTrue(worst <= BOUND, "trial " + trial + ": error " + worst + " with " + table.intervals() + " intervals");
            } else {
                double[] got = new double[4];
                for (int n = 0; n < 2000; n++) {
                    double x = range[0] + random.nextDouble() * (range[1] - range[0]);
                    assertEquals(0, error(table, f, p, x, got), 1e-12, "trial " + trial + " exact at " + x);
                }
            }
        }
    }

    /**
     * The coarsest power-of-two spacing, from the first grid down, at which linear interpolation between the exact
     * function's values at the grid nodes stays within the bound at every control point: for a function linear
     * between its points (every channel, p = 1) that is the largest error of the interpolation, so it is the grid
     * the table must take.
     */
    private static double coarsestSpacing(TransferFunction f, double lo, double hi) {
        double origin = Math.floor(lo);
        double h = Math.scalb(1.0, Math.getExponent((hi - origin) / 64));
        while (true) {
            double worst = 0;
            for (ControlPoint cp : f.points()) {
                double x = cp.value();
                if (x < lo || x > hi) {
                    continue;
                }
                double a = origin + Math.floor((x - origin) / h) * h;
                double phi = (x - a) / h;
                double[] fa = exact(f, 1, a);
                double[] fb = exact(f, 1, a + h);
                double[] fx = exact(f, 1, x);
                for (int c = 0; c < 4; c++) {
                    worst = Math.max(worst, Math.abs(fx[c] - (fa[c] + phi * (fb[c] - fa[c]))));
                }
            }
            if (worst <= BOUND) {
                return h;
            }
            h /= 2;
        }
    }

    @Test
    void colourKinksGetExactlyTheCoarsestGridWithinTheBound() {
        TransferFunction one = tf(point(0, 0, 0, 0, 0.5), point(100.3, 1, 0.4, 0, 0.5), point(255, 1, 1, 1, 0.5));
        TransferFunction two = tf(point(3, 0, 0.2, 0, 0.1), point(50.3, 0.8, 0.2, 0.1, 0.1), point(50.45, 0.75, 0.22, 0.12, 0.11),
                point(181.7, 0.3, 0.1, 0.9, 0.6), point(250, 0.3, 0.1, 0.9, 0.6));
        // a kink in green alone, where green reaches the other (constant) channels' value 1
        TransferFunction green = tf(point(0, 1, 0, 1, 1), point(100.3, 1, 1, 1, 1), point(255, 1, 1, 1, 1));
        for (TransferFunction f : new TransferFunction[] {one, two, green}) {
            for (double[] range : new double[][] {{0, 255}, {2.5, 251}}) {
                double want = coarsestSpacing(f, range[0], range[1]);
                TransferTable t = TransferTable.build(f, range[0], range[1], 1);
                assertTrue(t.tabulated());
                assertEquals(want, 1 / t.invDelta(), 0, f + " over " + range[0] + ".." + range[1]);
                assertEquals(Math.ceil((range[1] - Math.floor(range[0])) / want), t.intervals(), 0);
                assertTrue(worstError(t, f, range[0], range[1], 1) <= BOUND);
            }
        }
    }

    @Test
    void opacityReachingOneStaysWithinTheBoundForEveryExponent() {
        TransferFunction full = tf(point(0, 1, 1, 1, 0), point(200, 1, 0.5, 0.2, 1), point(255, 1, 0.5, 0.2, 1));
        TransferFunction jump = tf(point(0, 1, 1, 1, 0), point(100, 1, 1, 1, 0), point(100.5, 1, 1, 1, 1), point(255, 1, 1, 1, 1));
        for (TransferFunction f : new TransferFunction[] {full, jump}) {
            for (double p : new double[] {0.25, 0.5, 0.9, 1.5, 3}) {
                TransferTable t = TransferTable.build(f, 0, 255, p);
                if (t.tabulated()) {
                    double worst = worstError(t, f, 0, 255, p);
                    assertTrue(worst <= BOUND, "p " + p + ": error " + worst + " with " + t.intervals() + " intervals");
                } else {
                    double[] got = new double[4];
                    for (double x = 0; x <= 255; x += 0.37) {
                        assertEquals(0, error(t, f, p, x, got), 1e-12);
                    }
                }
            }
        }
    }

    @Test
    void aTableMayHaveExactlyTwoToThe18IntervalsButNotMore() {
        // needs spacing 1/4 (its points lie on that grid): 65536 · 4 = 2^18 intervals; one more unit of range is too many
        TransferFunction narrow = tf(point(1000.5, 0, 0, 0, 0), point(1003.25, 1, 0.5, 0.1, 0.3), point(1006.75, 0, 0, 0, 0));
        TransferTable most = TransferTable.build(narrow, 0, 65536, 1);
        assertTrue(most.tabulated());
        assertEquals(TransferTable.MAX_INTERVALS, most.intervals());
        assertEquals(1 << 18, TransferTable.MAX_INTERVALS);
        assertTrue(!TransferTable.build(narrow, 0, 65537, 1).tabulated(), "2^18 + 4 intervals: exact evaluation");
    }

    @Test
    void aFunctionTheTableInterpolatesExactlyKeepsTheFirstGrid() {
        // colours and opacity linear between whole-number points and p = 1: linear interpolation between nodes is
        // exact, so no refinement is needed: the grid of power-of-two spacing with about 64 intervals or more
        TransferFunction ramp = tf(point(0, 0, 0, 0, 0), point(128, 1, 0.5, 0, 0.5), point(256, 1, 1, 1, 1));
        TransferTable t = TransferTable.build(ramp, 0, 255, 1);
        assertTrue(t.tabulated());
        assertEquals(0.5, t.invDelta(), 0, "spacing 2 = 2^floor(log2(255 / 64))");
        assertEquals(128, t.intervals());
        assertEquals(0, t.origin(), 0);
        assertTrue(worstError(t, ramp, 0, 255, 1) <= 2e-7, "float nodes only");
        TransferFunction line = tf(point(-100, 0, 0, 0, 0), point(5000, 1, 0.5, 0.25, 1));
        TransferTable shifted = TransferTable.build(line, 3.5, 4000, 1);
        assertTrue(shifted.tabulated());
        assertEquals(3, shifted.origin(), 0, "node 0 at floor(lo)");
        assertEquals(1.0 / 32, shifted.invDelta(), 0, "spacing 32 = 2^floor(log2(3997 / 64))");
        assertEquals(125, shifted.intervals(), "ceil(3997 / 32)");
        assertTrue(worstError(shifted, line, 3.5, 4000, 1) <= 2e-7, "float nodes only");
        TransferTable small = TransferTable.build(line, 40.5, 100, 1);
        assertEquals(40, small.origin(), 0);
        assertEquals(2, small.invDelta(), 0, "spacing 1/2 = 2^floor(log2(60 / 64))");
        assertEquals(120, small.intervals());
    }
}
