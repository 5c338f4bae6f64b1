package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.volume.VolumeIOSyntheticTest.ascii;
import static volvis.volume.VolumeIOSyntheticTest.gzip;
import static volvis.volume.VolumeIOSyntheticTest.shorts;
import static volvis.volume.VolumeIOSyntheticTest.u16;
import static volvis.volume.VolumeIOSyntheticTest.u8;
import static volvis.volume.VolumeIOSyntheticTest.write;
import static volvis.volume.VolumeIOSyntheticTest.zlib;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Broken files made here, one problem each: every reader must refuse them with a message that names
 * the file and the problem, and must do so before allocating (headers claiming 100000³ voxels are tiny).
 */
class VolumeIOCorruptFileTest {
    private static final byte[] FF = {0x0C, 0x0C};
    private static final String FLD_TAIL = "nspace=3\nveclen=1\ndata=byte\nfield=uniform\n";
    private static final String FLD_OK = "# AVS field file\nndim=3\ndim1=5\ndim2=4\ndim3=3\n" + FLD_TAIL;
    private static final String MHA = "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
    private static final String NRRD_U8 = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 5 4 3\nencoding: raw\n\n";

    /** Writes the broken file into the directory and returns it. */
    @FunctionalInterface
    interface Maker {
        Path make(Path dir) throws IOException;
    }

    private static Arguments bad(String name, Maker maker, String... fragments) {
        return Arguments.of(name, maker, List.of(fragments));
    }

    private static String fld(String body) {
        return "# AVS field file\n" + body;
    }

