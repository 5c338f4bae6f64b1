package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Every cell's largest corner against a brute-force look at its eight corners, 8- and 16-bit, thin axes too. */
class CellMaximaTest {

    @Test
    void eachCellHoldsTheLargestOfItsEightCorners() {
        Random random = new Random(3);
        int[][] shapes = {{7, 5, 4}, {1, 6, 3}, {5, 1, 1}, {2, 2, 2}, {1, 1, 1}};
        for (int[] dims : shapes) {
            int n = dims[0] * dims[1] * dims[2];
            short[] shorts = new short[n];
            byte[] bytes = new byte[n];
            for (int i = 0; i < n; i++) {
                shorts[i] = (short) random.nextInt(65536); // the upper half too: read unsigned
                bytes[i] = (byte) random.nextInt(256);
            }
            for (Volume v : new Volume[] {Volume.ofShorts("s", dims, new double[] {1, 1, 1}, shorts),
                    Volume.ofBytes("b", dims, new double[] {1, 1, 1}, bytes)}) {
                CellMaxima m = CellMaxima.compute(v);
                for (int z = 0; z < Math.max(dims[2] - 1, 1); z++) {
                    for (int y = 0; y < Math.max(dims[1] - 1, 1); y++) {
                        for (int x = 0; x < Math.max(dims[0] - 1, 1); x++) {
                            int expected = 0;
                            for (int c = 0; c < 8; c++) {
                                int cx = Math.min(x + (c & 1), dims[0] - 1);
                                int cy = Math.min(y + ((c >> 1) & 1), dims[1] - 1);
                                int cz = Math.min(z + ((c >> 2) & 1), dims[2] - 1);
                                expected = Math.max(expected, v.value(cx, cy, cz));
                            }
                            assertEquals(expected, m.at(x, y, z), v + " cell " + x + "," + y + "," + z);
                        }
                    }
                }
            }
        }
    }

    @Test
    void isComputedOnceAndSharedAcrossSpacings() {
        Volume v = Volume.ofBytes("b", new int[] {4, 4, 4}, new double[] {1, 1, 1}, new byte[64]);
        CellMaxima m = v.cellMaxima();
        assertSame(m, v.cellMaxima());
        assertSame(m, v.withSpacing(new double[] {1, 2, 3}).cellMaxima());
        // the other way round: a spaced copy computes it, the volume it came from sees it
        Volume w = Volume.ofShorts("s", new int[] {4, 4, 4}, new double[] {1, 1, 1}, new short[64]);
        Volume spaced = w.withSpacing(new double[] {2, 2, 2});
        assertSame(spaced.cellMaxima(), w.cellMaxima());
        assertSame(spaced.bricks(Filter.TRILINEAR), w.bricks(Filter.TRILINEAR));
    }
}
