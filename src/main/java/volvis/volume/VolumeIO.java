package volvis.volume;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;

/**
 * The one entry point for reading and writing volume files. The reader is chosen by content first
 * (AVS {@code # AVS}, NRRD magic, MetaImage keys), then by extension ({@code .fld}, {@code .raw},
 * {@code .dat}, {@code .mhd}/{@code .mha}, {@code .nrrd}/{@code .nhdr}). Every reader validates the whole
 * header against the file size before allocating, and reports a bad file as a
 * {@link VolumeFormatException} naming the file, the field and what was expected.
 *
 * <p>Formats: AVS field files ({@code data=byte|short}, short little-endian and unsigned; spacing from
 * {@code min_ext}/{@code max_ext} only); headerless {@code .raw} with the layout in the name
 * ({@code name_256x256x128_uint16.raw}, type inferred from the size when missing, {@code _be} for
 * big-endian) and in a sidecar {@code NAME.json} beside it, its header (dims, type, spacing, endianness;
 * where both give a field they must agree), or given by {@link #readRaw}; TU Wien {@code .dat};
 * MetaImage; NRRD (raw and gzip). Types other than 8/16-bit unsigned are mapped onto 8/16 bits and the
 * mapping is kept in {@link Volume#mapping()}. The volume's name is the file name.
 */
public final class VolumeIO {
    private static final Set<String> METAIMAGE_KEYS = Set.of("objecttype", "objectsubtype", "ndims", "dimsize",
            "elementtype", "comment", "transformmatrix", "offset", "headersize", "binarydata", "elementspacing",
            "elementdatafile", "binarydatabyteordermsb", "elementbyteordermsb", "compresseddata", "elementnumberofchannels");

    private VolumeIO() {
    }

    /**
     * Options for {@link #read(Path, ReadOptions)}.
     *
     * @param ignoreChannelCount read MetaImage data as one channel whatever {@code ElementNumberOfChannels}
     *                           claims: for headers that claim several channels over data holding one value
     *                           per voxel (such as the Teddybear sample); the size must then fit one channel
     */
    public record ReadOptions(boolean ignoreChannelCount) {
        public static final ReadOptions DEFAULT = new ReadOptions(false);

        /** Options that read a MetaImage file as one channel per voxel. */
        public static ReadOptions singleChannel() {
            return new ReadOptions(true);
        }
    }

    /** Reads a volume, choosing the format from the file's content and extension. */
    public static Volume read(Path file) throws IOException {
        return read(file, ReadOptions.DEFAULT);
    }

    /** Reads a volume with options (see {@link ReadOptions}); the format is chosen as by {@link #read(Path)}. */
    public static Volume read(Path file, ReadOptions options) throws IOException {
        return reading(file, () -> switch (detectFormat(file)) {
            case FLD -> FldReader.read(file);
            case RAW -> RawReader.readByName(file);
            case DAT -> DatReader.read(file);
            case METAIMAGE -> MetaImageReader.read(file, options);
            case NRRD -> NrrdReader.read(file);
        });
    }

    /**
     * Reads a headerless file with the given layout; the file must hold exactly the header and the voxels.
     * The layout replaces what the name and a sidecar say, so the spacing is 1, 1, 1.
     */
    public static Volume readRaw(Path file, RawLayout layout) throws IOException {
        return reading(file, () -> {
            requireFile(file);
            return RawReader.read(file, layout);
        });
    }

    @FunctionalInterface
    private interface FileRead<T> {
        T run() throws IOException;
    }

    /**
     * The one place where whatever reading {@code file} threw becomes a {@link VolumeFormatException}
     * naming that file: the readers' own exceptions pass; a failed system call, a size that overflowed
     * 64-bit arithmetic or a value a constructor refused is reported with the file it came from.
     */
    private static <T> T reading(Path file, FileRead<T> read) throws IOException {
        try {
            return read.run();
        } catch (VolumeFormatException e) {
            if (e.file() == null || e.file().equals(file)) {
                throw e;
            }
            // a problem of the data file a header names: the user opened the header
            throw new VolumeFormatException(file, "data file " + e.getMessage(), e);
        } catch (IOException e) {
            throw new VolumeFormatException(file, "cannot be read: " + systemMessage(e), e);
        } catch (ArithmeticException e) {
            throw new VolumeFormatException(file, "sizes or offsets in the header overflow 64-bit arithmetic", e);
        } catch (IllegalArgumentException e) {
            throw new VolumeFormatException(file, String.valueOf(e.getMessage()), e);
        }
    }

