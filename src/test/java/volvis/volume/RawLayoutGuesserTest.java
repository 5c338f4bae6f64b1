package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The raw layout guesser on synthetic files whose true layout the test knows: smooth fields (a few soft blobs
 * and a gentle ramp, with a little noise) written as uint8 or uint16 in either byte order, with and without
 * a header. The real datasets are {@link RawLayoutGuesserRealDataTest}.
 */
class RawLayoutGuesserTest {
    @TempDir
    Path dir;

    /**
     * A smooth field in [0, 1] at voxel (x, y, z) of a grid of {@code d} with cubic voxels: blobs, a ramp,
     * 1 % noise.
     */
    static double[] smoothField(int[] d, long seed) {
        Random random = new Random(seed);
        double scale = Math.max(d[0], Math.max(d[1], d[2]));
        double[][] blobs = new double[5][];
        for (int b = 0; b < blobs.length; b++) {
            blobs[b] = new double[] {random.nextDouble() * d[0], random.nextDouble() * d[1], random.nextDouble() * d[2],
                    0.15 + 0.2 * random.nextDouble()};
        }
        double[] f = new double[d[0] * d[1] * d[2]];
        int n = 0;
        for (int z = 0; z < d[2]; z++) {
            for (int y = 0; y < d[1]; y++) {
                for (int x = 0; x < d[0]; x++) {
                    double v = 0.2 * (x + y + z) / (d[0] + d[1] + d[2]);
                    for (double[] b : blobs) {
                        double dx = (x - b[0]) / scale;
                        double dy = (y - b[1]) / scale;
                        double dz = (z - b[2]) / scale;
                        v += 0.5 * Math.exp(-(dx * dx + dy * dy + dz * dz) / (2 * b[3] * b[3]));
                    }
                    f[n++] = v;
                }
            }
        }
        double max = java.util.Arrays.stream(f).max().orElse(1);
        for (int i = 0; i < f.length; i++) {
            f[i] = Math.min(1, Math.max(0, f[i] / max + 0.01 * random.nextGaussian()));
        }
        return f;
    }

    /** The field as voxels of {@code type} scaled to {@code max}, in {@code order}, after {@code header}. */
    static byte[] voxels(double[] field, VoxelType type, int max, ByteOrder order, byte[] header) {
        ByteBuffer b = ByteBuffer.allocate(header.length + field.length * type.bytesPerVoxel()).order(order);
        b.put(header);
        for (double v : field) {
            int q = (int) Math.round(v * max);
            if (type == VoxelType.UINT8) {
                b.put((byte) q);
            } else {
                b.putShort((short) q);
            }
        }
        return b.array();
    }

    private Path file(String name, byte[] bytes) throws IOException {
        return Files.write(dir.resolve(name), bytes);
    }

    private static RawLayout layout(int x, int y, int z, VoxelType type, ByteOrder order, long header) {
        return new RawLayout(new int[] {x, y, z}, type, order, header);
    }

    private static List<RawLayout> guesses(Path file) throws IOException {
        List<RawLayout> g = VolumeIO.guessRawLayouts(file).stream().map(RankedLayout::layout).toList();
        long size = Files.size(file);
        for (RawLayout l : g) {
            assertEquals(size, l.headerBytes() + l.payloadBytes(), "every guess explains the size: " + l);
        }
        assertEquals(g.size(), new java.util.HashSet<>(g).size(), "no layout twice");
        return g;
    }

    @Test
    void sixteenBitsOfWidthXAreNotTakenForBytesOfWidth2X() throws IOException {
        int[] d = {48, 40, 30};
        double[] field = smoothField(d, 1);
        // 12-bit data, as CT and MRI store it: the high byte is small, the low byte varies fast
        List<RawLayout> g = guesses(file("twelve.raw", voxels(field, VoxelType.UINT16, 4095, ByteOrder.LITTLE_ENDIAN, new byte[0])));
        RawLayout truth = layout(48, 40, 30, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0);
        assertEquals(truth, g.get(0), g.subList(0, 5).toString());
        assertTrue(g.contains(layout(96, 40, 30, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0)), "the byte reading is offered");
        // the same field over the full 16-bit range
        List<RawLayout> full = guesses(file("full.raw", voxels(field, VoxelType.UINT16, 65535, ByteOrder.LITTLE_ENDIAN, new byte[0])));
        assertEquals(truth, full.get(0), full.subList(0, 5).toString());
    }

