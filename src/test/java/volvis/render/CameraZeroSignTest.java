package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.scene.View;

/**
 * {@link Camera#w()}, {@link Camera#u()} and {@link Camera#v()} return +0.0, never −0.0, for a zero component (as
 * documented): looking straight down (elevation 90°) from a negative azimuth, sin a·cos e = −0.5·0 is −0.0 in IEEE
 * arithmetic, which W must not hand on (a caller dividing by it would get −∞ for +∞).
 */
class CameraZeroSignTest {
    private static void assertPositiveZero(double x, String what) {
        assertEquals(0L, Double.doubleToRawLongBits(x), what + " is " + x + ", not +0.0");
    }

    @Test
    void zeroComponentsOfTheAxesArePositiveZeros() {
        for (double a : new double[] {-30, -150, 210}) {
            Camera c = new Camera(new View(a, 90, 0, 1, 0, 0), new double[] {4, 5, 6}, 8, 8);
            double[] w = c.w();
            // W = (sin a·cos 90°, 1, cos a·cos 90°) = (0, 1, 0) exactly
            assertPositiveZero(w[0], "W.x at a=" + a);
            assertPositiveZero(w[2], "W.z at a=" + a);
            assertEquals(1, w[1], 0);
            // U = (cos a, 0, −sin a): its y is 0
            assertPositiveZero(c.u()[1], "U.y at a=" + a);
        }
        // a = 90°, e = 90°: W = (1·0, 1, 0·0), U = (0, 0, −1); V = W × U = (−1, 0, 0): zeros in W, U and V
        Camera down = new Camera(new View(-90, 90, 0, 1, 0, 0), new double[] {4, 5, 6}, 8, 8);
        assertPositiveZero(down.w()[0], "W.x at a=-90");
        assertPositiveZero(down.w()[2], "W.z at a=-90");
        assertPositiveZero(down.u()[0], "U.x at a=-90");
        assertPositiveZero(down.v()[1], "V.y at a=-90");
        assertPositiveZero(down.v()[2], "V.z at a=-90");
    }

    @Test
    void aTinyNegativeElevationGivesAPositiveZeroUp() {
        // e = −4.9e−324°: in radians it rounds to −0.0, and sin(−0.0) = −0.0; W.y must still be +0.0
        Camera c = new Camera(new View(30, -Double.MIN_VALUE, 0, 1, 0, 0), new double[] {4, 5, 6}, 8, 8);
        assertPositiveZero(c.w()[1], "W.y at e = -MIN_VALUE");
        assertEquals(0.5, c.w()[0], 1e-15);
    }
}
