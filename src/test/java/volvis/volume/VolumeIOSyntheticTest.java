package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.DeflaterOutputStream;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Readers on small files written here, with known voxels: NRRD, MetaImage, raw, .dat and .fld round trips. */
class VolumeIOSyntheticTest {
    static final int[] DIMS = {5, 4, 3};
    static final int N = 60;

    @TempDir
    Path dir;

    /** A 16-bit test signal over the whole range: 65535 at voxel 0, values near it and wrapped low values later. */
    static int signal16(int i) {
        return Math.floorMod(65535 - 1111 * i * i, 65536);
    }

    static int signal8(int i) {
        return (i * 37 + 5) % 256;
    }

    static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    static byte[] u8(int n) {
        byte[] b = new byte[n];
        for (int i = 0; i < n; i++) {
            b[i] = (byte) signal8(i);
        }
        return b;
    }

    static byte[] u16(int n, ByteOrder order) {
        ByteBuffer b = ByteBuffer.allocate(2 * n).order(order);
        for (int i = 0; i < n; i++) {
            b.putShort((short) signal16(i));
        }
        return b.array();
    }

    static byte[] shorts(ByteOrder order, short... v) {
        ByteBuffer b = ByteBuffer.allocate(2 * v.length).order(order);
        for (short s : v) {
            b.putShort(s);
        }
        return b.array();
    }

    static byte[] floats(ByteOrder order, float... v) {
        ByteBuffer b = ByteBuffer.allocate(4 * v.length).order(order);
        for (float f : v) {
            b.putFloat(f);
        }
        return b.array();
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    static byte[] gzip(byte[] data) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (GZIPOutputStream gz = new GZIPOutputStream(out)) {
            gz.write(data);
        }
        return out.toByteArray();
    }

