package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.View;

/**
 * The camera's axes for views with azimuth, elevation and roll all non-zero, against SCENE.md's formulas written
 * out here component by component: W = (sin a·cos e, sin e, cos a·cos e), U = (cos a, 0, −sin a), V = W × U, and
 * the roll U' = cos r·U + sin r·V, V' = −sin r·U + cos r·V. Also the exact sines at multiples of 90°, the closed
 * box of {@link Camera#contains} and the arguments the camera refuses.
 */
class CameraAxesTest {
    private static final double[] BOX = {5, 3, 7};

    /** SCENE.md's axes {W, U', V'} for (a, e, r) in degrees, computed without the camera's code. */
    private static double[][] sceneAxes(double a, double e, double r) {
        double sa = Math.sin(Math.toRadians(a));
        double ca = Math.cos(Math.toRadians(a));
        double se = Math.sin(Math.toRadians(e));
        double ce = Math.cos(Math.toRadians(e));
        double sr = Math.sin(Math.toRadians(r));
        double cr = Math.cos(Math.toRadians(r));
        double[] w = {sa * ce, se, ca * ce};
        double[] u = {ca, 0, -sa};
        // V = W × U, every term written out (none dropped because U has no y component)
        double[] v = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]};
        double[] rolledU = new double[3];
        double[] rolledV = new double[3];
        for (int i = 0; i < 3; i++) {
            rolledU[i] = cr * u[i] + sr * v[i];
            rolledV[i] = -sr * u[i] + cr * v[i];
        }
        return new double[][] {w, rolledU, rolledV};
    }

    private static void assertAxes(double a, double e, double r) {
        Camera c = new Camera(new View(a, e, r, 1, 0, 0), BOX, 9, 7);
        double[][] expected = sceneAxes(a, e, r);
        String view = "a=" + a + " e=" + e + " r=" + r;
        assertArrayEquals(expected[0], c.w(), 1e-12, "W at " + view);
        assertArrayEquals(expected[1], c.u(), 1e-12, "U at " + view);
        assertArrayEquals(expected[2], c.v(), 1e-12, "V at " + view);
    }

    @Test
    void rolledAxesFollowSceneMdWhenEveryAngleIsNonZero() {
        double[][] views = {{30, 20, 10}, {-130, -55, 200}, {75, 40, -35}, {200, -10, 95}, {10, 85, 300}, {-45, 60, 135}};
        for (double[] v : views) {
            assertAxes(v[0], v[1], v[2]);
        }
        Random random = new Random(97);
        for (int n = 0; n < 300; n++) {
            double a = 1 + random.nextDouble() * 358;
            double e = (random.nextBoolean() ? 1 : -1) * (1 + random.nextDouble() * 88);
            double r = 1 + random.nextDouble() * 358;
            assertAxes(a, e, r);
        }
    }

    @Test
    void rollTurnsUTowardsVAndVAwayFromU() {
        // a = 30, e = 40 unrolled: a small positive roll moves U' towards V and V' towards −U (SCENE.md's signs)
        double[][] flat = sceneAxes(30, 40, 0);
        Camera rolled = new Camera(new View(30, 40, 20, 1, 0, 0), BOX, 9, 7);
        double[] u = rolled.u();
        double[] v = rolled.v();
        double uAlongV = u[0] * flat[2][0] + u[1] * flat[2][1] + u[2] * flat[2][2];
        double vAlongU = v[0] * flat[1][0] + v[1] * flat[1][1] + v[2] * flat[1][2];
        assertEquals(Math.sin(Math.toRadians(20)), uAlongV, 1e-12);
        assertEquals(-Math.sin(Math.toRadians(20)), vAlongU, 1e-12);
    }

    @Test
    void rayOriginsOfARolledTiltedViewFollowThePixelFormula() {
        double a = -60;
        double e = 25;
        double r = 50;
        View view = new View(a, e, r, 1.5, 0.4, -0.3);
        int width = 6;
        int height = 5;
        Camera c = new Camera(view, BOX, width, height);
        double[][] axes = sceneAxes(a, e, r);
        double s = Math.sqrt(25 + 9 + 49) / (5 * 1.5);
        double[] centre = {2.5, 1.5, 3.5};
        double[] p = new double[3];
        for (int py = 0; py < height; py++) {
            for (int px = 0; px < width; px++) {
                double along = 0.4 + (px + 0.5 - width / 2.0) * s;
                double up = -0.3 + (height / 2.0 - py - 0.5) * s;
                c.worldFromImage(px + 0.5, py + 0.5, p);
                for (int i = 0; i < 3; i++) {
                    assertEquals(centre[i] + axes[1][i] * along + axes[2][i] * up, p[i], 1e-12,
                            "pixel " + px + "," + py + " axis " + i);
                }
            }
        }
        // the ray runs along −W: from the box centre it leaves the box where the slab test of −W says
        double[] t = new double[2];
        assertTrue(c.clip(centre[0], centre[1], centre[2], t));
        double exit = Double.POSITIVE_INFINITY;
        for (int i = 0; i < 3; i++) {
            double d = -axes[0][i];
            if (d != 0) {
                exit = Math.min(exit, Math.max((0 - centre[i]) / d, (BOX[i] - centre[i]) / d));
            }
        }
        assertEquals(exit, t[1], 1e-12);
        assertEquals(-exit, t[0], 1e-12, "the box is symmetric about its centre");
    }

    @Test
    void sinesAndCosinesAreExactAtEveryMultipleOfNinetyDegrees() {
        double[] sines = {0, 1, 0, -1};
        double[] cosines = {1, 0, -1, 0};
        for (int k = -12; k <= 12; k++) {
            double degrees = 90.0 * k;
            int quarter = Math.floorMod(k, 4);
            assertEquals(sines[quarter], Camera.sinDeg(degrees), 0, "sin " + degrees);
            assertEquals(cosines[quarter], Camera.cosDeg(degrees), 0, "cos " + degrees);
        }
        Random random = new Random(5);
        for (int n = 0; n < 200; n++) {
            double degrees = random.nextDouble() * 1440 - 720;
            assertEquals(Math.sin(Math.toRadians(degrees)), Camera.sinDeg(degrees), 1e-15);
            assertEquals(Math.cos(Math.toRadians(degrees)), Camera.cosDeg(degrees), 1e-15);
        }
    }

    @Test
    void axisViewsGiveExactAxesWithoutNegativeZeros() {
        for (double a = -360; a <= 360; a += 90) {
            for (double e : new double[] {-180, -90, 0, 90, 180, 270}) {
                for (double r = -180; r <= 270; r += 90) {
                    Camera c = new Camera(new View(a, e, r, 1, 0, 0), BOX, 4, 4);
                    double[][] expected = sceneAxes(a, e, r);
                    double[][] got = {c.w(), c.u(), c.v()};
                    for (int axis = 0; axis < 3; axis++) {
                        for (int i = 0; i < 3; i++) {
                            double want = Math.rint(expected[axis][i]) + 0.0;
                            String where = "a=" + a + " e=" + e + " r=" + r + " axis " + axis + "[" + i + "]";
                            // exact, and a zero is +0.0 (Double.equals tells the two zeros apart)
                            assertEquals(Double.valueOf(want), Double.valueOf(got[axis][i]), where);
                        }
                    }
                }
            }
        }
    }

    @Test
    void theBoxIsClosedOnEveryFace() {
        Camera c = new Camera(View.DEFAULT, BOX, 4, 4);
        double[][] inside = {{0, 1, 1}, {5, 1, 1}, {1, 0, 1}, {1, 3, 1}, {1, 1, 0}, {1, 1, 7}, {0, 0, 0}, {5, 3, 7}};
        for (double[] p : inside) {
            assertTrue(c.contains(p[0], p[1], p[2]), p[0] + "," + p[1] + "," + p[2]);
        }
        double d = 1e-9;
        double[][] outside = {{-d, 1, 1}, {5 + d, 1, 1}, {1, -d, 1}, {1, 3 + d, 1}, {1, 1, -d}, {1, 1, 7 + d}};
        for (double[] p : outside) {
            assertFalse(c.contains(p[0], p[1], p[2]), p[0] + "," + p[1] + "," + p[2]);
        }
    }

    @Test
    void oneByOneImagesAreAllowedAndBadArgumentsRefused() {
        Camera single = new Camera(View.DEFAULT, BOX, 1, 1);
        assertEquals(1, single.width());
        assertEquals(1, single.height());
        assertEquals(Math.sqrt(83), single.pixelSize(), 1e-12);
        double[] p = new double[3];
        single.worldFromImage(0.5, 0.5, p);
        assertArrayEquals(new double[] {2.5, 1.5, 3.5}, p, 1e-12);
        Camera wide = new Camera(new View(0, 0, 0, 2, 0, 0), BOX, 8, 3);
        assertEquals(8, wide.width());
        assertEquals(3, wide.height());
        assertEquals(Math.sqrt(83) / (3 * 2), wide.pixelSize(), 1e-12);
        assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, BOX, 0, 4));
        assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, BOX, 4, 0));
        assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, null, 4, 4));
        assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, new double[] {1, 1}, 4, 4));
        assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, new double[] {1, 1, 1, 1}, 4, 4));
        for (double bad : new double[] {-1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new Camera(View.DEFAULT, new double[] {1, bad, 1}, 4, 4),
                    "extent " + bad);
        }
        // a flat box (one extent 0) is geometry the camera handles
        assertNotEquals(0, new Camera(View.DEFAULT, new double[] {2, 0, 2}, 4, 4).pixelSize());
    }
}
