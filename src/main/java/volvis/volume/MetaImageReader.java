package volvis.volume;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;

/**
 * MetaImage volumes: {@code .mhd} headers with a separate data file, and {@code .mha} files with the
 * data after the header ({@code ElementDataFile = LOCAL}). Lines are {@code Key = Value};
 * {@code ElementDataFile} is the last one. Supports 3-D images of MET_UCHAR, MET_CHAR, MET_USHORT,
 * MET_SHORT, MET_UINT, MET_INT, MET_FLOAT and MET_DOUBLE (non-8/16-bit-unsigned types are mapped, see
 * {@link VoxelDecoder}), either byte order, {@code HeaderSize} (-1: data at the end of the file) and
 * zlib-compressed data.
 */
final class MetaImageReader {
    private static final int MAX_HEADER_BYTES = 1 << 20;

    private MetaImageReader() {
    }

    /** A parsed header and where its data starts when it is LOCAL (after the ElementDataFile line). */
    private record Header(HeaderFields fields, long localDataStart) {
    }

    static Volume read(Path file, VolumeIO.ReadOptions options) throws IOException {
        Header header = parse(file);
        HeaderFields h = header.fields();
        Optional<String> objectType = h.optional("ObjectType");
        if (objectType.isPresent() && !objectType.get().trim().equalsIgnoreCase("Image")) {
            throw h.error("ObjectType", "expected Image, got " + UserText.quote(objectType.get().trim()));
        }
        int ndims = h.requireInt("NDims");
        if (ndims != 3) {
            throw h.error("NDims", "expected 3 (VolVis reads 3-D volumes), got " + ndims);
        }
        int[] dims = h.requirePositiveInts("DimSize", 3);
        ElementType type = elementType(h);
        int channels = h.has("ElementNumberOfChannels") ? h.requireInt("ElementNumberOfChannels") : 1;
        if (channels < 1) {
            throw h.error("ElementNumberOfChannels", "expected a positive integer, got " + channels);
        }
        double[] spacing = spacing(h);
        if (!h.optionalBoolean("BinaryData", true)) {
            throw h.error("BinaryData", "ASCII MetaImage data (BinaryData = False) is not supported; expected True");
        }
        boolean msb = h.has("BinaryDataByteOrderMSB") ? h.optionalBoolean("BinaryDataByteOrderMSB", false)
                : h.optionalBoolean("ElementByteOrderMSB", false);
        ByteOrder order = msb ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        boolean compressed = h.optionalBoolean("CompressedData", false);
        long headerSize = h.optionalLong("HeaderSize", 0);
        if (headerSize < -1) {
            throw h.error("HeaderSize", "expected -1 (data at the end) or a byte count >= 0, got " + headerSize);
        }

        Path dataFile = dataFile(h, file);
        long base = dataFile.equals(file) ? header.localDataStart() : 0;
        long dataSize = Files.size(dataFile);
        long voxels = HeaderFields.voxelCount(file, dims);
        String dataName = dataFile.getFileName().toString();
        String shape = HeaderFields.dimsText(dims) + " " + h.require("ElementType", "");

        if (options.ignoreChannelCount()) {
            channels = 1;
        }
        long oneChannel = voxels * type.bytes();
        long payload = Math.multiplyExact(oneChannel, (long) channels);
        if (compressed) {
            if (headerSize == -1) {
                throw h.error("HeaderSize", "-1 (data at the end) cannot be used with CompressedData = True");
            }
            if (channels > 1) {
                throw channelError(h, channels);
            }
            if (headerSize > dataSize - base) {
                throw h.error("HeaderSize", headerSize + " bytes to skip, but " + dataName + " holds "
                        + Math.max(0, dataSize - base) + (base > 0 ? " after the header" : ""));
            }
            long offset = base + headerSize;
            long end = dataSize;
            if (h.has("CompressedDataSize")) {
                long csize = h.parseLong("CompressedDataSize", h.require("CompressedDataSize", ""));
                if (csize <= 0) {
                    throw h.error("CompressedDataSize", "expected a positive byte count, got " + csize);
                }
                if (csize > dataSize - offset) {
                    throw h.error("CompressedDataSize", csize + " compressed bytes claimed, " + dataName + " holds "
                            + Math.max(0, dataSize - offset) + " after the header");
                }
                end = offset + csize;
            }
            VoxelPayload data = VoxelPayload.deflated(dataFile, offset, end, 0, payload, order, shape + " voxels");
            return VoxelDecoder.decode(file.getFileName().toString(), dims, spacing, type, data)
                    .withOrientation(orientation(h));
        }

        long available = dataSize - base - Math.max(headerSize, 0);
        if (available < payload) {
            if (channels > 1 && available == oneChannel) {
                throw new ChannelCountMismatchException(file, "header and data contradict each other: ElementNumberOfChannels"
                        + " = " + channels + " with " + shape + " needs " + payload + " bytes, " + dataName + " holds "
                        + available + ", one channel per voxel (single-channel reading reads it)");
            }
            throw new VolumeFormatException(file, "truncated: " + shape + (channels > 1 ? " x " + channels + " channels" : "")
                    + " needs " + payload + " bytes, " + dataName + " holds " + Math.max(available, 0)
                    + (base + Math.max(headerSize, 0) > 0 ? " after the header" : ""));
        }
        if (headerSize != -1 && available > payload) {
            throw new VolumeFormatException(file, dataName + " holds " + HeaderFields.bytes(available - payload) + " more than the "
                    + payload + " that " + shape + " needs (wrong DimSize or ElementType? HeaderSize = -1 reads the data"
                    + " from the end)");
        }
        if (channels > 1) {
            throw channelError(h, channels);
        }
        long offset = headerSize == -1 ? dataSize - payload : base + headerSize;
        VoxelPayload data = VoxelPayload.stored(dataFile, offset, payload, order);
        return VoxelDecoder.decode(file.getFileName().toString(), dims, spacing, type, data)
                .withOrientation(orientation(h));
    }

