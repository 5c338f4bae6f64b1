package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The guesser's scores against what they are defined as: the mean |difference| to the next voxel along x, y and
 * z (over the voxels that have that neighbour, outside the last slice), summed, over three times the reading's
 * mean |difference| of voxel pairs; times the header prior where there is a header.
 */
class RawLayoutRoughnessTest {
    @TempDir
    Path dir;

    private static RawLayout layout(int x, int y, int z, VoxelType type, ByteOrder order, long header) {
        return new RawLayout(new int[] {x, y, z}, type, order, header);
    }

    private static double score(List<RankedLayout> ranked, RawLayout l) {
        return ranked.stream().filter(r -> r.layout().equals(l)).findFirst().orElseThrow(() -> new AssertionError(l))
                .roughness();
    }

    /** The summed neighbour means of bytes {@code v} read as uint8 X·Y·Z, by brute force over every voxel. */
    private static double neighbourMeans(byte[] v, int[] d) {
        double[] sum = new double[3];
        long[] n = new long[3];
        for (int z = 0; z < d[2] - 1; z++) {
            for (int y = 0; y < d[1]; y++) {
                for (int x = 0; x < d[0]; x++) {
                    int i = x + d[0] * (y + d[1] * z);
                    int here = v[i] & 0xFF;
                    if (x + 1 < d[0]) {
                        sum[0] += Math.abs((v[i + 1] & 0xFF) - here);
                        n[0]++;
                    }
                    if (y + 1 < d[1]) {
                        sum[1] += Math.abs((v[i + d[0]] & 0xFF) - here);
                        n[1]++;
                    }
                    sum[2] += Math.abs((v[i + d[0] * d[1]] & 0xFF) - here);
                    n[2]++;
                }
            }
        }
        return sum[0] / n[0] + sum[1] / n[1] + sum[2] / n[2];
    }

    @Test
    void aTinyFileIsScoredAtEveryVoxel() throws IOException {
        // 240 bytes, fewer than any pass samples, so every voxel counts: value x + 3y + 7z of an 8 x 6 x 5 grid.
        // All uint8 layouts without header share the reading's pair baseline, so their scores are in the ratio of
        // their neighbour means
        int[] truth = {8, 6, 5};
        byte[] v = new byte[240];
        for (int i = 0; i < v.length; i++) {
            int x = i % 8;
            int y = i / 8 % 6;
            int z = i / 48;
            v[i] = (byte) (x + 3 * y + 7 * z);
        }
        List<RankedLayout> ranked = RawLayoutGuesser.rank(Files.write(dir.resolve("tiny.raw"), v));
        RawLayout t = layout(8, 6, 5, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0);
        assertEquals(1 + 3 + 7, neighbourMeans(v, truth), 1e-12);
        int compared = 0;
        for (RankedLayout r : ranked) {
            RawLayout l = r.layout();
            if (l.type() == VoxelType.UINT8 && l.headerBytes() == 0) {
                assertEquals(neighbourMeans(v, l.dims()) / neighbourMeans(v, truth), r.roughness() / score(ranked, t), 1e-12,
                        l.toString());
                compared++;
            }
        }
        assertTrue(compared > 10, compared + " layouts compared");
    }

    @Test
    void aRampScoresOneStepOverThreeTimesTheMeanDifferenceOfRandomValues() throws IOException {
        // bytes i mod 256, read as 256 x 16 x 2: every row steps by 1, rows and slices repeat, so the neighbour
        // means sum to 1 exactly. The values are uniform over 0..255, whose mean |difference| between independent
        // picks is (256^2 - 1) / (3 x 256) = 85.33; the baseline's pairs are spread evenly, so it comes within a
        // few per cent of that
        byte[] v = new byte[8192];
        for (int i = 0; i < v.length; i++) {
            v[i] = (byte) i;
        }
        List<RankedLayout> ranked = RawLayoutGuesser.rank(Files.write(dir.resolve("ramp.raw"), v));
        double expected = 1 / (3 * (256.0 * 256 - 1) / (3 * 256));
        double got = score(ranked, layout(256, 16, 2, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0));
        assertEquals(expected, got, 0.03 * expected);
    }

    @Test
    void onATieLittleEndianComesBeforeBigEndian() throws IOException {
        // flat data: every score 0, equal header, aspect and type; the byte order decides
        List<RawLayout> g = RawLayoutGuesser.rank(Files.write(dir.resolve("flat.raw"), new byte[4096])).stream()
                .map(RankedLayout::layout).toList();
        int checked = 0;
        for (int i = 0; i < g.size(); i++) {
            RawLayout l = g.get(i);
            if (l.type() == VoxelType.UINT16 && l.byteOrder() == ByteOrder.BIG_ENDIAN) {
                int le = g.indexOf(new RawLayout(l.dims(), l.type(), ByteOrder.LITTLE_ENDIAN, l.headerBytes()));
                assertTrue(le >= 0 && le < i, "little-endian before " + l + ": " + le + " vs " + i);
                checked++;
            }
        }
        assertTrue(checked > 10);
    }

