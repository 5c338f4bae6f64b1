package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.apache.commons.math3.stat.descriptive.SummaryStatistics;
import org.junit.jupiter.api.Test;

class PhantomsTest {

    @Test
    void everyKindIsMadeWithItsDimsTypeNameAndUnitSpacing() {
        for (String kind : Phantoms.kinds()) {
            Volume v = Phantoms.create(kind, 12, 10, 8);
            assertArrayEquals(new int[] {12, 10, 8}, v.dims(), kind);
            assertArrayEquals(new double[] {1, 1, 1}, v.spacing(), kind);
            VoxelType type = kind.equals("ct-phantom") ? VoxelType.UINT16 : VoxelType.UINT8;
            assertEquals(type, v.type(), kind);
            assertEquals(kind.replace('-', '_') + "_12x10x8_" + type.key(), v.name());
            assertTrue(v.max() > v.min(), kind + " is not constant");
            assertArrayEquals(new int[] {9, 9, 9}, Phantoms.create(kind, 9).dims());
        }
    }

    @Test
    void marschnerLobbStoresTheRoundedSignalAtEveryVoxel() {
        Volume v = Phantoms.create("marschner-lobb", 41);
        assertEquals("marschner_lobb_41x41x41_uint8", v.name());
        for (int z = 0; z < 41; z++) {
            for (int y = 0; y < 41; y++) {
                for (int x = 0; x < 41; x++) {
                    double rho = MarschnerLobb.STANDARD.value(-1 + x / 20.0, -1 + y / 20.0, -1 + z / 20.0);
                    assertEquals(Math.round(255 * rho), v.value(x, y, z), "at " + x + "," + y + "," + z);
                }
            }
        }
        Volume v16 = Phantoms.marschnerLobb(new int[] {21, 21, 21}, VoxelType.UINT16);
        assertEquals(Math.round(65535 * 0.6), v16.value(10, 10, 10));
        assertEquals(65535, v16.value(10, 10, 0));
    }

    @Test
    void rampIsExactlyLinear() {
        Volume v = Phantoms.create("ramp", 32);
        int a = 255 / 31;
        for (int x = 0; x < 32; x++) {
            assertEquals(a * x, v.value(x, 7, 19));
        }
        Volume big = Phantoms.create("ramp", 300, 2, 2);
        assertEquals(VoxelType.UINT16, big.type());
        assertEquals(299 * (65535 / 299), big.value(299, 1, 1));
        Volume general = Phantoms.ramp(new int[] {5, 6, 7}, VoxelType.UINT8, 3, 5, 7);
        assertEquals(3 * 4 + 5 * 5 + 7 * 6, general.value(4, 5, 6));
        assertThrows(IllegalArgumentException.class, () -> Phantoms.ramp(new int[] {5, 6, 7}, VoxelType.UINT8, 30, 30, 30));
    }

    @Test
    void sphereAndShellFollowTheirAnalyticFields() {
        int[] dims = {33, 29, 31};
        Phantoms.SphereField ball = Phantoms.SphereField.ball(dims, VoxelType.UINT8);
        Phantoms.SphereField shell = Phantoms.SphereField.shell(dims, VoxelType.UINT8);
        assertEquals(0.3 * 28, ball.radius(), 1e-12);
        assertEquals(16, ball.cx(), 0);
        assertEquals(14, ball.cy(), 0);
        Volume s = Phantoms.create("sphere", 33, 29, 31);
        Volume h = Phantoms.create("shell", 33, 29, 31);
        for (int z = 0; z < 31; z++) {
            for (int y = 0; y < 29; y++) {
                for (int x = 0; x < 33; x++) {
                    double r = Math.sqrt((x - 16.0) * (x - 16) + (y - 14.0) * (y - 14) + (z - 15.0) * (z - 15));
                    double ballTruth = 255 * Math.max(0, Math.min(1, 0.5 + (ball.radius() - r) / (2 * ball.halfWidth())));
                    double shellTruth = 255 * Math.max(0, 1 - Math.abs(r - shell.radius()) / shell.halfWidth());
                    assertEquals(ballTruth, s.value(x, y, z), 0.5 + 1e-9, "sphere at " + x + "," + y + "," + z);
                    assertEquals(shellTruth, h.value(x, y, z), 0.5 + 1e-9, "shell at " + x + "," + y + "," + z);
                }
            }
        }
        assertEquals(255, s.value(16, 14, 15));
        assertEquals(0, s.value(0, 0, 0));
        assertEquals(0, h.value(16, 14, 15));
    }

    @Test
    void ctPhantomHasItsTissueLevelsSmallNoiseAndIsDeterministic() {
        Volume v = Phantoms.create("ct-phantom", 96, 96, 72);
        assertEquals("ct_phantom_96x96x72_uint16", v.name());
        assertArrayEquals(v.toIntArray(), Phantoms.create("ct-phantom", 96, 96, 72).toIntArray(), "same voxels every run");
        assertTrue(v.max() <= 4095, "12-bit range, max " + v.max());
        assertEquals(0, v.min());
        assertEquals(0, v.value(0, 0, 0), "air");
        // along x through the centre: air, scalp, bone, brain, ventricle (at u = ±0.12 of the semi-axis)
        double cx = 47.5;
        double rx = 0.40 * 95;
        SummaryStatistics brain = new SummaryStatistics();
        for (int z = 30; z < 42; z++) {
            for (int y = 40; y < 56; y++) {
                brain.addValue(v.value((int) Math.round(cx + 0.5 * rx), y, z));
            }
        }
        assertEquals(Phantoms.CT_SOFT_TISSUE, brain.getMean(), 4);
        assertEquals(Phantoms.CT_NOISE_SIGMA, brain.getStandardDeviation(), 2.5);
        assertEquals(Phantoms.CT_BONE, v.value((int) Math.round(cx + 0.905 * rx), 47, 36), 5 * Phantoms.CT_NOISE_SIGMA);
        assertEquals(Phantoms.CT_SCALP, v.value((int) Math.round(cx + 0.975 * rx), 47, 36), 5 * Phantoms.CT_NOISE_SIGMA);
        int vy = (int) Math.round(47.5 - 0.05 * 0.46 * 95);
        int vz = (int) Math.round(35.5 + 0.05 * 0.44 * 71);
        assertEquals(Phantoms.CT_CSF, v.value((int) Math.round(cx + 0.12 * rx), vy, vz), 5 * Phantoms.CT_NOISE_SIGMA);
        assertEquals(Phantoms.CT_CSF, v.value((int) Math.round(cx - 0.12 * rx), vy, vz), 5 * Phantoms.CT_NOISE_SIGMA);
        assertEquals(0, v.value((int) Math.round(cx + 1.05 * rx), 47, 36), "air beside the head");
    }

    @Test
    void badKindsAndDimsAreClearErrors() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Phantoms.create("cube", 8));
        assertTrue(e.getMessage().contains("'cube'") && e.getMessage().contains("marschner-lobb"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> Phantoms.create("sphere", 1));
        assertTrue(e.getMessage().contains("1x1x1"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Phantoms.create("sphere", 0, 4, 4));
        assertThrows(IllegalArgumentException.class, () -> Phantoms.create("ramp", 100000, 100000, 100000));
        assertThrows(IllegalArgumentException.class, () -> Phantoms.create(null, 8));
    }
}
