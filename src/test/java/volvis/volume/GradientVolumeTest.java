package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Gradients against exact derivatives (ramps), analytic normals (spheres) and brute-force differences. */
class GradientVolumeTest {

    @Test
    void linearRampGivesItsExactGradientEverywhereIncludingBordersWithAnisotropicSpacing() {
        int[] dims = {7, 5, 4};
        double[] spacing = {0.5, 2, 1.25};
        Volume v = Phantoms.ramp(dims, VoxelType.UINT16, 300, 500, 700).withSpacing(spacing);
        GradientVolume g = v.gradients();
        double[] expected = {300 / 0.5, 500 / 2.0, 700 / 1.25};
        double length = Math.sqrt(expected[0] * expected[0] + expected[1] * expected[1] + expected[2] * expected[2]);
        double[] out = new double[3];
        for (int z = 0; z < 4; z++) {
            for (int y = 0; y < 5; y++) {
                for (int x = 0; x < 7; x++) {
                    g.gradient(x, y, z, out);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(expected[c], out[c], 1e-9, "component " + c + " at " + x + "," + y + "," + z);
                    }
                    VoxelGradient vg = g.getGradient(x, y, z);
                    assertEquals(expected[0], vg.x(), 1e-9);
                    assertEquals(length, vg.mag(), 1e-4);
                    assertEquals(length, g.magnitude(x, y, z), 1e-4);
                }
            }
        }
        assertEquals(length, g.maxMagnitude(), 1e-4);
        Random r = new Random(1);
        for (int k = 0; k < 200; k++) {
            double x = -1 + 8 * r.nextDouble();
            double y = -1 + 6 * r.nextDouble();
            double z = -1 + 5 * r.nextDouble();
            g.interpolate(x, y, z, out);
            assertEquals(expected[1], out[1], 1e-9);
            assertEquals(length, g.interpolatedMagnitude(x, y, z), 1e-9);
            g.nearest(x, y, z, out);
            assertEquals(expected[2], out[2], 1e-9);
        }
    }

    @Test
    void everyVoxelMatchesTheCentralOrOneSidedDifference() {
        for (VoxelType type : VoxelType.values()) {
            Volume v = SamplerTest.randomVolume(6, 5, 7, type, 2).withSpacing(new double[] {0.7, 1.3, 2.1});
            GradientVolume g = GradientVolume.compute(v);
            float max = 0;
            for (int z = 0; z < 7; z++) {
                for (int y = 0; y < 5; y++) {
                    for (int x = 0; x < 6; x++) {
                        VoxelGradient vg = g.getGradient(x, y, z);
                        float[] got = {vg.x(), vg.y(), vg.z()};
                        for (int axis = 0; axis < 3; axis++) {
                            double expected = difference(v, x, y, z, axis);
                            assertEquals(expected, got[axis], tolerance(expected), type + " axis " + axis + " at " + x + "," + y + "," + z);
                        }
                        max = Math.max(max, g.magnitude(x, y, z));
                    }
                }
            }
            assertEquals(max, g.maxMagnitude(), 0);
        }
    }

    /** Gradients are stored as floats: a relative 1e-6. */
    private static double tolerance(double expected) {
        return 1e-6 * (1 + Math.abs(expected));
    }

    /** The textbook difference along one axis: (f+ - f-)/(2h) inside, (f1 - f0)/h at a border. */
    private static double difference(Volume v, int x, int y, int z, int axis) {
        int[] p = {x, y, z};
        int[] n = v.dims();
        double h = v.spacing(axis);
        int[] lo = p.clone();
        int[] hi = p.clone();
        if (p[axis] == 0) {
            hi[axis] = 1;
        } else if (p[axis] == n[axis] - 1) {
            lo[axis] = p[axis] - 1;
        } else {
            lo[axis] = p[axis] - 1;
            hi[axis] = p[axis] + 1;
        }
        return (v.value(hi[0], hi[1], hi[2]) - v.value(lo[0], lo[1], lo[2])) / ((hi[axis] - lo[axis]) * h);
    }

    @Test
    void sphereGradientsPointAlongTheAnalyticNormalAtTheSurface() {
        int[] dims = {48, 48, 48};
        Volume v = Phantoms.sphere(dims, VoxelType.UINT16);
        Phantoms.SphereField f = Phantoms.SphereField.ball(dims, VoxelType.UINT16);
        GradientVolume g = v.gradients();
        double slope = f.top() / (2 * f.halfWidth()); // |∇| of the ramp across the surface
        Random r = new Random(3);
        double[] out = new double[3];
        double worstAngle = 0;
        double worstMagnitude = 0;
        for (int k = 0; k < 2000; k++) {
            // a random direction; the point on the analytic isosurface r = R
            double ux = r.nextGaussian();
            double uy = r.nextGaussian();
            double uz = r.nextGaussian();
            double len = Math.sqrt(ux * ux + uy * uy + uz * uz);
            ux /= len;
            uy /= len;
            uz /= len;
            g.interpolate(f.cx() + f.radius() * ux, f.cy() + f.radius() * uy, f.cz() + f.radius() * uz, out);
            double m = Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
            // values fall outwards, so the gradient points to the centre: -u
            double cos = -(out[0] * ux + out[1] * uy + out[2] * uz) / m;
            worstAngle = Math.max(worstAngle, Math.toDegrees(Math.acos(Math.min(1, cos))));
            worstMagnitude = Math.max(worstMagnitude, Math.abs(m / slope - 1));
        }
        System.out.printf("sphere 48^3 uint16 gradient at the surface: worst direction error %.3f deg, "
                + "worst magnitude error %.3f %%%n", worstAngle, 100 * worstMagnitude);
        assertTrue(worstAngle < 0.25, "direction error " + worstAngle + " deg (tolerance 0.25)");
        assertTrue(worstMagnitude < 0.01, "magnitude error " + worstMagnitude + " (tolerance 1 %)");

        // the 8-bit sphere: quantisation to 0..255 costs accuracy, but directions stay within a few degrees
        Volume v8 = Phantoms.sphere(dims, VoxelType.UINT8);
        double worst8 = 0;
        for (int k = 0; k < 2000; k++) {
            double ux = r.nextGaussian();
            double uy = r.nextGaussian();
            double uz = r.nextGaussian();
            double len = Math.sqrt(ux * ux + uy * uy + uz * uz);
            v8.gradients().interpolate(f.cx() + f.radius() * ux / len, f.cy() + f.radius() * uy / len,
                    f.cz() + f.radius() * uz / len, out);
            double m = Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
            double cos = -(out[0] * ux + out[1] * uy + out[2] * uz) / (m * len);
            worst8 = Math.max(worst8, Math.toDegrees(Math.acos(Math.min(1, cos))));
        }
        System.out.printf("sphere 48^3 uint8 gradient at the surface: worst direction error %.3f deg%n", worst8);
        assertTrue(worst8 < 2, "8-bit direction error " + worst8 + " deg (tolerance 2)");
    }

    @Test
    void anAxisWithOneVoxelHasZeroGradientAndNothingIsNaN() {
        Volume slab = SamplerTest.volume(5, 1, 4, VoxelType.UINT8, (x, y, z) -> 10 * x + 3 * z * z);
        GradientVolume g = slab.gradients();
        double[] out = new double[3];
        for (int z = 0; z < 4; z++) {
            for (int x = 0; x < 5; x++) {
                g.gradient(x, 0, z, out);
                assertEquals(10, out[0], 1e-9);
                assertEquals(0, out[1], 0);
                assertEquals(difference(slab, x, 0, z, 2), out[2], 1e-6);
            }
        }
        g.interpolate(2.5, 0.7, 1.5, out);
        assertEquals(0, out[1], 0);
        assertEquals(10, out[0], 1e-9);

        Volume single = SamplerTest.volume(1, 1, 1, VoxelType.UINT16, (x, y, z) -> 999);
        GradientVolume one = single.gradients();
        one.interpolate(0.3, -2, 5, out);
        assertEquals(0, out[0] * out[0] + out[1] * out[1] + out[2] * out[2], 0);
        one.nearest(Double.NaN, 4, -4, out);
        assertEquals(0, out[0] + out[1] + out[2], 0);
        assertEquals(0, one.maxMagnitude(), 0);
        assertEquals(0, one.interpolatedMagnitude(0, 0, 0), 0);
    }

    @Test
    void interpolationIsTrilinearBetweenVoxelsAndNearestRoundsHalfUp() {
        Volume v = SamplerTest.randomVolume(5, 6, 4, VoxelType.UINT16, 4);
        GradientVolume g = v.gradients();
        Random r = new Random(5);
        double[] out = new double[3];
        double[] corner = new double[3];
        for (int k = 0; k < 300; k++) {
            double x = -1 + 6 * r.nextDouble();
            double y = -1 + 7 * r.nextDouble();
            double z = -1 + 5 * r.nextDouble();
            g.interpolate(x, y, z, out);
            double cx = Math.max(0, Math.min(4, x));
            double cy = Math.max(0, Math.min(5, y));
            double cz = Math.max(0, Math.min(3, z));
            double[] expected = new double[3];
            // brute force: Σ over the eight corners of the tent weights
            for (int c = 0; c < 8; c++) {
                int ix = Math.min((int) cx + (c & 1), 4);
                int iy = Math.min((int) cy + ((c >> 1) & 1), 5);
                int iz = Math.min((int) cz + ((c >> 2) & 1), 3);
                double w = Math.max(0, 1 - Math.abs(cx - ix)) * Math.max(0, 1 - Math.abs(cy - iy)) * Math.max(0, 1 - Math.abs(cz - iz));
                if ((c & 1) == 1 && ix == (int) cx || (c & 2) == 2 && iy == (int) cy || (c & 4) == 4 && iz == (int) cz) {
                    continue; // clamped duplicate corner on the far face
                }
                g.gradient(ix, iy, iz, corner);
                for (int a = 0; a < 3; a++) {
                    expected[a] += w * corner[a];
                }
            }
            for (int a = 0; a < 3; a++) {
                assertEquals(expected[a], out[a], 1e-6 * (1 + Math.abs(expected[a])), "component " + a);
            }
            assertEquals(Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]), g.interpolatedMagnitude(x, y, z), 1e-9);
            g.nearest(x, y, z, out);
            g.gradient((int) Math.floor(cx + 0.5), (int) Math.floor(cy + 0.5), (int) Math.floor(cz + 0.5), corner);
            assertEquals(corner[0], out[0], 0);
            assertEquals(corner[2], out[2], 0);
        }
        assertThrows(IndexOutOfBoundsException.class, () -> g.gradient(5, 0, 0, new double[3]));
    }

    @Test
    void gradientsAreComputedOnceOnFirstUseAndDependOnSpacing() {
        Volume v = Phantoms.ramp(new int[] {4, 4, 4}, VoxelType.UINT8, 20, 0, 0);
        assertFalse(v.hasGradients());
        v.min();
        v.histogram();
        assertFalse(v.hasGradients(), "statistics must not compute gradients");
        GradientVolume g = v.gradients();
        assertTrue(v.hasGradients());
        assertSame(g, v.gradients());
        Volume stretched = v.withSpacing(new double[] {4, 1, 1});
        assertFalse(stretched.hasGradients());
        assertEquals(5, stretched.gradients().getGradient(1, 1, 1).x(), 1e-9);
        assertEquals(20, v.gradients().getGradient(1, 1, 1).x(), 1e-9);
    }
}
