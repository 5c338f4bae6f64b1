package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.tf;

import org.junit.jupiter.api.Test;
import volvis.scene.TransferFunction;

/**
 * The table's adaptive refinement and its error bound, on functions where the right grid follows in closed form:
 * a quadratic corrected opacity (α linear, p = 2: α' = α(2 − α)), whose interpolation error on spacing h is
 * h²·|α''|/8 and whose documented sagitta bound (q − p)·|F'(q) − F'(p)|/4 is h²·|α''|/4; a square root (p = 1/2)
 * reaching α = 1, where the slope is infinite; and functions whose whole swing in an interval is at most the
 * bound (1/2048), which need no refinement at all. Every table is also checked against the exact corrected
 * function by brute force (TransferTableBoundTest.exact, written out in that test).
 */
class TransferTableRefinementTest {
    private static final double BOUND = 1.0 / 2048;

    /** The largest |lookup − exact| at 33 points of every interval of the table over [lo, hi]. */
    private static double worstError(TransferTable t, TransferFunction f, double lo, double hi, double p) {
        double spacing = 1 / t.invDelta();
        double[] got = new double[4];
        double worst = 0;
        for (int i = 0; i < t.intervals(); i++) {
            for (int j = 0; j <= 32; j++) {
                double x = Math.max(lo, Math.min(hi, t.origin() + (i + j / 32.0) * spacing));
                worst = Math.max(worst, error(t, f, p, x, got));
            }
        }
        return worst;
    }

    private static double error(TransferTable t, TransferFunction f, double p, double x, double[] got) {
        t.lookup(x, got);
        double[] want = TransferTableBoundTest.exact(f, p, x);
        double worst = 0;
        for (int c = 0; c < 4; c++) {
            worst = Math.max(worst, Math.abs(got[c] - want[c]));
        }
        return worst;
    }

    @Test
    void aQuadraticOpacityIsRefinedToTheCoarsestGridItsSagittaBoundAllows() {
        // α = v/160 up to 160, then 1; p = 2: α' = α(2 − α), α'' = −2/160². Over 0 .. 1023 the first grid has spacing 8
        // (2^floor(log2(1023/64))). Its true interpolation error there is 8²·2/160²/8 = 1/1600 > 1/2048: any correct
        // table refines. At spacing 4 the documented bound 4²·2/160²/4 = 1/3200 is within 1/2048, so the table stops there.
        // The top interval [156, 160] ends at α = 1, where d/dα of 1 − (1 − α)² is 0 (the tangent there is flat).
        TransferFunction ramp = tf(point(0, 0.3, 0.6, 0.9, 0), point(160, 0.3, 0.6, 0.9, 1), point(1023, 0.3, 0.6, 0.9, 1));
        TransferTable t = TransferTable.build(ramp, 0, 1023, 2);
        assertTrue(t.tabulated());
        assertEquals(0.25, t.invDelta(), 0, "spacing 4, refined once from the first grid of 8");
        assertEquals(256, t.intervals());
        double worst = worstError(t, ramp, 0, 1023, 2);
        assertTrue(worst <= BOUND, "error " + worst);
        assertEquals(4.0 * 4 * 2 / (160.0 * 160) / 8, worst, 2e-7, "the quadratic's interpolation error h²|α''|/8 at h = 4");
    }

    @Test
    void aSagittaBoundOfExactlyTheLimitIsNotTakenAsProven() {
        // α = v/128, p = 2: every node value α'(4i) = i(64 − i)/1024 is exact in float, so at spacing 4 (the first grid
        // over 0 .. 256) the documented bound of each curved interval is its sagitta bound 4²·2/128²/4 = 1/2048 exactly,
        // with no rounding to blur it: a bound equal to the limit is refined (the table's margin against rounding),
        // to spacing 2, where it is 1/8192.
        TransferFunction ramp = tf(point(0, 1, 1, 1, 0), point(128, 1, 1, 1, 1), point(256, 1, 1, 1, 1));
        TransferTable t = TransferTable.build(ramp, 0, 256, 2);
        assertTrue(t.tabulated());
        assertEquals(0.5, t.invDelta(), 0, "spacing 2");
        assertEquals(128, t.intervals());
        assertTrue(worstError(t, ramp, 0, 256, 2) <= BOUND);
    }