    @Test
    void bytesOfWidth2XAreNotTakenForSixteenBitsOfWidthX() throws IOException {
        int[] d = {96, 40, 30};
        List<RawLayout> g = guesses(file("bytes.raw", voxels(smoothField(d, 2), VoxelType.UINT8, 255, ByteOrder.LITTLE_ENDIAN,
                new byte[0])));
        assertEquals(layout(96, 40, 30, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0), g.get(0), g.subList(0, 5).toString());
        assertTrue(g.contains(layout(48, 40, 30, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0)));
    }

    @Test
    void theByteOrderIsFoundBothWays() throws IOException {
        int[] d = {40, 36, 25};
        double[] field = smoothField(d, 3);
        for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            for (int max : new int[] {4095, 65535}) {
                List<RawLayout> g = guesses(file("order.raw", voxels(field, VoxelType.UINT16, max, order, new byte[0])));
                assertEquals(layout(40, 36, 25, VoxelType.UINT16, order, 0), g.get(0), order + " max " + max + ": "
                        + g.subList(0, 5));
            }
        }
    }

    @Test
    void aHeaderBeforeTheVoxelsIsFoundAndSkipped() throws IOException {
        int[] d = {40, 30, 20};
        byte[] header = new byte[512];
        byte[] text = "VOLUME written by a scanner; patient anonymous; 40 30 20 slices".getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(text, 0, header, 0, text.length);
        for (int i = text.length; i < header.length; i++) {
            header[i] = (byte) (i * 73 + 11);
        }
        Path f = file("headed.img", voxels(smoothField(d, 4), VoxelType.UINT16, 4095, ByteOrder.BIG_ENDIAN, header));
        List<RawLayout> g = guesses(f);
        RawLayout truth = layout(40, 30, 20, VoxelType.UINT16, ByteOrder.BIG_ENDIAN, 512);
        assertEquals(truth, g.get(0), g.subList(0, 5).toString());
        assertEquals(40 * 30 * 20, VolumeIO.readRaw(f, truth).voxelCount());
    }

    @Test
    void aNiftiSizedHeaderBeforeBytesIsFound() throws IOException {
        int[] d = {50, 44, 36};
        byte[] header = new byte[352];
        for (int i = 0; i < header.length; i++) {
            header[i] = (byte) (i * 151 + 3);
        }
        List<RawLayout> g = guesses(file("brain.img", voxels(smoothField(d, 5), VoxelType.UINT8, 255, ByteOrder.LITTLE_ENDIAN,
                header)));
        assertEquals(layout(50, 44, 36, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 352), g.get(0), g.subList(0, 5).toString());
    }

    @Test
    void anisotropicAndThinStacksAreRankedFirstToo() throws IOException {
        for (int[] d : new int[][] {{23, 43, 48}, {128, 96, 4}, {20, 30, 160}}) {
            List<RawLayout> g = guesses(file("aniso.raw", voxels(smoothField(d, 6), VoxelType.UINT8, 255,
                    ByteOrder.LITTLE_ENDIAN, new byte[0])));
            assertEquals(layout(d[0], d[1], d[2], VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0), g.get(0),
                    java.util.Arrays.toString(d) + ": " + g.subList(0, 5));
        }
    }

    @Test
    void dimsStatedInALeadingHeaderComeFirst() throws IOException {
        byte[] int32 = ByteBuffer.allocate(12).order(ByteOrder.LITTLE_ENDIAN).putInt(5).putInt(4).putInt(3).array();
        Path f = file("int32dims", voxels(new Random(1).doubles(60).toArray(), VoxelType.UINT16, 65535,
                ByteOrder.LITTLE_ENDIAN, int32));
        assertEquals(layout(5, 4, 3, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 12), guesses(f).get(0),
                "noise has no smoothness to go by; the stated dims decide");
        byte[] dat = ByteBuffer.allocate(6).order(ByteOrder.LITTLE_ENDIAN).putShort((short) 5).putShort((short) 4)
                .putShort((short) 3).array();
        Path g = file("datlike", voxels(new Random(2).doubles(60).toArray(), VoxelType.UINT8, 255, ByteOrder.LITTLE_ENDIAN, dat));
        assertEquals(layout(5, 4, 3, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 6), guesses(g).get(0));
    }

    @Test
    void dimsStatedUpTo65535AreOfferedButNotBeyond() throws IOException {
        byte[] wide = ByteBuffer.allocate(12 + 65535 * 4).order(ByteOrder.LITTLE_ENDIAN).putInt(65535).putInt(2).putInt(2).array();
        assertEquals(layout(65535, 2, 2, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 12), guesses(file("wide", wide)).get(0));
        byte[] wider = ByteBuffer.allocate(12 + 65536 * 4).order(ByteOrder.LITTLE_ENDIAN).putInt(65536).putInt(2).putInt(2).array();
        assertFalse(guesses(file("wider", wider)).contains(layout(65536, 2, 2, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 12)));
    }

    @Test
    void everyLayoutWithinTheAspectBoundsIsListed() throws IOException {
        // 2^12 bytes: every ordered X·Y·Z = 4096 (uint8) and = 2048 (uint16, both orders) whose sides are >= 2,
        // whose slice is at most 16:1 and whose stack is at most 16 times the slice's longer side
        List<RawLayout> g = guesses(file("pow2.raw", new byte[4096]));
        for (VoxelType t : VoxelType.values()) {
            int voxels = 4096 / t.bytesPerVoxel();
            for (int x = 2; x <= voxels; x++) {
                for (int y = 2; x * y <= voxels; y++) {
                    if (voxels % (x * y) != 0 || voxels / (x * y) < 2) {
                        continue;
                    }
                    int z = voxels / (x * y);
                    boolean within = Math.max(x, y) <= 16 * Math.min(x, y) && z <= 16 * Math.max(x, y);
                    for (ByteOrder o : t == VoxelType.UINT8 ? new ByteOrder[] {ByteOrder.LITTLE_ENDIAN}
                            : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
                        assertEquals(within, g.contains(layout(x, y, z, t, o, 0)), x + "x" + y + "x" + z + " " + t + " " + o);
                    }
                }
            }
        }
        assertFalse(g.contains(layout(64, 64, 1, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0)), "no one-voxel axis");
        assertTrue(g.contains(layout(16, 16, 15, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 256)), "after a common header");
    }

    @Test
    void flatDataRanksCubesWithoutHeaderFirst() throws IOException {
        List<RawLayout> g = guesses(file("zeros.raw", new byte[16 * 16 * 16]));
        assertEquals(layout(16, 16, 16, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0), g.get(0), g.subList(0, 3).toString());
    }

    @Test
    void theLeftoverBeforeTheLargestCubeIsAHeaderGuess() throws IOException {
        // 10 bytes: only a 2x2x2 cube after a 2-byte header explains them
        assertEquals(List.of(layout(2, 2, 2, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 2)), guesses(file("ten", new byte[10])));
        List<RawLayout> g = guesses(file("headed16", new byte[2 * 12 * 12 * 12 + 20]));
        assertTrue(g.contains(layout(12, 12, 12, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 20)), g.toString());
        // 73913 = 41^3 + 4992: too long a leftover for a header
        assertFalse(guesses(file("header4992", new byte[73913])).contains(layout(41, 41, 41, VoxelType.UINT8,
                ByteOrder.LITTLE_ENDIAN, 4992)));
    }

    @Test
    void aLargeFileIsGuessedFromSamplesAlone() throws IOException {
        // a sparse file beyond the first 1 GiB window of the mapping: the guess samples it across both windows
        Path big = dir.resolve("big.raw");
        try (RandomAccessFile f = new RandomAccessFile(big.toFile(), "rw")) {
            f.setLength(1024L * 1024 * 1024 + 2 * 1024 * 1024);
        }
        List<RawLayout> g = guesses(big);
        assertTrue(g.contains(layout(1024, 1024, 513, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0)), g.subList(0, 5).toString());
        assertEquals(layout(1024, 1024, 1026, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0), g.get(0), "flat: the most cube-like");
    }
}