    static Stream<Arguments> brokenFiles() {
        return Stream.of(
            // AVS .fld
            bad("fld wrong magic", d -> write(d, "magic.fld", ascii("AVS field\nndim=3\n"), FF, u8(60)),
                    "not an AVS field file", "# AVS field file"),
            bad("fld no form feeds", d -> write(d, "noff.fld", ascii(FLD_OK), u8(60)), "two form feeds"),
            bad("fld missing dim2", d -> write(d, "nodim.fld", ascii(fld("ndim=3\ndim1=5\ndim3=3\n" + FLD_TAIL)), FF, u8(60)),
                    "missing field 'dim2'"),
            bad("fld non-numeric dim", d -> write(d, "abc.fld", ascii(fld("ndim=3\ndim1=abc\ndim2=4\ndim3=3\n" + FLD_TAIL)),
                    FF, u8(60)), "'dim1'", "expected an integer", "'abc'"),
            bad("fld zero dim", d -> write(d, "zero.fld", ascii(fld("ndim=3\ndim1=5\ndim2=4\ndim3=0\n" + FLD_TAIL)), FF, u8(60)),
                    "'dim3'", "expected a positive integer, got 0"),
            bad("fld negative dim", d -> write(d, "neg.fld", ascii(fld("ndim=3\ndim1=-5\ndim2=4\ndim3=3\n" + FLD_TAIL)), FF),
                    "'dim1'", "positive", "-5"),
            bad("fld 100000^3", d -> write(d, "huge.fld", ascii(fld("ndim=3\ndim1=100000\ndim2=100000\ndim3=100000\n"
                    + FLD_TAIL)), FF, u8(60)), "100000x100000x100000", "1000000000000000 voxels", "largest supported"),
            bad("fld dims exceed the file", d -> write(d, "big.fld", ascii(fld("ndim=3\ndim1=2000\ndim2=1000\ndim3=1000\n"
                    + FLD_TAIL)), FF, u8(60)), "truncated", "2000x1000x1000", "2000000000 bytes", "holds 60"),
            bad("fld truncated payload", d -> write(d, "trunc.fld", ascii(FLD_OK), FF, u8(59)), "truncated", "60 bytes",
                    "holds 59"),
            bad("fld trailing junk", d -> write(d, "junk.fld", ascii(FLD_OK), FF, u8(64)), "4 bytes of trailing data"),
            bad("fld short data too short", d -> write(d, "short.fld", ascii(FLD_OK.replace("byte", "short")), FF, u8(60)),
                    "truncated", "uint16", "120 bytes"),
            bad("fld float data", d -> write(d, "float.fld", ascii(FLD_OK.replace("byte", "float")), FF, u8(240)),
                    "'data'", "expected byte or short", "'float'"),
            bad("fld veclen 3", d -> write(d, "vec.fld", ascii(FLD_OK.replace("veclen=1", "veclen=3")), FF, u8(180)),
                    "'veclen'", "expected 1, got 3"),
            bad("fld ndim 2", d -> write(d, "ndim.fld", ascii(FLD_OK.replace("ndim=3", "ndim=2")), FF, u8(60)),
                    "'ndim'", "expected 3, got 2"),
            bad("fld rectilinear", d -> write(d, "rect.fld", ascii(FLD_OK.replace("uniform", "rectilinear")), FF, u8(60)),
                    "'field'", "expected 'uniform'", "rectilinear"),
            bad("fld external variable", d -> write(d, "ext.fld", ascii(FLD_OK + "variable 1 file=data.bin filetype=binary\n"),
                    FF, u8(60)), "external data references", "variable 1 file=data.bin"),
            bad("fld duplicate key", d -> write(d, "dup.fld", ascii(FLD_OK + "dim1=6\n"), FF, u8(60)),
                    "'dim1' appears twice"),
            bad("fld only min_ext", d -> write(d, "ext1.fld", ascii(FLD_OK + "min_ext=0 0 0\n"), FF, u8(60)),
                    "'max_ext' is missing"),
            bad("fld bad extents", d -> write(d, "ext2.fld", ascii(FLD_OK + "min_ext=0 0 0\nmax_ext=1 2\n"), FF, u8(60)),
                    "'max_ext'", "expected 3 numbers"),
            bad("fld no key=value", d -> write(d, "line.fld", ascii(FLD_OK + "hello world\n"), FF, u8(60)),
                    "expected key=value", "hello world"),
            // .raw
            bad("raw without dims", d -> write(d, "nodims.raw", u8(60)), "dims in the name"),
            bad("raw size mismatch", d -> write(d, "v_5x4x3_uint8.raw", u8(61)), "size mismatch", "60 bytes", "holds 61"),
            bad("raw truncated", d -> write(d, "v_5x4x3_uint16.raw", u8(100)), "truncated", "120 bytes", "holds 100"),
            bad("raw type undecided", d -> write(d, "v_5x4x3.raw", u8(90)), "no type", "60 bytes for uint8",
                    "120 bytes for uint16", "holds 90"),
            bad("raw float name", d -> write(d, "v_5x4x3_float32.raw", u8(240)), "'float32'", "uint8 or uint16"),
            bad("raw 100000^3 name", d -> write(d, "v_100000x100000x100000_uint8.raw", u8(60)), "largest supported"),
            bad("raw zero dim in name", d -> write(d, "v_5x0x3_uint8.raw", u8(60)), "out of range"),
            // TU Wien .dat
            bad("dat too short", d -> write(d, "short.dat", new byte[] {5, 0, 4}), "too short", "6-byte header"),
            bad("dat zero dim", d -> write(d, "zero.dat", shorts(ByteOrder.LITTLE_ENDIAN, (short) 5, (short) 0, (short) 3)),
                    "dim Y is 0"),
            bad("dat truncated", d -> write(d, "trunc.dat", shorts(ByteOrder.LITTLE_ENDIAN, (short) 5, (short) 4, (short) 3),
                    u8(100)), "truncated", "5x4x3", "126 bytes", "holds 106"),
            bad("dat trailing", d -> write(d, "trail.dat", shorts(ByteOrder.LITTLE_ENDIAN, (short) 5, (short) 4, (short) 3),
                    u8(122)), "size mismatch", "2 bytes of trailing data"),
            bad("dat huge dims", d -> write(d, "huge.dat", shorts(ByteOrder.LITTLE_ENDIAN, (short) -1, (short) -1, (short) -1)),
                    "65535x65535x65535", "largest supported"),
            // MetaImage
            bad("mha missing DimSize", d -> write(d, "nodims.mha", ascii(MHA.replace("DimSize = 5 4 3\n", "")), u8(60)),
                    "missing field 'DimSize'"),
            bad("mha 2-D", d -> write(d, "twod.mha", ascii(MHA.replace("NDims = 3", "NDims = 2")), u8(60)),
                    "'NDims'", "expected 3", "got 2"),
            bad("mha DimSize text", d -> write(d, "text.mha", ascii(MHA.replace("5 4 3", "5 four 3")), u8(60)),
                    "'DimSize'", "expected an integer", "'four'"),
            bad("mha DimSize count", d -> write(d, "count.mha", ascii(MHA.replace("5 4 3", "5 4")), u8(60)),
                    "'DimSize'", "expected 3 positive integers, got 2 values"),
            bad("mha DimSize zero", d -> write(d, "zero.mha", ascii(MHA.replace("5 4 3", "5 0 3")), u8(60)),
                    "'DimSize'", "got 0"),
            bad("mha 100000^3", d -> write(d, "huge.mha", ascii(MHA.replace("5 4 3", "100000 100000 100000")), u8(60)),
                    "100000x100000x100000", "largest supported"),
            bad("mha unsupported type", d -> write(d, "long.mha", ascii(MHA.replace("MET_UCHAR", "MET_ULONG_LONG")), u8(480)),
                    "'ElementType'", "unsupported 'MET_ULONG_LONG'", "MET_FLOAT"),
            bad("mha truncated", d -> write(d, "trunc.mha", ascii(MHA), u8(50)), "truncated", "60 bytes", "holds 50"),
            bad("mha trailing", d -> write(d, "trail.mha", ascii(MHA), u8(70)), "10 bytes more than the 60"),
            bad("mha no data file line", d -> write(d, "nofile.mha", ascii("NDims = 3\nDimSize = 5 4 3\n")),
                    "missing field 'ElementDataFile'"),
            bad("mha ascii data", d -> write(d, "ascii.mha", ascii("BinaryData = False\n" + MHA), u8(60)),
                    "'BinaryData'", "not supported"),
            bad("mha consistent 4 channels", d -> write(d, "rgba.mha", ascii("ElementNumberOfChannels = 4\n" + MHA), u8(240)),
                    "'ElementNumberOfChannels'", "4 channels per voxel", "expected 1"),
            bad("mha contradicting channels", d -> write(d, "claims.mha", ascii("ElementNumberOfChannels = 3\n" + MHA), u8(60)),
                    "contradict", "180 bytes", "holds 60", "one channel", "single-channel reading"),
            bad("mhd missing data file", d -> write(d, "gone.mhd", ascii(MHA.replace("LOCAL", "gone.raw"))),
                    "'ElementDataFile'", "'gone.raw' not found"),
            bad("mhd data file list", d -> write(d, "list.mhd", ascii(MHA.replace("LOCAL", "slice%03d.raw 1 3 1"))),
                    "several files"),
            bad("mha corrupt zlib", d -> write(d, "zlib.mha", ascii("CompressedData = True\n" + MHA), u8(60)),
                    "compressed data is corrupt"),
            bad("mha zlib too short", d -> write(d, "zshort.mha", ascii("CompressedData = True\n" + MHA), zlib(u8(30))),
                    "truncated", "30 of 60 bytes"),
            bad("mha zlib huge claim", d -> write(d, "zhuge.mha", ascii("CompressedData = True\n"
                    + MHA.replace("5 4 3", "2000 1000 1000")), zlib(u8(60))), "cannot inflate", "2000000000 bytes"),
            bad("mha bad spacing", d -> write(d, "spacing.mha", ascii("ElementSpacing = 1 0 1\n" + MHA), u8(60)),
                    "'ElementSpacing'", "positive"),
            bad("mha bad boolean", d -> write(d, "bool.mha", ascii("ElementByteOrderMSB = Maybe\n" + MHA), u8(60)),
                    "'ElementByteOrderMSB'", "True or False", "'Maybe'"),
            // NRRD
            bad("nrrd bad magic", d -> write(d, "magic.nrrd", ascii(NRRD_U8.replace("NRRD0004", "NRRX0004")), u8(60)),
                    "not a NRRD file", "magic"),
            bad("nrrd missing sizes", d -> write(d, "nosizes.nrrd", ascii(NRRD_U8.replace("sizes: 5 4 3\n", "")), u8(60)),
                    "missing field 'sizes'"),
            bad("nrrd 4-D", d -> write(d, "fourd.nrrd", ascii(NRRD_U8.replace("dimension: 3", "dimension: 4")
                    .replace("5 4 3", "1 5 4 3")), u8(60)), "'dimension'", "expected 3", "got 4"),
            bad("nrrd sizes non-numeric", d -> write(d, "sizes.nrrd", ascii(NRRD_U8.replace("5 4 3", "5 4 x")), u8(60)),
                    "'sizes'", "expected an integer", "'x'"),
            bad("nrrd 100000^3", d -> write(d, "huge.nrrd", ascii(NRRD_U8.replace("5 4 3", "100000 100000 100000")), u8(60)),
                    "100000x100000x100000", "largest supported"),
            bad("nrrd bzip2", d -> write(d, "bz.nrrd", ascii(NRRD_U8.replace("encoding: raw", "encoding: bzip2")), u8(60)),
                    "'encoding'", "unsupported 'bzip2'", "raw or gzip"),
            bad("nrrd missing endian", d -> write(d, "endian.nrrd", ascii(NRRD_U8.replace("uchar", "short")), u8(120)),
                    "missing field 'endian'", "int16"),
            bad("nrrd block type", d -> write(d, "block.nrrd", ascii(NRRD_U8.replace("uchar", "block")), u8(60)),
                    "'type'", "unsupported 'block'"),
            bad("nrrd truncated", d -> write(d, "trunc.nrrd", ascii(NRRD_U8), u8(10)), "truncated", "60 bytes", "holds 10"),
            bad("nrrd trailing", d -> write(d, "trail.nrrd", ascii(NRRD_U8), u8(61)), "1 byte more than the 60"),
            bad("nrrd gzip truncated", d -> write(d, "cut.nrrd", ascii(NRRD_U8.replace("raw", "gzip")),
                    Arrays.copyOf(gzip(u8(60)), 20)), "corrupt or truncated"),
            bad("nrrd gzip too long", d -> write(d, "long.nrrd", ascii(NRRD_U8.replace("raw", "gzip")), gzip(u8(80))),
                    "inflates to more than the 60 bytes"),
            bad("nrrd gzip byte skip -1", d -> write(d, "skip.nrrd", ascii(NRRD_U8.replace("raw", "gzip")
                    .replace("\n\n", "\nbyte skip: -1\n\n")), gzip(u8(60))), "'byte skip'", "-1 needs encoding raw"),
            bad("nhdr without data file", d -> write(d, "lonely.nhdr", ascii(NRRD_U8.strip() + "\n")),
                    "missing field 'data file'"),
            bad("nhdr data file missing", d -> write(d, "gone.nhdr", ascii(NRRD_U8.strip() + "\ndata file: gone.raw\n")),
                    "'data file'", "'gone.raw' not found"),
            bad("nrrd space directions", d -> write(d, "dirs.nrrd", ascii(NRRD_U8.replace("\n\n",
                    "\nspace dimension: 3\nspace directions: (1,0,0) (0,1,0)\n\n")), u8(60)), "'space directions'",
                    "expected 3 vectors"),
            bad("nrrd line without colon", d -> write(d, "colon.nrrd", ascii(NRRD_U8.replace("\n\n", "\nsizes 5 4 3\n\n")),
                    u8(60)), "expected 'field: description'", "sizes 5 4 3"),
            bad("nrrd line skip past end", d -> {
                write(d, "few.raw", ascii("one line\n"), u8(60));
                return write(d, "few.nhdr", ascii(NRRD_U8.strip() + "\nline skip: 3\ndata file: few.raw\n"));
            }, "'line skip'", "only 1 lines", "expected 3"),
            // issue 16: what a lenient reader would have guessed, and arithmetic on hostile numbers
            bad("fld max_ext below min_ext", d -> write(d, "flip.fld", ascii(FLD_OK + "min_ext=0 0 0\nmax_ext=4 -3 2\n"),
                    FF, u8(60)), "'max_ext'", "axis 2", "expected max_ext > min_ext", "got -3 < 0"),
            bad("fld extents overflowing to a huge spacing", d -> write(d, "wide.fld", ascii(FLD_OK
                    + "min_ext=-1e308 0 0\nmax_ext=1e308 3 2\n"), FF, u8(60)), "'max_ext'", "axis 1 spacing", "1e-9 to 1e9"),
            bad("fld subnormal spacing", d -> write(d, "tiny.fld", ascii(FLD_OK + "min_ext=0 0 0\nmax_ext=4e-320 3 2\n"),
                    FF, u8(60)), "'max_ext'", "1e-9 to 1e9", "got 1e-320"),
            bad("fld hex float", d -> write(d, "hex.fld", ascii(FLD_OK + "min_ext=0 0 0\nmax_ext=0x1p2 3 2\n"), FF, u8(60)),
                    "'max_ext'", "expected a finite decimal number", "'0x1p2'"),
            bad("fld Java float suffix", d -> write(d, "suffix.fld", ascii(FLD_OK + "min_ext=0 0 0\nmax_ext=4d 3 2\n"), FF,
                    u8(60)), "expected a finite decimal number", "'4d'"),
            bad("fld binary line", d -> write(d, "binary.fld", ascii("# AVS field file\nndim=3\u0001\u0002\n"), FF, u8(60)),
                    "line 2 holds the control character 0x01"),
            bad("fld line of 100 KB", d -> write(d, "long.fld", ascii("# AVS field file\n# " + "x".repeat(60_000) + "\n"),
                    FF, u8(60)), "line 2 has 60002 characters"),
            bad("mha binary line", d -> write(d, "binary.mha", new byte[] {1, 2, '=', 3, '\n'}, ascii(MHA), u8(60)),
                    "line 1 holds the control character 0x01"),
            bad("mha spacing 1e308", d -> write(d, "huge.mha", ascii("ElementSpacing = 1 1e308 1\n" + MHA), u8(60)),
                    "'ElementSpacing'", "axis 2 spacing", "got 1e+308"),
            bad("mha HeaderSize near 2^63", d -> write(d, "skip.mha", ascii(MHA.replace("ElementDataFile",
                    "HeaderSize = 9223372036854775000\nElementDataFile")), u8(60)), "truncated", "holds 0"),
            bad("mha compressed HeaderSize near 2^63", d -> write(d, "zskip.mha", ascii("CompressedData = True\n"
                    + MHA.replace("ElementDataFile", "HeaderSize = 9223372036854775000\nElementDataFile")), zlib(u8(60))),
                    "'HeaderSize'", "9223372036854775000 bytes to skip"),
            bad("mhd field after ElementDataFile", d -> {
                write(d, "after.raw", u8(60));
                return write(d, "after.mhd", ascii(MHA.replace("LOCAL", "after.raw") + "ElementSpacing = 2 2 2\n"));
            }, "line 5", "'ElementSpacing = 2 2 2' after ElementDataFile (line 4)"),
            bad("nrrd unknown version", d -> write(d, "future.nrrd", ascii(NRRD_U8.replace("NRRD0004", "NRRD0009")), u8(60)),
                    "expected the magic 'NRRD0001'..'NRRD0005'"),
            bad("nrrd bytes after the gzip stream", d -> write(d, "after.nrrd", ascii(NRRD_U8.replace("raw", "gzip")),
                    gzip(u8(60)), u8(5)), "5 bytes after the end of the compressed data"),
            bad("nrrd second gzip member beyond the voxels", d -> write(d, "twice.nrrd", ascii(NRRD_U8.replace("raw", "gzip")),
                    gzip(u8(60)), gzip(u8(60))), "inflates to more than the 60 bytes"),
            bad("nrrd zlib with bytes after it", d -> write(d, "zafter.nrrd", ascii(NRRD_U8.replace("raw", "gzip")),
                    zlib(u8(60)), u8(2)), "2 bytes after the end of the compressed data"),
            bad("nrrd gzip with reserved flags", d -> {
                byte[] z = gzip(u8(60));
                z[3] |= 0x20;
                return write(d, "flags.nrrd", ascii(NRRD_U8.replace("raw", "gzip")), z);
            }, "reserved gzip header flags 0x20"),
            bad("nrrd gzip with a wrong CRC", d -> {
                byte[] z = gzip(u8(60));
                z[z.length - 8] ^= 1;
                return write(d, "crc.nrrd", ascii(NRRD_U8.replace("raw", "gzip")), z);
            }, "CRC-32 or length does not match"),
            bad("nrrd space direction overflowing", d -> write(d, "far.nrrd", ascii(NRRD_U8.replace("\n\n",
                    "\nspace dimension: 3\nspace directions: (1e200,0,0) (0,1,0) (0,0,1)\n\n")), u8(60)),
                    "'space directions'", "axis 1 spacing", "got Infinity"),
            bad("nrrd hex spacing", d -> write(d, "hex.nrrd", ascii(NRRD_U8.replace("\n\n", "\nspacings: 1 0x1p1 1\n\n")),
                    u8(60)), "'spacings'", "'0x1p1'"),
            bad("nhdr data file error names the header", d -> {
                write(d, "short.raw", u8(59));
                return write(d, "short.nhdr", ascii(NRRD_U8.strip() + "\ndata file: short.raw\n"));
            }, "truncated", "short.raw holds 59"),
            bad("mha doubles spanning more than a double holds", d -> write(d, "span.mha",
                    ascii(MHA.replace("MET_UCHAR", "MET_DOUBLE")), extremeDoubles(60)), "values span", "too wide to map onto"),
            bad("mha doubles spanning less than the smallest normal step", d -> write(d, "flat.mha",
                    ascii(MHA.replace("MET_UCHAR", "MET_DOUBLE")), subnormalDoubles(60)), "values span", "too narrow"),
            bad("raw name with four sizes", d -> write(d, "v_5x4x3x2.raw", u8(120)), "names 4 dimensions", "'5x4x3x2'"),
            // detection
            bad("unknown format", d -> write(d, "mystery.xyz", u8(61)), "unknown format", ".fld"),
            bad("missing file", d -> d.resolve("absent.fld"), "file not found")
        );
    }

