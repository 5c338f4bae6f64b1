package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Every cell's corner range against a brute-force look at its eight (clamped) corners. */
class CellRangesTest {

    @Test
    void eachCellHoldsTheSmallestAndLargestOfItsEightCorners() {
        Random random = new Random(5);
        int[][] shapes = {{9, 6, 5}, {1, 7, 3}, {4, 1, 1}, {2, 2, 2}};
        for (int[] dims : shapes) {
            byte[] bytes = new byte[dims[0] * dims[1] * dims[2]];
            for (int i = 0; i < bytes.length; i++) {
                bytes[i] = (byte) random.nextInt(256); // the upper half too: read unsigned
            }
            Volume v = Volume.ofBytes("b", dims, new double[] {1, 1, 1}, bytes);
            CellRanges r = CellRanges.compute(v);
            for (int z = 0; z < dims[2]; z++) {
                for (int y = 0; y < dims[1]; y++) {
                    for (int x = 0; x < dims[0]; x++) {
                        int min = 255;
                        int max = 0;
                        for (int c = 0; c < 8; c++) {
                            int value = v.value(Math.min(x + (c & 1), dims[0] - 1), Math.min(y + ((c >> 1) & 1), dims[1] - 1),
                                    Math.min(z + ((c >> 2) & 1), dims[2] - 1));
                            min = Math.min(min, value);
                            max = Math.max(max, value);
                        }
                        int packed = r.at(x + dims[0] * (y + dims[1] * z));
                        assertEquals(min, CellRanges.min(packed), "min of cell " + x + "," + y + "," + z);
                        assertEquals(max, CellRanges.max(packed), "max of cell " + x + "," + y + "," + z);
                    }
                }
            }
        }
    }

    @Test
    void isForEightBitVolumesAndSharedAcrossSpacings() {
        Volume v = Volume.ofBytes("b", new int[] {3, 3, 3}, new double[] {1, 1, 1}, new byte[27]);
        assertSame(v.cellRanges(), v.withSpacing(new double[] {2, 1, 1}).cellRanges());
        Volume w = Volume.ofBytes("w", new int[] {3, 3, 3}, new double[] {1, 1, 1}, new byte[27]);
        assertSame(w.withSpacing(new double[] {1, 3, 1}).cellRanges(), w.cellRanges(), "computed by the spaced copy first");
        Volume s = Volume.ofShorts("s", new int[] {3, 3, 3}, new double[] {1, 1, 1}, new short[27]);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, s::cellRanges);
        assertTrue(e.getMessage().contains("8-bit"), e.getMessage());
    }
}
