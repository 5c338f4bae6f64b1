package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class MarschnerLobbTest {
    private static final MarschnerLobb ML = MarschnerLobb.STANDARD;

    @Test
    void hasThePapersParametersAndKnownValues() {
        assertEquals(6, ML.frequency());
        assertEquals(0.25, ML.alpha());
        // origin: (1 - 0 + α(1 + cos 12π)) / (2(1 + α)) = 1.5 / 2.5
        assertEquals(0.6, ML.value(0, 0, 0), 1e-15);
        // (0, 0, -1) is the maximum 1; z = 1 with ρr = -1 (12·cos(πr/2) = 11) is the minimum 0
        assertEquals(1, ML.value(0, 0, -1), 1e-15);
        double r = 2 / Math.PI * Math.acos(11.0 / 12);
        assertEquals(0, ML.value(r, 0, 1), 1e-15);
        assertEquals(0, ML.value(0, r, 1), 1e-15);
    }

    @Test
    void staysWithinZeroToOne() {
        Random rnd = new Random(1);
        double lo = 1;
        double hi = 0;
        for (int k = 0; k < 100000; k++) {
            double v = ML.value(2 * rnd.nextDouble() - 1, 2 * rnd.nextDouble() - 1, 2 * rnd.nextDouble() - 1);
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        assertTrue(lo >= 0 && hi <= 1, lo + " .. " + hi);
        assertTrue(lo < 0.05 && hi > 0.95, "the signal spans its range: " + lo + " .. " + hi);
    }

    @Test
    void gradientMatchesFiniteDifferencesOfTheValue() {
        Random rnd = new Random(2);
        double[] g = new double[3];
        double h = 1e-6;
        for (int k = 0; k < 2000; k++) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            ML.gradient(x, y, z, g);
            double dx = (ML.value(x + h, y, z) - ML.value(x - h, y, z)) / (2 * h);
            double dy = (ML.value(x, y + h, z) - ML.value(x, y - h, z)) / (2 * h);
            double dz = (ML.value(x, y, z + h) - ML.value(x, y, z - h)) / (2 * h);
            assertEquals(dx, g[0], 1e-6 * (1 + Math.abs(dx)));
            assertEquals(dy, g[1], 1e-6 * (1 + Math.abs(dy)));
            assertEquals(dz, g[2], 1e-6 * (1 + Math.abs(dz)));
        }
        ML.gradient(0, 0, 0.5, g);
        assertEquals(0, g[0], 0);
        assertEquals(0, g[1], 0);
        assertEquals(-Math.PI / 2 * Math.cos(Math.PI / 4) / 2.5, g[2], 1e-15);
    }

    @Test
    void voxelAndSignalCoordinatesMapTheGridOntoMinusOneToOne() {
        assertEquals(-1, MarschnerLobb.toSignal(0, 41), 0);
        assertEquals(0, MarschnerLobb.toSignal(20, 41), 1e-15);
        assertEquals(1, MarschnerLobb.toSignal(40, 41), 1e-15);
        assertEquals(0.05, MarschnerLobb.signalPerVoxel(41), 1e-15);
        Random rnd = new Random(3);
        for (int k = 0; k < 100; k++) {
            double v = 80 * rnd.nextDouble();
            assertEquals(v, MarschnerLobb.toVoxel(MarschnerLobb.toSignal(v, 81), 81), 1e-12);
        }
        assertEquals(ML.value(-0.5, 0, 0.25), ML.valueAtVoxel(10, 20, 25, 41, 41, 41), 1e-15);
        assertThrows(IllegalArgumentException.class, () -> MarschnerLobb.toSignal(0, 1));
        assertThrows(IllegalArgumentException.class, () -> new MarschnerLobb(0, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new MarschnerLobb(6, Double.NaN));
    }
}