    static byte[] zlib(byte[] data) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (DeflaterOutputStream z = new DeflaterOutputStream(out)) {
            z.write(data);
        }
        return out.toByteArray();
    }

    static Path write(Path dir, String name, byte[]... parts) throws IOException {
        Path p = dir.resolve(name);
        Files.createDirectories(p.toAbsolutePath().getParent());
        Files.write(p, concat(parts));
        return p;
    }

    static void assertSignal16(Volume v) {
        assertEquals(VoxelType.UINT16, v.type());
        assertArrayEquals(DIMS, v.dims());
        for (int i = 0; i < N; i++) {
            assertEquals(signal16(i), v.value(i), "voxel " + i);
        }
        assertEquals(65535, v.max(), "values up to 65535 survive as unsigned");
        assertEquals(java.util.stream.IntStream.range(0, N).map(VolumeIOSyntheticTest::signal16).min().orElseThrow(), v.min());
        assertTrue(v.mapping().isIdentity());
    }

    static void assertSignal8(Volume v) {
        assertEquals(VoxelType.UINT8, v.type());
        assertArrayEquals(DIMS, v.dims());
        for (int i = 0; i < N; i++) {
            assertEquals(signal8(i), v.value(i), "voxel " + i);
        }
    }

    // ---- AVS .fld ----

    @Test
    void writeFldRoundTripsDimsValuesAndSpacing() throws IOException {
        short[] s = new short[N];
        for (int i = 0; i < N; i++) {
            s[i] = (short) signal16(i);
        }
        double[] spacing = {0.5, 1.25, 3.1};
        Volume v16 = Volume.ofShorts("a", DIMS, spacing, s);
        Volume v8 = Volume.ofBytes("b", DIMS, spacing, u8(N));
        Path f16 = dir.resolve("sixteen.fld");
        Path f8 = dir.resolve("eight.fld");
        VolumeIO.writeFld(v16, f16);
        VolumeIO.writeFld(v8, f8);
        Volume r16 = VolumeIO.read(f16);
        Volume r8 = VolumeIO.read(f8);
        assertSignal16(r16);
        assertSignal8(r8);
        assertEquals("sixteen.fld", r16.name());
        for (Volume r : List.of(r16, r8)) {
            for (int a = 0; a < 3; a++) {
                assertEquals(spacing[a], r.spacing(a), 1e-12);
            }
        }
    }

    @Test
    void fldHeaderWithCommentsExtentsAndLabelsAsTheSkeletonWritesIt() throws IOException {
        String header = "# AVS field file\r\n# a comment line\n\nndim=3 # number of dims\ndim1=5\ndim2=4\ndim3=3\n"
                + "nspace=3\nveclen=1\ndata=short\nfield=uniform\nlabel=\"density\"\nunit=mm\nmin_val=0\nmax_val=65535\n"
                + "min_ext=-1 0 10\nmax_ext=1 6 11\n";
        Path f = write(dir, "commented.fld", ascii(header), new byte[] {0x0C, 0x0C}, u16(N, ByteOrder.LITTLE_ENDIAN));
        Volume v = VolumeIO.read(f);
        assertSignal16(v);
        assertArrayEquals(new double[] {2.0 / 4, 6.0 / 3, 1.0 / 2}, v.spacing(), 1e-12);
    }

    @Test
    void fldAxisOfOneSampleGetsUnitSpacing() throws IOException {
        String header = "# AVS field file\nndim=3\ndim1=60\ndim2=1\ndim3=1\nnspace=3\nveclen=1\ndata=byte\nfield=uniform\n"
                + "min_ext=0 0 0\nmax_ext=118 0 0\n";
        Volume v = VolumeIO.read(write(dir, "line.fld", ascii(header), new byte[] {12, 12}, u8(N)));
        assertArrayEquals(new double[] {2, 1, 1}, v.spacing(), 1e-12);
        assertEquals(signal8(59), v.value(59, 0, 0));
    }

    // ---- raw and .dat ----

    @Test
    void rawNamesGiveDimsTypeAndByteOrder() throws IOException {
        assertSignal16(VolumeIO.read(write(dir, "sig_5x4x3_uint16_be.raw", u16(N, ByteOrder.BIG_ENDIAN))));
        assertSignal16(VolumeIO.read(write(dir, "sig_5x4x3_uint16.raw", u16(N, ByteOrder.LITTLE_ENDIAN))));
        assertSignal16(VolumeIO.read(write(dir, "untyped_5x4x3_le.raw", u16(N, ByteOrder.LITTLE_ENDIAN))));
        assertSignal8(VolumeIO.read(write(dir, "untyped_5x4x3.raw", u8(N))));
    }

    @Test
    void readRawHonoursLayoutWithHeaderOffsetAndBigEndian() throws IOException {
        Path f = write(dir, "anything.bin", new byte[] {9, 9, 9, 9, 9, 9, 9}, u16(N, ByteOrder.BIG_ENDIAN));
        Volume v = VolumeIO.readRaw(f, new RawLayout(DIMS, VoxelType.UINT16, ByteOrder.BIG_ENDIAN, 7));
        assertSignal16(v);
        assertEquals("anything.bin", v.name());
        Volume bytes = VolumeIO.readRaw(write(dir, "b.bin", u8(N)), new RawLayout(DIMS, VoxelType.UINT8, ByteOrder.BIG_ENDIAN, 0));
        assertSignal8(bytes);
    }

    @Test
    void layoutFromNameCoversTheCommonConventions() throws IOException {
        Path carp = write(dir, "carp_256x256x512_uint16.raw", new byte[0]);
        assertEquals(new RawLayout(new int[] {256, 256, 512}, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0),
                VolumeIO.layoutFromName(carp).orElseThrow());
        Path head = write(dir, "head_4x2x2.raw", new byte[32]);
        assertEquals(new RawLayout(new int[] {4, 2, 2}, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0),
                VolumeIO.layoutFromName(head).orElseThrow());
        Path be = write(dir, "x-10x20x30-u8-be.raw", new byte[0]);
        assertEquals(new RawLayout(new int[] {10, 20, 30}, VoxelType.UINT8, ByteOrder.BIG_ENDIAN, 0),
                VolumeIO.layoutFromName(be).orElseThrow());
        assertTrue(VolumeIO.layoutFromName(write(dir, "head_4x2x2b.raw", new byte[5])).isEmpty(), "size fits no type");
        assertTrue(VolumeIO.layoutFromName(write(dir, "nodims.raw", new byte[5])).isEmpty());
        assertTrue(VolumeIO.layoutFromName(write(dir, "f_4x2x2_float32.raw", new byte[64])).isEmpty());
    }

    @Test
    void guessRawLayoutsFindsCubesSlicesAndLeadingDims() throws IOException {
        List<RawLayout> cube = layouts(VolumeIO.guessRawLayouts(write(dir, "cube.bin", new byte[16 * 16 * 16])));
        assertEquals(new RawLayout(new int[] {16, 16, 16}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0), cube.get(0));
        assertFalse(cube.contains(new RawLayout(new int[] {64, 64, 1}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0)),
                "degenerate axes are not offered");
        List<RawLayout> slices = layouts(VolumeIO.guessRawLayouts(write(dir, "slices.bin", new byte[2 * 64 * 64 * 10])));
        assertTrue(slices.contains(new RawLayout(new int[] {64, 64, 10}, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 0)));
        assertTrue(slices.contains(new RawLayout(new int[] {64, 64, 20}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0)));
        byte[] dat = concat(shorts(ByteOrder.LITTLE_ENDIAN, (short) 5, (short) 4, (short) 3), u16(N, ByteOrder.LITTLE_ENDIAN));
        List<RawLayout> leading = layouts(VolumeIO.guessRawLayouts(write(dir, "noext", dat)));
        assertEquals(new RawLayout(DIMS, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 6), leading.get(0));
        assertSignal16(VolumeIO.readRaw(dir.resolve("noext"), leading.get(0)));
        List<RawLayout> headed = layouts(VolumeIO.guessRawLayouts(write(dir, "headed.img", new byte[20 + 12 * 12 * 12])));
        assertTrue(headed.contains(new RawLayout(new int[] {12, 12, 12}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 20)));
        for (RawLayout l : headed) {
            assertEquals(20 + 1728, l.headerBytes() + l.payloadBytes(), "every guess explains the size: " + l);
        }
    }

    private static List<RawLayout> layouts(List<RankedLayout> ranked) {
        return ranked.stream().map(RankedLayout::layout).toList();
    }

    @Test
    void datIsReadAndDetectedByItsHeader() throws IOException {
        byte[] dat = concat(shorts(ByteOrder.LITTLE_ENDIAN, (short) 5, (short) 4, (short) 3), u16(N, ByteOrder.LITTLE_ENDIAN));
        assertSignal16(VolumeIO.read(write(dir, "t.dat", dat)));
        Path noExt = write(dir, "volume.bin", dat);
        assertEquals(VolumeFormat.DAT, VolumeIO.detectFormat(noExt));
        assertSignal16(VolumeIO.read(noExt));
    }

    // ---- NRRD ----

    @Test
    void nrrdAttachedRawUcharWithSpacings() throws IOException {
        String h = "NRRD0004\n# Complete NRRD file format specification at:\ntype: unsigned char\ndimension: 3\n"
                + "sizes: 5 4 3\nspacings: 0.5 2 nan\nencoding: raw\ncontent: test:=not a pair\nmy key:=my value\n\n";
        Volume v = VolumeIO.read(write(dir, "u8.nrrd", ascii(h), u8(N)));
        assertSignal8(v);
        assertArrayEquals(new double[] {0.5, 2, 1}, v.spacing());
        assertEquals("u8.nrrd", v.name());
    }

    @Test
    void nrrdBigEndianUshortWithSpaceDirections() throws IOException {
        String h = "NRRD0005\ntype: uint16\ndimension: 3\nspace: right-anterior-superior\nsizes: 5 4 3\n"
                + "space directions: (0,0.8,0) (0.6, 0.8, 0) (0,0,-2.5)\nendian: big\nencoding: raw\n"
                + "space origin: (0,0,0)\n\n";
        Volume v = VolumeIO.read(write(dir, "be.nrrd", ascii(h), u16(N, ByteOrder.BIG_ENDIAN)));
        assertSignal16(v);
        assertArrayEquals(new double[] {0.8, 1.0, 2.5}, v.spacing(), 1e-12);
    }

    @Test
    void nrrdGzipFloatIsRescaledWithItsMapping() throws IOException {
        float[] f = new float[N];
        for (int i = 0; i < N; i++) {
            f[i] = (float) (-3.5 + 0.37 * i * Math.sin(i));
        }
        String h = "NRRD0004\ntype: float\ndimension: 3\nsizes: 5 4 3\nendian: little\nencoding: gzip\n\n";
        Volume v = VolumeIO.read(write(dir, "f.nrrd", ascii(h), gzip(floats(ByteOrder.LITTLE_ENDIAN, f))));
        assertEquals(VoxelType.UINT16, v.type());
        double lo = Double.MAX_VALUE;
        double hi = -Double.MAX_VALUE;
        for (float x : f) {
            lo = Math.min(lo, x);
            hi = Math.max(hi, x);
        }
        ValueMapping m = v.mapping();
        assertEquals((hi - lo) / 65535, m.scale(), 1e-12);
        assertEquals(lo, m.offset(), 1e-12);
        assertEquals(0, v.min());
        assertEquals(65535, v.max());
        for (int i = 0; i < N; i++) {
            assertEquals(f[i], m.toOriginal(v.value(i)), m.scale() / 2 + 1e-9);
        }
    }

    @Test
    void nrrdSignedShortIsShiftedLosslessly() throws IOException {
        short[] s = new short[N];
        for (int i = 0; i < N; i++) {
            s[i] = (short) (-1024 + 97 * i);
        }
        String h = "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 4 3\nendian: little\nencoding: gz\n\n";
        Volume v = VolumeIO.read(write(dir, "s.nrrd", ascii(h), gzip(shorts(ByteOrder.LITTLE_ENDIAN, s))));
        assertEquals(new ValueMapping(1, -1024), v.mapping());
        for (int i = 0; i < N; i++) {
            assertEquals(s[i], v.mapping().toOriginal(v.value(i)), 0.0);
        }
    }

    @Test
    void nhdrWithDetachedDataLineSkipAndByteSkip() throws IOException {
        write(dir, "data/payload.bin", ascii("first line\nsecond line\n"), new byte[] {1, 2, 3}, u16(N, ByteOrder.LITTLE_ENDIAN));
        String h = "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 5 4 3\nendian: little\nencoding: raw\n"
                + "line skip: 2\nbyte skip: 3\ndata file: data/payload.bin\n";
        Path nhdr = write(dir, "detached.nhdr", ascii(h));
        assertEquals(VolumeFormat.NRRD, VolumeIO.detectFormat(nhdr));
        Volume v = VolumeIO.read(nhdr);
        assertSignal16(v);
        assertEquals("detached.nhdr", v.name());

        write(dir, "tail.raw", new byte[123], u16(N, ByteOrder.BIG_ENDIAN));
        String end = "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 5 4 3\nendian: big\nencoding: raw\n"
                + "byte skip: -1\ndatafile: tail.raw\n";
        assertSignal16(VolumeIO.read(write(dir, "end.nhdr", ascii(end))));

        write(dir, "z.raw.gz", gzip(concat(new byte[10], u8(N))));
        String gz = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 5 4 3\nencoding: gzip\nbyte skip: 10\ndata file: z.raw.gz\n";
        assertSignal8(VolumeIO.read(write(dir, "gz.nhdr", ascii(gz))));
    }

    // ---- MetaImage ----

    @Test
    void mhaLocalUshortMsbWithElementSizeFallback() throws IOException {
        String h = "ObjectType = Image\nNDims = 3\nDimSize = 5 4 3\nElementSize = 0.7 0.7 1.4\n"
                + "BinaryDataByteOrderMSB = True\nElementType = MET_USHORT\nElementDataFile = LOCAL\n";
        Volume v = VolumeIO.read(write(dir, "local.mha", ascii(h), u16(N, ByteOrder.BIG_ENDIAN)));
        assertSignal16(v);
        assertArrayEquals(new double[] {0.7, 0.7, 1.4}, v.spacing());
        assertEquals("local.mha", v.name());
    }

    @Test
    void mhdWithSeparateDataHeaderSizeAndDataAtTheEnd() throws IOException {
        write(dir, "sub/skip.raw", new byte[16], u8(N));
        String h = "NDims = 3\nDimSize = 5 4 3\nElementSpacing = 1 2 3\nHeaderSize = 16\nElementType = MET_UCHAR\n"
                + "ElementDataFile = sub/skip.raw\n";
        Volume v = VolumeIO.read(write(dir, "skip.mhd", ascii(h)));
        assertSignal8(v);
        assertArrayEquals(new double[] {1, 2, 3}, v.spacing());

        write(dir, "end.raw", new byte[99], u16(N, ByteOrder.LITTLE_ENDIAN));
        String end = "NDims = 3\nDimSize = 5 4 3\nHeaderSize = -1\nElementByteOrderMSB = False\nElementType = MET_USHORT\n"
                + "ElementNumberOfChannels = 1\nElementDataFile = end.raw\n";
        assertSignal16(VolumeIO.read(write(dir, "end.mhd", ascii(end))));
    }

    @Test
    void mhaCompressedSignedShortAndIntegralFloat() throws IOException {
        short[] s = new short[N];
        for (int i = 0; i < N; i++) {
            s[i] = (short) (i % 2 == 0 ? -32768 + i : 32767 - i);
        }
        byte[] packed = zlib(shorts(ByteOrder.LITTLE_ENDIAN, s));
        String h = "NDims = 3\nDimSize = 5 4 3\nCompressedData = True\nCompressedDataSize = " + packed.length
                + "\nElementType = MET_SHORT\nElementDataFile = LOCAL\n";
        Volume v = VolumeIO.read(write(dir, "packed.mha", ascii(h), packed));
        assertEquals(new ValueMapping(1, -32768), v.mapping());
        for (int i = 0; i < N; i++) {
            assertEquals(s[i], v.mapping().toOriginal(v.value(i)), 0.0, "voxel " + i);
        }

        float[] f = new float[N];
        for (int i = 0; i < N; i++) {
            f[i] = signal16(i);
        }
        String fh = "NDims = 3\nDimSize = 5 4 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
        assertSignal16(VolumeIO.read(write(dir, "whole.mha", ascii(fh), floats(ByteOrder.LITTLE_ENDIAN, f))));
    }

    // ---- detection and mappings ----

    @Test
    void contentDecidesBeforeTheExtension() throws IOException {
        String nrrd = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 5 4 3\nencoding: raw\n\n";
        Path a = write(dir, "looks_5x4x3.raw", ascii(nrrd), u8(N));
        assertEquals(VolumeFormat.NRRD, VolumeIO.detectFormat(a));
        assertSignal8(VolumeIO.read(a));
        Path b = write(dir, "meta.txt", ascii("NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), u8(N));
        assertEquals(VolumeFormat.METAIMAGE, VolumeIO.detectFormat(b));
        Volume v8 = Volume.ofBytes("v", DIMS, new double[] {1, 1, 1}, u8(N));
        Path c = dir.resolve("field.dat");
        VolumeIO.writeFld(v8, c);
        assertEquals(VolumeFormat.FLD, VolumeIO.detectFormat(c));
        assertSignal8(VolumeIO.read(c));
        assertEquals(VolumeFormat.RAW, VolumeIO.detectFormat(write(dir, "vol_5x4x3.img", u8(N))));
    }

    @Test
    void extensionsNameTheirFormat() {
        assertEquals(VolumeFormat.METAIMAGE, VolumeFormat.fromFileName("Brain.MHA").orElseThrow());
        assertEquals(VolumeFormat.NRRD, VolumeFormat.fromFileName("x.nhdr").orElseThrow());
        assertEquals(VolumeFormat.FLD, VolumeFormat.fromFileName("carp8.fld").orElseThrow());
        assertTrue(VolumeFormat.fromFileName("archive.raw.gz").isEmpty());
        assertTrue(VolumeFormat.fromFileName("README").isEmpty());
    }

    @Test
    void mappingPrefersIdentityThenShiftThenScale() {
        assertEquals(ValueMapping.IDENTITY, VoxelDecoder.chooseMapping(0, 65535, true, 65535));
        assertEquals(new ValueMapping(1, -5), VoxelDecoder.chooseMapping(-5, 65530, true, 65535));
        assertEquals(new ValueMapping(70000.0 / 65535, -5), VoxelDecoder.chooseMapping(-5, 69995, true, 65535));
        assertEquals(new ValueMapping(1.0 / 255, 0), VoxelDecoder.chooseMapping(0, 1, false, 255));
        assertEquals(new ValueMapping(1, 2.5), VoxelDecoder.chooseMapping(2.5, 2.5, false, 65535));
        assertEquals(ValueMapping.IDENTITY, VoxelDecoder.chooseMapping(Double.POSITIVE_INFINITY,
                Double.NEGATIVE_INFINITY, true, 65535));
    }

    @Test
    void nonFiniteFloatsAreLeftOutOfTheRangeAndStoredAsZero() throws IOException {
        float[] f = new float[N];
        for (int i = 0; i < N; i++) {
            f[i] = 10 + i;
        }
        f[7] = Float.NaN;
        f[8] = Float.POSITIVE_INFINITY;
        String h = "NDims = 3\nDimSize = 5 4 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
        Volume v = VolumeIO.read(write(dir, "nan.mha", ascii(h), floats(ByteOrder.LITTLE_ENDIAN, f)));
        assertTrue(v.mapping().isIdentity(), "integers 10..69 fit unchanged");
        assertEquals(0, v.value(7));
        assertEquals(0, v.value(8));
        assertEquals(69, v.value(59));
    }
}