    /** The {@code AnatomicalOrientation} code's patient orientation (MetaImage names each axis's start side); or null. */
    private static AnatomicalOrientation orientation(HeaderFields h) throws VolumeFormatException {
        return h.has("AnatomicalOrientation") ? AnatomicalOrientation.fromMetaImage(h.require("AnatomicalOrientation", ""))
                : null;
    }

    private static VolumeFormatException channelError(HeaderFields h, int channels) {
        return h.error("ElementNumberOfChannels", channels + " channels per voxel; VolVis reads one value per voxel"
                + " (expected 1)");
    }

    private static Header parse(Path file) throws IOException {
        byte[] b = HeaderFields.readPrefix(file, MAX_HEADER_BYTES);
        HeaderFields h = new HeaderFields(file);
        int start = 0;
        int lineNo = 0;
        while (start < b.length) {
            int nl = start;
            while (nl < b.length && b[nl] != '\n') {
                nl++;
            }
            lineNo++;
            String raw = new String(b, start, nl - start, StandardCharsets.ISO_8859_1);
            start = nl + 1;
            HeaderFields.requireTextLine(file, lineNo, raw);
            String line = raw.trim();
            if (line.isEmpty()) {
                continue;
            }
            int eq = line.indexOf('=');
            if (eq <= 0) {
                throw new VolumeFormatException(file, "line " + lineNo + ": expected 'Key = Value', got "
                        + UserText.quote(line));
            }
            String key = line.substring(0, eq).trim();
            h.put(key, line.substring(eq + 1).trim(), lineNo);
            if (key.equalsIgnoreCase("ElementDataFile")) {
                if (!line.substring(eq + 1).trim().equalsIgnoreCase("LOCAL")) {
                    requireNothingAfter(file, b, start, lineNo);
                }
                return new Header(h, Math.min(start, b.length));
            }
        }
        throw new VolumeFormatException(file, "missing field 'ElementDataFile' (expected LOCAL or a data file name as"
                + " the header's last line)");
    }

    /**
     * A header whose data lies in another file ends at ElementDataFile: MetaImage readers stop there, so a
     * field after it would be silently ignored (and is refused instead).
     */
    private static void requireNothingAfter(Path file, byte[] b, int from, int lineNo) throws VolumeFormatException {
        int line = lineNo + 1;
        int start = from;
        while (start < b.length) {
            int nl = start;
            while (nl < b.length && b[nl] != '\n') {
                nl++;
            }
            String text = new String(b, start, nl - start, StandardCharsets.ISO_8859_1).trim();
            if (!text.isEmpty()) {
                throw new VolumeFormatException(file, "line " + line + ": " + UserText.quote(text) + " after ElementDataFile"
                        + " (line " + lineNo + "), which must be the header's last field");
            }
            start = nl + 1;
            line++;
        }
    }

    private static ElementType elementType(HeaderFields h) throws VolumeFormatException {
        String t = h.require("ElementType", "MET_UCHAR, MET_USHORT, MET_SHORT or MET_FLOAT").trim().toUpperCase(Locale.ROOT);
        return switch (t) {
            case "MET_UCHAR" -> ElementType.UINT8;
            case "MET_CHAR" -> ElementType.INT8;
            case "MET_USHORT" -> ElementType.UINT16;
            case "MET_SHORT" -> ElementType.INT16;
            case "MET_UINT" -> ElementType.UINT32;
            case "MET_INT" -> ElementType.INT32;
            case "MET_FLOAT" -> ElementType.FLOAT32;
            case "MET_DOUBLE" -> ElementType.FLOAT64;
            default -> throw h.error("ElementType", "unsupported " + UserText.quote(t) + "; expected MET_UCHAR, MET_CHAR, MET_USHORT,"
                    + " MET_SHORT, MET_UINT, MET_INT, MET_FLOAT or MET_DOUBLE");
        };
    }

    private static double[] spacing(HeaderFields h) throws VolumeFormatException {
        String key = h.has("ElementSpacing") ? "ElementSpacing" : "ElementSize";
        Optional<double[]> s = h.optionalDoubles(key, 3);
        if (s.isEmpty()) {
            return new double[] {1, 1, 1};
        }
        h.checkSpacing(key, s.get(), "");
        return s.get();
    }

    private static Path dataFile(HeaderFields h, Path file) throws VolumeFormatException {
        String name = h.require("ElementDataFile", "LOCAL or a file name").trim();
        if (name.equalsIgnoreCase("LOCAL")) {
            return file;
        }
        if (name.isEmpty() || name.toUpperCase(Locale.ROOT).startsWith("LIST") || name.contains("%")) {
            throw h.error("ElementDataFile", UserText.quote(name) + ": data split over several files is not supported; expected"
                    + " LOCAL or one file name");
        }
        return h.dataFileBeside("ElementDataFile", name, file);
    }
}
