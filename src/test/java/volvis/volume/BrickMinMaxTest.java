package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The brick table (ranges and histograms) against a brute-force scan of each brick's voxels. */
class BrickMinMaxTest {

    @Test
    void everyBrickHoldsTheRangeOfItsPaddedVoxels() {
        Random random = new Random(7);
        int[] dims = {19, 9, 17}; // not multiples of 8; one axis ends on a brick's first cell (dim − 1 = 8·2)
        short[] data = new short[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < data.length; i++) {
            data[i] = (short) random.nextInt(65536);
        }
        Volume v = Volume.ofShorts("random", dims, new double[] {1, 1, 1}, data);
        for (int pad = 0; pad <= 2; pad++) {
            BrickMinMax b = BrickMinMax.compute(v, pad);
            assertEquals(3, b.bricksX());
            assertEquals(2, b.bricksY());
            assertEquals(3, b.bricksZ());
            for (int bz = 0; bz < b.bricksZ(); bz++) {
                for (int by = 0; by < b.bricksY(); by++) {
                    for (int bx = 0; bx < b.bricksX(); bx++) {
                        int lo = Integer.MAX_VALUE;
                        int hi = Integer.MIN_VALUE;
                        for (int z = 0; z < dims[2]; z++) {
                            for (int y = 0; y < dims[1]; y++) {
                                for (int x = 0; x < dims[0]; x++) {
                                    if (inside(x, bx, pad) && inside(y, by, pad) && inside(z, bz, pad)) {
                                        lo = Math.min(lo, v.value(x, y, z));
                                        hi = Math.max(hi, v.value(x, y, z));
                                    }
                                }
                            }
                        }
                        int i = b.index(bx, by, bz);
                        assertEquals(lo, b.min(i), "min of brick " + bx + "," + by + "," + bz + " pad " + pad);
                        assertEquals(hi, b.max(i), "max of brick " + bx + "," + by + "," + bz + " pad " + pad);
                    }
                }
            }
        }
    }

    private static boolean inside(int voxel, int brick, int pad) {
        return voxel >= 8 * brick - pad && voxel <= 8 * brick + 8 + pad;
    }

    @Test
    void theVolumeCachesOneTablePerPaddingAndSharesItAcrossSpacings() {
        Volume v = Volume.ofBytes("v", new int[] {10, 10, 10}, new double[] {1, 1, 1}, new byte[1000]);
        BrickMinMax trilinear = v.bricks(Filter.TRILINEAR);
        assertEquals(0, trilinear.pad());
        assertEquals(1, v.bricks(Filter.TRICUBIC).pad());
        assertEquals(trilinear, v.bricks(Filter.NEAREST));
        assertEquals(trilinear, v.withSpacing(new double[] {1, 2, 3}).bricks(Filter.TRILINEAR));
    }

    @Test
    void histogramsCountEveryVoxelOfTheBrickInItsBin() {
        Random random = new Random(17);
        int[] dims = {21, 10, 9};
        byte[] data = new byte[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < data.length; i++) {
            data[i] = (byte) (random.nextInt(5) == 0 ? random.nextInt(256) : 40 + random.nextInt(3));
        }
        Volume v = Volume.ofBytes("random", dims, new double[] {1, 1, 1}, data);
        for (int pad = 0; pad <= 1; pad++) {
            BrickMinMax b = BrickMinMax.compute(v, pad);
            for (int brick = 0; brick < b.count(); brick++) {
                int bx = brick % b.bricksX();
                int by = brick / b.bricksX() % b.bricksY();
                int bz = brick / (b.bricksX() * b.bricksY());
                int[] expected = new int[BrickMinMax.BINS];
                int lo = b.min(brick);
                int range = b.max(brick) - lo + 1;
                for (int z = Math.max(8 * bz - pad, 0); z <= Math.min(8 * bz + 8 + pad, dims[2] - 1); z++) {
                    for (int y = Math.max(8 * by - pad, 0); y <= Math.min(8 * by + 8 + pad, dims[1] - 1); y++) {
                        for (int x = Math.max(8 * bx - pad, 0); x <= Math.min(8 * bx + 8 + pad, dims[0] - 1); x++) {
                            expected[(v.value(x, y, z) - lo) * BrickMinMax.BINS / range]++;
                        }
                    }
                }
                for (int bin = 0; bin < BrickMinMax.BINS; bin++) {
                    assertEquals(expected[bin], b.binCount(brick, bin), "brick " + brick + " bin " + bin + " pad " + pad);
                }
            }
        }
    }
}
