package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/** The candidates at the bounds their documentation states, straight from the file's size (no file needed). */
class RawLayoutCandidatesBoundsTest {

    private static RawLayout u8(int x, int y, int z, long header) {
        return new RawLayout(new int[] {x, y, z}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, header);
    }

    @Test
    void divisorsAreEachDivisorOnceInIncreasingOrder() {
        for (long n : new long[] {1, 2, 12, 36, 49, 97, 4096, 3600}) {
            List<Long> expected = new ArrayList<>();
            for (long d = 1; d <= n; d++) {
                if (n % d == 0) {
                    expected.add(d);
                }
            }
            assertEquals(expected, RawLayoutCandidates.divisors(n), "divisors of " + n);
        }
    }

    @Test
    void aSideOf65535IsAllowedAlongXAndAlongY() {
        // 65535 x 4096 (slice 16:1 exactly) x 2 slices
        long size = 65535L * 4096 * 2;
        List<RawLayout> c = RawLayoutCandidates.of(size, new byte[0]);
        assertTrue(c.contains(u8(65535, 4096, 2, 0)), "x = 65535");
        assertTrue(c.contains(u8(4096, 65535, 2, 0)), "y = 65535");
    }

    @Test
    void anExactCubeLeavesNoHeaderBeforeIt() {
        // 1000 bytes = 10^3: the largest uint8 cube fills the file, so the only uint8 header guesses are the
        // common sizes below 1000; for uint16 the largest cube is 7^3 (686 bytes), leaving 314
        Set<Long> headers = new TreeSet<>();
        for (RawLayout l : RawLayoutCandidates.of(1000, new byte[0])) {
            headers.add(l.headerBytes());
        }
        assertTrue(Set.of(0L, 8L, 16L, 32L, 64L, 128L, 256L, 348L, 352L, 512L, 314L).containsAll(headers),
                headers.toString());
        assertTrue(headers.contains(314L), headers.toString());
        assertFalse(RawLayoutCandidates.of(1000, new byte[0]).contains(u8(9, 9, 9, 271)), "1000 - 9^3 is no header");
    }

    @Test
    void dimsStatedInJustSixLeadingBytesAreACandidate() {
        // a head of only the first 6 bytes (the .dat header: three uint16) stating 5 x 4 x 3 in a file of
        // 6 + 60 bytes; no other header guess (common sizes, 66 - 4^3 = 2, 66 - 2 x 3^3 = 12) gives header 6
        byte[] head = ByteBuffer.allocate(6).order(ByteOrder.LITTLE_ENDIAN).putShort((short) 5).putShort((short) 4)
                .putShort((short) 3).array();
        assertTrue(RawLayoutCandidates.of(66, head).contains(u8(5, 4, 3, 6)));
        assertEquals(List.of(u8(5, 4, 3, 6)), RawLayoutCandidates.stated(66, head));
    }
}