    /** n little-endian doubles alternating -1e308 and 1e308: their range overflows to infinity. */
    private static byte[] extremeDoubles(int n) {
        ByteBuffer b = ByteBuffer.allocate(8 * n).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < n; i++) {
            b.putDouble(i % 2 == 0 ? -1e308 : 1e308);
        }
        return b.array();
    }

    /** n little-endian doubles 0 and 1e-320: a 16-bit mapping's scale would underflow. */
    private static byte[] subnormalDoubles(int n) {
        ByteBuffer b = ByteBuffer.allocate(8 * n).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < n; i++) {
            b.putDouble(i % 2 == 0 ? 0 : 1e-320);
        }
        return b.array();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("brokenFiles")
    void brokenFileIsRefusedWithItsProblem(String label, Maker maker, List<String> fragments, @TempDir Path dir)
            throws IOException {
        Path file = maker.make(dir);
        VolumeFormatException e = assertThrows(VolumeFormatException.class, () -> VolumeIO.read(file), label);
        String msg = e.getMessage();
        assertTrue(msg.contains(file.getFileName().toString()), "message does not name the file: " + msg);
        assertEquals(file, e.file());
        for (String f : fragments) {
            assertTrue(msg.contains(f), "message lacks '" + f + "': " + msg);
        }
    }

    @Test
    void gzipDataOfSeveralMembersReadsAsTheirConcatenation(@TempDir Path dir) throws IOException {
        byte[] voxels = u8(60);
        Path f = write(dir, "members.nrrd", ascii(NRRD_U8.replace("raw", "gzip")),
                gzip(Arrays.copyOfRange(voxels, 0, 25)), gzip(Arrays.copyOfRange(voxels, 25, 60)));
        Volume v = VolumeIO.read(f);
        for (int i = 0; i < 60; i++) {
            assertEquals(voxels[i] & 0xFF, v.value(i), "voxel " + i);
        }
    }

    @Test
    void readRawRefusesALayoutThatDoesNotExplainTheSize(@TempDir Path dir) throws IOException {
        Path f = write(dir, "layout.bin", u16(60, ByteOrder.LITTLE_ENDIAN));
        RawLayout wrongHeader = new RawLayout(new int[] {5, 4, 3}, VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN, 4);
        VolumeFormatException e = assertThrows(VolumeFormatException.class, () -> VolumeIO.readRaw(f, wrongHeader));
        assertTrue(e.getMessage().contains("layout.bin") && e.getMessage().contains("4-byte header")
                && e.getMessage().contains("124 bytes"), e.getMessage());
        RawLayout bytes = new RawLayout(new int[] {5, 4, 3}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0);
        VolumeFormatException e2 = assertThrows(VolumeFormatException.class, () -> VolumeIO.readRaw(f, bytes));
        assertTrue(e2.getMessage().contains("60 bytes too many"), e2.getMessage());
    }
}