    @Test
    void theSquareRootsInfiniteSlopeAtOpacityOneIsNeverTakenForAFlatTangent() {
        // α = v over 0 .. 1, then 1; p = 1/2: α' = 1 − √(1 − v). On the last interval [1 − h, 1] linear interpolation
        // misses √h/4 at v = 1 − h/4: within 1/2048 only for h ≤ 2^-18, i.e. 2^19 intervals over 0 .. 2, more than a
        // table may have. A table, if made, must hold the bound there; else lookups are exact.
        TransferFunction root = tf(point(0, 0.5, 0.5, 0.5, 0), point(1, 0.5, 0.5, 0.5, 1), point(2, 0.5, 0.5, 0.5, 1));
        TransferTable t = TransferTable.build(root, 0, 2, 0.5);
        double[] got = new double[4];
        if (t.tabulated()) {
            double h = 1 / t.invDelta();
            for (int j = 0; j <= 256; j++) {
                double x = 1 - h * j / 64;
                double e = error(t, root, 0.5, x, got);
                assertTrue(e <= BOUND, "error " + e + " at " + x + " with " + t.intervals() + " intervals");
            }
        } else {
            for (int j = 0; j <= 2000; j++) {
                double x = j < 1000 ? 1 - Math.scalb(1.0, -j / 40) : (j - 1000) / 500.0;
                assertEquals(0, error(t, root, 0.5, x, got), 1e-15, "exact at " + x);
            }
        }
        assertFalse(t.tabulated(), "2^19 intervals would be needed");
    }

    @Test
    void constantFullOpacityWithAColourRampKeepsTheFirstGrid() {
        // p = 1/2 (the common half step) and α = 1 everywhere: α' = 1 exactly, and the colours are linear between
        // whole-number points (nodes of the first grid, spacing 2 over 0 .. 255): interpolation is exact, no refinement.
        TransferFunction f = tf(point(0, 0, 0, 0, 1), point(64, 1, 0.5, 0, 1), point(256, 0, 1, 1, 1));
        for (double p : new double[] {0.5, 0.25, 3}) {
            TransferTable t = TransferTable.build(f, 0, 255, p);
            assertTrue(t.tabulated(), "p " + p);
            assertEquals(128, t.intervals(), "p " + p + ": the first grid");
            assertTrue(worstError(t, f, 0, 255, p) <= 2e-7, "p " + p + ": float nodes only");
        }
    }

    @Test
    void aSwingBelowTheBoundInsideAnIntervalNeedsNoRefinement() {
        // α = a except a peak to 1 at 101, with 1 − a = R² so that α' = 1 − √(1 − α) swings from 1 − R to 1 and back
        // inside the first-grid interval [100, 102]: every lookup and every exact value there lie in [1 − R, 1], so the
        // error is at most R = 0.75/2048 without any refinement, though the curve is steep (the slope at the peak is
        // infinite) and linear interpolation misses the peak by R.
        double r = 0.75 * BOUND;
        double a = 1 - r * r;
        TransferFunction peak = tf(point(100, 1, 1, 1, a), point(101, 1, 1, 1, 1), point(102, 1, 1, 1, a));
        TransferTable t = TransferTable.build(peak, 0, 255, 0.5);
        assertTrue(t.tabulated());
        assertEquals(128, t.intervals(), "the first grid, spacing 2");
        double worst = worstError(t, peak, 0, 255, 0.5);
        assertTrue(worst <= r + 1e-7, "error " + worst);
        assertTrue(worst >= r - 1e-7, "the peak at 101 is missed by R: " + worst);
    }

    @Test
    void controlPointsOnNodesAreTheirNodesAtFloatPrecision() {
        // α = 1 at 98 and 102 and a at 100 (all nodes of the first grid, spacing 2 over 0 .. 255), p = 1/2, with
        // 1 − a = 2^-22 + 2^-40: α'(100) = x = 1 − √(1 − a) lies 2^-30 below 1 − 2^-11, the float the node holds. The
        // nodes of [98, 100] and [100, 102] therefore span exactly 1/2048, the largest swing the range bound accepts
        // (≤): both are kept on the first grid; a control point on a node counts as that node, at float precision.
        double oneMinusA = Math.scalb(1.0, -22) + Math.scalb(1.0, -40);
        double a = 1 - oneMinusA;
        assertEquals(oneMinusA, 1 - a, 0, "a is exact");
        double x = 1 - Math.sqrt(1 - a);
        assertEquals((float) (1 - BOUND), (float) x, 0, "the node holds 1 − 2^-11");
        assertTrue(x < 1 - BOUND, "the exact value lies below it");
        TransferFunction notch = tf(point(98, 0.2, 0.4, 0.8, 1), point(100, 0.2, 0.4, 0.8, a), point(102, 0.2, 0.4, 0.8, 1));
        TransferTable t = TransferTable.build(notch, 0, 255, 0.5);
        assertTrue(t.tabulated());
        assertEquals(128, t.intervals(), "the first grid");
        double[] got = new double[4];
        t.lookup(100, got);
        assertEquals((float) x, got[3], 0, "the node");
        double worst = worstError(t, notch, 0, 255, 0.5);
        assertTrue(worst <= BOUND, "error " + worst);
    }
}
