package volvis.volume;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;

/**
 * AVS internal field files as the course skeleton reads them: an ASCII header starting with
 * {@code # AVS}, one {@code key=value} per line ({@code #} starts a comment), two form feeds
 * (0x0C 0x0C), then the voxels, x fastest. {@code data=byte} is 8-bit, {@code data=short} is 16-bit
 * little-endian read as unsigned. Spacing comes from {@code min_ext}/{@code max_ext} when present.
 */
final class FldReader {
    static final String MAGIC = "# AVS";
    /** Headers are a few hundred bytes; a file without the two form feeds this early is not a field file. */
    private static final int MAX_HEADER_BYTES = 1 << 16;

    private FldReader() {
    }

    static Volume read(Path file) throws IOException {
        long size = Files.size(file);
        byte[] prefix = HeaderFields.readPrefix(file, MAX_HEADER_BYTES);
        int end = headerEnd(prefix);
        String text = new String(prefix, 0, Math.max(end, 0), StandardCharsets.ISO_8859_1);
        if (!hasMagic(prefix)) {
            throw new VolumeFormatException(file, "not an AVS field file: expected it to start with '# AVS field file'");
        }
        if (end < 0) {
            throw new VolumeFormatException(file, "no end of header: expected two form feeds (0x0C 0x0C) within the first "
                    + prefix.length + " bytes");
        }
        HeaderFields h = parse(file, text);

        expectInt(h, "ndim", 3);
        if (h.has("nspace")) {
            expectInt(h, "nspace", 3);
        }
        expectInt(h, "veclen", 1);
        String field = h.require("field", "uniform").trim();
        if (!field.equalsIgnoreCase("uniform")) {
            throw h.error("field", "expected 'uniform', got " + UserText.quote(field) + " (rectilinear and irregular fields are not supported)");
        }
        int[] dims = {dim(h, "dim1"), dim(h, "dim2"), dim(h, "dim3")};
        ElementType type = dataType(h);
        double[] spacing = spacing(h, dims);

        long voxels = HeaderFields.voxelCount(file, dims);
        long payload = voxels * type.bytes();
        long dataStart = end + 2L;
        long available = size - dataStart;
        if (available < payload) {
            throw new VolumeFormatException(file, "truncated: " + HeaderFields.dimsText(dims) + " " + type.label() + " voxels need "
                    + payload + " bytes after the header, the file holds " + available);
        }
        if (available > payload) {
            throw new VolumeFormatException(file, HeaderFields.bytes(available - payload) + " of trailing data after the "
                    + payload + " bytes of " + HeaderFields.dimsText(dims) + " " + type.label() + " voxels (wrong dims or data type?)");
        }
        VoxelPayload data = VoxelPayload.stored(file, dataStart, payload, ByteOrder.LITTLE_ENDIAN);
        return VoxelDecoder.decode(file.getFileName().toString(), dims, spacing, type, data);
    }

    /** Whether the bytes start like an AVS field file: {@code # AVS} (also {@code #AVS}). */
    static boolean hasMagic(byte[] b) {
        String start = new String(b, 0, Math.min(b.length, 8), StandardCharsets.ISO_8859_1);
        return start.startsWith(MAGIC) || start.startsWith("#AVS");
    }

    /** The index of the first of the two form feeds, or -1. */
    private static int headerEnd(byte[] b) {
        for (int i = 0; i + 1 < b.length; i++) {
            if (b[i] == 0x0C && b[i + 1] == 0x0C) {
                return i;
            }
        }
        return -1;
    }

    private static HeaderFields parse(Path file, String text) throws VolumeFormatException {
        HeaderFields h = new HeaderFields(file);
        String[] lines = text.split("\r?\n", -1);
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i];
            HeaderFields.requireTextLine(file, i + 1, line);
            int hash = line.indexOf('#');
            if (hash >= 0) {
                line = line.substring(0, hash);
            }
            line = line.trim();
            if (line.isEmpty()) {
                continue;
            }
            String lower = line.toLowerCase(Locale.ROOT);
            if (lower.startsWith("variable") || lower.startsWith("coord")) {
                throw new VolumeFormatException(file, "line " + (i + 1) + ": external data references (" + UserText.quote(line)
                        + ") are not supported; VolVis reads internal fields with the voxels after the two form feeds");
            }
            int eq = line.indexOf('=');
            if (eq <= 0) {
                throw new VolumeFormatException(file, "line " + (i + 1) + ": expected key=value, got " + UserText.quote(line));
            }
            h.put(line.substring(0, eq).trim(), unquote(line.substring(eq + 1).trim()), i + 1);
        }
        return h;
    }

    private static String unquote(String v) {
        return v.length() >= 2 && v.startsWith("\"") && v.endsWith("\"") ? v.substring(1, v.length() - 1) : v;
    }

    private static void expectInt(HeaderFields h, String key, int expected) throws VolumeFormatException {
        int v = h.parseInt(key, h.require(key, Integer.toString(expected)));
        if (v != expected) {
            throw h.error(key, "expected " + expected + ", got " + v);
        }
    }

    private static int dim(HeaderFields h, String key) throws VolumeFormatException {
        int d = h.parseInt(key, h.require(key, "a positive integer"));
        if (d <= 0) {
            throw h.error(key, "expected a positive integer, got " + d);
        }
        return d;
    }

    private static ElementType dataType(HeaderFields h) throws VolumeFormatException {
        String data = h.require("data", "byte or short").trim().toLowerCase(Locale.ROOT);
        return switch (data) {
            case "byte", "unsigned byte", "ubyte", "uchar", "unsigned char" -> ElementType.UINT8;
            case "short", "unsigned short", "ushort" -> ElementType.UINT16;
            default -> throw h.error("data", "expected byte or short, got " + UserText.quote(data));
        };
    }

    /** (max_ext - min_ext) / (dim - 1) per axis (1 where dim is 1); 1,1,1 without extents. */
    private static double[] spacing(HeaderFields h, int[] dims) throws VolumeFormatException {
        Optional<double[]> min = h.optionalDoubles("min_ext", 3);
        Optional<double[]> max = h.optionalDoubles("max_ext", 3);
        if (min.isEmpty() && max.isEmpty()) {
            return new double[] {1, 1, 1};
        }
        if (min.isEmpty() || max.isEmpty()) {
            String missing = min.isEmpty() ? "min_ext" : "max_ext";
            throw new VolumeFormatException(h.file(), "field '" + missing + "' is missing although '"
                    + (min.isEmpty() ? "max_ext" : "min_ext") + "' is given (both are needed for the spacing)");
        }
        double[] s = new double[3];
        for (int a = 0; a < 3; a++) {
            double lo = min.get()[a];
            double hi = max.get()[a];
            if (dims[a] > 1 && !(hi > lo)) {
                throw h.error("max_ext", "axis " + (a + 1) + ": expected max_ext > min_ext for " + dims[a]
                        + " samples, got " + UserText.number(hi) + (hi == lo ? " = " : " < ") + UserText.number(lo));
            }
            s[a] = dims[a] == 1 ? 1 : (hi - lo) / (dims[a] - 1);
        }
        h.checkSpacing("max_ext", s, "(max_ext - min_ext) / (dim - 1)");
        return s;
    }
}