    @Test
    void aSixteenBitFileIsSampledOverItsWholeLength() throws IOException {
        // 64 x 64 x 32 uint16: slices 0..15 all 0, slices 16..31 alternate 0 and 1000 along x. Over the 31 slices
        // that have a next one: x steps by 1000 in 15 of them, z by 1000 at half the voxels of slice 15, y never;
        // the values are 1000 at a quarter of the voxels, so random pairs differ by 1000 x 2 x 1/4 x 3/4 = 375.
        // Roughness (1000 x 15/31 + 500/31) / 3 / 375 = 0.444; sampled, within a few per cent
        ByteBuffer b = ByteBuffer.allocate(64 * 64 * 32 * 2).order(ByteOrder.LITTLE_ENDIAN);
        for (int z = 0; z < 32; z++) {
            for (int y = 0; y < 64; y++) {
                for (int x = 0; x < 64; x++) {
                    b.putShort((short) (z >= 16 && x % 2 == 1 ? 1000 : 0));
                }
            }
        }
        List<RankedLayout> ranked = RawLayoutGuesser.rank(Files.write(dir.resolve("half.raw"), b.array()));
        double expected = (1000 * 15 / 31.0 + 500 / 31.0) / 3 / 375;
        assertEquals(expected, score(ranked, layout(64, 64, 32, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0)), 0.1 * expected);
    }

    @Test
    void aFileOneByteShortOfAGibibyteIsMappedInOneWindow() throws IOException {
        Path f = dir.resolve("gib.raw");
        try (RandomAccessFile r = new RandomAccessFile(f.toFile(), "rw")) {
            r.setLength((1L << 30) - 1);
        }
        assertFalse(RawLayoutGuesser.rank(f).isEmpty());
    }

    @Test
    void dataBeyondTheFirstGibibyteIsRead() throws IOException {
        // zeros for the first GiB (sparse), then 2 MiB of alternating 0 and 255: read as 1024 x 1024 x 1026 the
        // last two slices step by 255 along x, so the layout is not flat
        Path f = dir.resolve("tail.raw");
        try (RandomAccessFile r = new RandomAccessFile(f.toFile(), "rw")) {
            r.setLength((1L << 30) + (2L << 20));
            byte[] tail = new byte[2 << 20];
            for (int i = 1; i < tail.length; i += 2) {
                tail[i] = (byte) 255;
            }
            r.seek(1L << 30);
            r.write(tail);
        }
        assertTrue(score(RawLayoutGuesser.rank(f), layout(1024, 1024, 1026, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0)) > 0);
    }
    /** As {@link #neighbourMeans} for uint16 little-endian voxels {@code v}. */
    private static double neighbourMeans16(int[] v, int[] d) {
        double[] sum = new double[3];
        long[] n = new long[3];
        for (int z = 0; z < d[2] - 1; z++) {
            for (int y = 0; y < d[1]; y++) {
                for (int x = 0; x < d[0]; x++) {
                    int i = x + d[0] * (y + d[1] * z);
                    if (x + 1 < d[0]) {
                        sum[0] += Math.abs(v[i + 1] - v[i]);
                        n[0]++;
                    }
                    if (y + 1 < d[1]) {
                        sum[1] += Math.abs(v[i + d[0]] - v[i]);
                        n[1]++;
                    }
                    sum[2] += Math.abs(v[i + d[0] * d[1]] - v[i]);
                    n[2]++;
                }
            }
        }
        return sum[0] / n[0] + sum[1] / n[1] + sum[2] / n[2];
    }

    @Test
    void theBestSixteenAreScoredAtEveryVoxelOfAFileOfAtMost65536Voxels() throws IOException {
        // 40 x 36 x 25 = 36000 uint16 voxels, value x + 3y + 7z + (x y z mod 5): the last pass scores the best 16 at
        // 65536 samples, so at every voxel; those read as uint16 little-endian without header share one baseline
        int[] d = {40, 36, 25};
        int[] v = new int[d[0] * d[1] * d[2]];
        ByteBuffer b = ByteBuffer.allocate(v.length * 2).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < v.length; i++) {
            int x = i % d[0];
            int y = i / d[0] % d[1];
            int z = i / (d[0] * d[1]);
            v[i] = x + 3 * y + 7 * z + (x * y * z) % 5;
            b.putShort((short) v[i]);
        }
        List<RankedLayout> best = RawLayoutGuesser.rank(Files.write(dir.resolve("u16.raw"), b.array())).subList(0, 16);
        RankedLayout first = null;
        int compared = 0;
        for (RankedLayout r : best) {
            RawLayout l = r.layout();
            if (l.type() == VoxelType.UINT16 && l.byteOrder() == ByteOrder.LITTLE_ENDIAN && l.headerBytes() == 0) {
                if (first == null) {
                    first = r;
                } else {
                    assertEquals(neighbourMeans16(v, l.dims()) / neighbourMeans16(v, first.layout().dims()),
                            r.roughness() / first.roughness(), 1e-12, l.toString());
                    compared++;
                }
            }
        }
        assertTrue(compared >= 2, compared + " layouts compared");
    }

    @Test
    void onATieTheLayoutWithoutHeaderComesFirst() throws IOException {
        // flat, 1008 bytes: 8 + 10^3 would be a perfect cube, but no header beats any aspect on a tie
        RawLayout first = RawLayoutGuesser.rank(Files.write(dir.resolve("flat1008.raw"), new byte[1008])).get(0).layout();
        assertEquals(0, first.headerBytes(), first.toString());
    }
}