    /** What the operating system said, without repeating the path it names. */
    static String systemMessage(IOException e) {
        if (e instanceof java.nio.file.FileSystemException f) {
            return f.getReason() != null ? f.getReason() : e.getClass().getSimpleName().replace("Exception", "");
        }
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    /** The format {@link #read} would use for this file. */
    public static VolumeFormat detectFormat(Path file) throws IOException {
        return reading(file, () -> detect(file));
    }

    private static VolumeFormat detect(Path file) throws IOException {
        requireFile(file);
        byte[] head = HeaderFields.readPrefix(file, 512);
        String text = new String(head, StandardCharsets.ISO_8859_1);
        if (FldReader.hasMagic(head)) {
            return VolumeFormat.FLD;
        }
        if (text.startsWith(NrrdReader.MAGIC)) {
            return VolumeFormat.NRRD;
        }
        if (looksLikeMetaImage(text)) {
            return VolumeFormat.METAIMAGE;
        }
        String name = file.getFileName().toString();
        Optional<VolumeFormat> byExtension = VolumeFormat.fromFileName(name);
        if (byExtension.isPresent()) {
            return byExtension.get();
        }
        if (DatReader.looksLikeDat(head, Files.size(file))) {
            return VolumeFormat.DAT;
        }
        if (RawNames.parse(name).dims() != null) {
            return VolumeFormat.RAW;
        }
        throw new VolumeFormatException(file, "unknown format: expected an AVS .fld, .raw (dims in the name), TU Wien .dat,"
                + " MetaImage .mhd/.mha or NRRD .nrrd/.nhdr file");
    }

    /**
     * The layout a file name gives, as in {@code carp_256x256x512_uint16.raw} or {@code head_128x128x112.raw}
     * (then the type is uint8 or uint16 when the file size fits exactly one of them); {@code _be}/{@code _le}
     * tokens choose the byte order (default little-endian). Empty when the name gives no complete layout.
     */
    public static Optional<RawLayout> layoutFromName(Path file) {
        return Optional.ofNullable(RawNames.layout(file));
    }

    /**
     * Whether {@link #read} knows the layout of this headerless file without being told: its name gives the
     * whole layout, or a sidecar {@code NAME.json} beside it is its header (a broken sidecar counts: reading
     * then reports what is wrong with it).
     */
    public static boolean rawLayoutKnown(Path file) {
        return RawReader.layoutKnown(file);
    }

    /**
     * Whether nothing describes this headerless file, so its layout can only be guessed: its name names no
     * dims (nor anything {@link #read} would refuse, such as four sizes) and no sidecar {@code NAME.json} is
     * beside it.
     */
    public static boolean rawLayoutUnknown(Path file) {
        RawNames.Parsed p = RawNames.parse(file.getFileName().toString());
        return p.dims() == null && p.problem() == null && !RawReader.layoutKnown(file);
    }

    /**
     * Every layout a headerless file's size allows (plausible header sizes, uint8 and uint16 in both byte
     * orders, dims within {@link RawLayoutCandidates}' aspect bounds), the most plausible first: ranked by how
     * smooth the data is along rows, between rows and between slices under each ({@link RawLayoutGuesser}).
     * Empty when no layout fits the size.
     */
    public static List<RankedLayout> guessRawLayouts(Path file) throws IOException {
        return reading(file, () -> {
            requireFile(file);
            return RawLayoutGuesser.rank(file);
        });
    }

    private static void requireFile(Path file) throws VolumeFormatException {
        if (!Files.isRegularFile(file)) {
            throw new VolumeFormatException(file, Files.exists(file) ? "not a regular file" : "file not found");
        }
    }

    private static boolean looksLikeMetaImage(String text) {
        for (String line : text.split("\n")) {
            String t = line.trim();
            if (t.isEmpty()) {
                continue;
            }
            int eq = t.indexOf('=');
            return eq > 0 && METAIMAGE_KEYS.contains(t.substring(0, eq).trim().toLowerCase(Locale.ROOT));
        }
        return false;
    }

    /**
     * Writes an AVS field file as the course skeleton reads it: ASCII header, two form feeds, voxels
     * (x fastest; {@code short} little-endian). The spacing is kept in {@code min_ext}/{@code max_ext}.
     */
    public static void writeFld(Volume v, Path file) throws IOException {
        StringBuilder h = new StringBuilder();
        h.append("# AVS field file\n");
        h.append("# written by VolVis: ").append(v.name()).append('\n');
        h.append("ndim=3\n");
        h.append("dim1=").append(v.dimX()).append('\n');
        h.append("dim2=").append(v.dimY()).append('\n');
        h.append("dim3=").append(v.dimZ()).append('\n');
        h.append("nspace=3\n");
        h.append("veclen=1\n");
        h.append("data=").append(v.type() == VoxelType.UINT8 ? "byte" : "short").append('\n');
        h.append("field=uniform\n");
        h.append(String.format(Locale.ROOT, "min_ext=0 0 0%n"));
        h.append(String.format(Locale.ROOT, "max_ext=%s %s %s%n",
                fmt(v.extent(0)), fmt(v.extent(1)), fmt(v.extent(2))));
        try {
            writeFldData(v, h.toString(), file);
        } catch (IOException e) {
            throw new IOException(file + ": cannot be written: " + systemMessage(e), e);
        }
    }

    private static void writeFldData(Volume v, String header, Path file) throws IOException {
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            out.write(header.replace(System.lineSeparator(), "\n").getBytes(StandardCharsets.US_ASCII));
            out.write(0x0C);
            out.write(0x0C);
            int n = v.voxelCount();
            if (v.type() == VoxelType.UINT8) {
                out.write(v.rawBytes(), 0, n);
            } else {
                byte[] buf = new byte[2 * Math.min(n, 1 << 15)];
                for (int start = 0; start < n; start += buf.length / 2) {
                    int count = Math.min(buf.length / 2, n - start);
                    for (int i = 0; i < count; i++) {
                        int s = v.value(start + i);
                        buf[2 * i] = (byte) s;
                        buf[2 * i + 1] = (byte) (s >>> 8);
                    }
                    out.write(buf, 0, 2 * count);
                }
            }
        }
    }

    private static String fmt(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }
}
