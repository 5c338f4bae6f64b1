package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;

class CompositeTransferTableTest {
    private static void assertWithinBound(TransferTable table, TransferFunction tf, double lo, double hi, double p) {
        Random random = new Random(11);
        double[] got = new double[4];
        double[] want = new double[4];
        double worst = 0;
        double worstValue = Double.NaN;
        for (int n = 0; n < 50_000; n++) {
            double v = lo + random.nextDouble() * (hi - lo);
            table.lookup(v, got);
            tf.evaluate(v, want);
            want[3] = p == 1 ? want[3] : 1 - Math.pow(1 - want[3], p);
            for (int c = 0; c < 4; c++) {
                double e = Math.abs(want[c] - got[c]);
                if (e > worst) {
                    worst = e;
                    worstValue = v;
                }
            }
        }
        assertTrue(worst < 1.0 / 1024, "error " + worst + " at value " + worstValue + ", p = " + p);
        // the ends and the control points
        for (ControlPoint cp : tf.points()) {
            if (cp.value() >= lo && cp.value() <= hi) {
                table.lookup(cp.value(), got);
                assertEquals(1 - Math.pow(1 - cp.opacity(), p), got[3], 1.0 / 1024);
            }
        }
    }

    @Test
    void tablesStayWithinOneOver1024OfTheExactCorrectedFunction() {
        TransferFunction ramp = tf(point(0, 0, 0, 0, 0), point(255, 1, 1, 1, 1));
        TransferFunction peaks = tf(point(10, 0, 0, 0, 0), point(60, 1, 0.2, 0, 0.9), point(61, 0, 1, 0, 0.1),
                point(200, 0, 0, 1, 0.6), point(250, 1, 1, 1, 0));
        for (double p : new double[] {1, 2, 0.5, 7.3}) {
            for (TransferFunction tf : new TransferFunction[] {ramp, peaks}) {
                TransferTable t = TransferTable.build(tf, 0, 255, p);
                assertWithinBound(t, tf, 0, 255, p);
            }
        }
    }

    @Test
    void smoothFunctionsAreTabulatedAndCliffsFallBackToExactEvaluation() {
        TransferFunction gentle = tf(point(0, 0, 0, 0, 0), point(255, 1, 1, 1, 0.5));
        assertTrue(TransferTable.build(gentle, 0, 255, 1).tabulated());
        assertTrue(TransferTable.build(gentle, 0, 255, 2).tabulated());
        TransferFunction cliff = tf(point(1000, 0, 0, 0, 0), point(1000.001, 1, 1, 1, 1));
        TransferTable t = TransferTable.build(cliff, 0, 65535, 1);
        assertFalse(t.tabulated());
        assertWithinBound(t, cliff, 0, 65535, 1);
    }

    @Test
    void valuesOutsideTheRangeAndNaNAreClamped() {
        TransferFunction ramp = tf(point(0, 0, 0, 0, 0), point(100, 1, 1, 1, 1));
        TransferTable t = TransferTable.build(ramp, 0, 100, 1);
        double[] out = new double[4];
        t.lookup(-5, out);
        assertEquals(0, out[3], 0);
        t.lookup(1e9, out);
        assertEquals(1, out[3], 1e-7);
        t.lookup(Double.NaN, out);
        assertEquals(0, out[3], 0);
    }

    @Test
    void opacityCorrectionIsExactAtItsEnds() {
        assertEquals(0, TransferTable.correctOpacity(0, 0.3), 0);
        assertEquals(1, TransferTable.correctOpacity(1, 0.3), 0);
        assertEquals(0.5, TransferTable.correctOpacity(0.5, 1), 0);
        assertEquals(0.75, TransferTable.correctOpacity(0.5, 2), 1e-15);
        assertEquals(1 - Math.sqrt(0.5), TransferTable.correctOpacity(0.5, 0.5), 1e-15);
    }
}
