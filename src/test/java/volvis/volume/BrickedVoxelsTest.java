package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Both addressings give every voxel's value. */
class BrickedVoxelsTest {

    @Test
    void brickedAndLinearAddressingReadEveryVoxel() {
        Random random = new Random(9);
        int[] dims = {13, 9, 17};
        short[] data = new short[13 * 9 * 17];
        for (int i = 0; i < data.length; i++) {
            data[i] = (short) random.nextInt(65536);
        }
        Volume v = Volume.ofShorts("random", dims, new double[] {1, 1, 1}, data);
        for (BrickedVoxels b : new BrickedVoxels[] {BrickedVoxels.of(v), BrickedVoxels.linear(v)}) {
            for (int z = 0; z < 17; z++) {
                for (int y = 0; y < 9; y++) {
                    for (int x = 0; x < 13; x++) {
                        assertEquals(v.value(x, y, z), b.value(x, y, z), x + "," + y + "," + z);
                    }
                }
            }
        }
    }
}
