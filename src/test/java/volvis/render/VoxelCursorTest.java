package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.BrickedVoxels;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/** The per-thread cursor returns exactly the shared sampler's values, and its MIP equals the brute-force maximum. */
class VoxelCursorTest {

    private static Volume noisy(boolean sixteen) {
        Random random = new Random(3);
        int[] dims = {13, 9, 7};
        int n = dims[0] * dims[1] * dims[2];
        if (sixteen) {
            short[] d = new short[n];
            for (int i = 0; i < n; i++) {
                d[i] = (short) (random.nextInt(3) == 0 ? random.nextInt(65536) : 500);
            }
            return Volume.ofShorts("s", dims, new double[] {1, 1, 1}, d);
        }
        byte[] d = new byte[n];
        for (int i = 0; i < n; i++) {
            d[i] = (byte) (random.nextInt(3) == 0 ? random.nextInt(256) : 40);
        }
        return Volume.ofBytes("b", dims, new double[] {1, 1, 1}, d);
    }

    @Test
    void cursorMatchesTheSamplerAlongRaysAndAtRandom() {
        Random random = new Random(8);
        for (boolean sixteen : new boolean[] {false, true}) {
            Volume v = noisy(sixteen);
            for (Filter f : Filter.values()) {
                Sampler reference = Sampler.of(f, v);
                VoxelCursor cursor = new VoxelSampler(f, v, BrickedVoxels.linear(v)).cursor();
                for (int ray = 0; ray < 300; ray++) {
                    double x = -0.3 + random.nextDouble() * 12.6;
                    double y = -0.3 + random.nextDouble() * 8.6;
                    double z = -0.3 + random.nextDouble() * 6.6;
                    double dx = (random.nextDouble() - 0.5) * 0.7;
                    double dy = (random.nextDouble() - 0.5) * 0.7;
                    double dz = ray % 5 == 0 ? 0 : (random.nextDouble() - 0.5) * 0.7;
                    int count = 1 + random.nextInt(40);
                    double brute = Double.NEGATIVE_INFINITY;
                    for (int k = 0; k < count; k++) {
                        double s = reference.sample(x + k * dx, y + k * dy, z + k * dz);
                        assertEquals(s, cursor.sample(x + k * dx, y + k * dy, z + k * dz), 0, f + " sample " + k);
                        brute = Math.max(brute, s);
                    }
                    int split = random.nextInt(count + 1);
                    double m = cursor.maximum(x, y, z, dx, dy, dz, 0, split, Double.NEGATIVE_INFINITY);
                    m = cursor.maximum(x, y, z, dx, dy, dz, split, count, m);
                    assertEquals(brute, m, 0, f + " maximum over " + count + " samples");
                }
            }
        }
    }
}
