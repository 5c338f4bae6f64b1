package volvis.volume;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Locale;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * NRRD volumes: {@code .nrrd} with the data after the header's blank line, or a header ({@code .nhdr})
 * naming a {@code data file}. Magic {@code NRRD000X}; fields {@code type}, {@code dimension} (3),
 * {@code sizes}, {@code endian}, {@code encoding} (raw, gzip), {@code spacings} or
 * {@code space directions} (spacing = vector length), {@code byte skip} (-1: data at the end; after
 * inflating for gzip), {@code line skip}. Comments ({@code #}) and {@code key:=value} pairs are skipped;
 * other fields (content, kinds, space origin, ...) do not change the voxels and are ignored.
 */
final class NrrdReader {
    static final String MAGIC = "NRRD000";
    private static final int MAX_HEADER_BYTES = 1 << 20;
    private static final Pattern VECTOR = Pattern.compile("\\(([^)]*)\\)|none");

    private NrrdReader() {
    }

    private record Header(HeaderFields fields, long attachedDataStart) {
    }

    static Volume read(Path file) throws IOException {
        Header header = parse(file);
        HeaderFields h = header.fields();
        ElementType type = type(h);
        int dimension = h.requireInt("dimension");
        if (dimension != 3) {
            throw h.error("dimension", "expected 3 (VolVis reads 3-D scalar volumes), got " + dimension);
        }
        int[] dims = h.requirePositiveInts("sizes", 3);
        String encoding = h.require("encoding", "raw or gzip").trim().toLowerCase(Locale.ROOT);
        boolean gzip = switch (encoding) {
            case "raw" -> false;
            case "gzip", "gz" -> true;
            default -> throw h.error("encoding", "unsupported " + UserText.quote(encoding) + "; expected raw or gzip");
        };
        ByteOrder order = endian(h, type);
        double[] spacing = spacing(h);
        long byteSkip = h.optionalLong("byte skip", 0);
        if (byteSkip < -1 || (byteSkip == -1 && gzip)) {
            throw h.error("byte skip", "expected a byte count >= 0" + (gzip ? "" : " or -1 (data at the end)")
                    + ", got " + byteSkip + (gzip && byteSkip == -1 ? " (-1 needs encoding raw)" : ""));
        }
        long lineSkip = h.optionalLong("line skip", 0);
        if (lineSkip < 0) {
            throw h.error("line skip", "expected a line count >= 0, got " + lineSkip);
        }

        Path dataFile = dataFile(h, file, header.attachedDataStart());
        long base = dataFile.equals(file) ? header.attachedDataStart() : 0;
        base = skipLines(dataFile, base, lineSkip, h);
        long dataSize = Files.size(dataFile);
        long payload = HeaderFields.voxelCount(file, dims) * type.bytes();
        String shape = HeaderFields.dimsText(dims) + " " + type.label();
        String dataName = dataFile.getFileName().toString();
        VoxelPayload data;
        if (gzip) {
            data = VoxelPayload.deflated(dataFile, base, dataSize, byteSkip, payload, order, shape + " voxels");
        } else {
            long available = dataSize - base - Math.max(byteSkip, 0);
            if (available < payload) {
                throw new VolumeFormatException(file, "truncated: " + shape + " needs " + payload + " bytes, " + dataName
                        + " holds " + Math.max(available, 0) + (base + Math.max(byteSkip, 0) > 0 ? " after the header" : ""));
            }
            if (byteSkip != -1 && available > payload) {
                throw new VolumeFormatException(file, dataName + " holds " + HeaderFields.bytes(available - payload) + " more than the "
                        + payload + " that " + shape + " needs (wrong sizes or type? 'byte skip: -1' reads the data from"
                        + " the end)");
            }
            long offset = byteSkip == -1 ? dataSize - payload : base + byteSkip;
            data = VoxelPayload.stored(dataFile, offset, payload, order);
        }
        return VoxelDecoder.decode(file.getFileName().toString(), dims, spacing, type, data)
                .withOrientation(orientation(h));
    }

    /**
     * The patient orientation of an anatomical {@code space}, with the data axes as {@code space directions} lay
     * them (each vector's largest component names its space axis and sign); null without one, or when the
     * directions are not near a permutation of the space axes.
     */
    private static AnatomicalOrientation orientation(HeaderFields h) throws VolumeFormatException {
        if (!h.has("space")) {
            return null;
        }
        AnatomicalOrientation space = AnatomicalOrientation.fromNrrdSpace(h.require("space", ""));
        if (space == null || !h.has("space directions")) {
            return space;
        }
        int[] of = new int[3];
        boolean[] negative = new boolean[3];
        boolean[] used = new boolean[3];
        Matcher m = VECTOR.matcher(h.require("space directions", ""));
        for (int axis = 0; axis < 3 && m.find(); axis++) {
            if (m.group(1) == null) {
                return null;
            }
            String[] c = m.group(1).split(",");
            if (c.length != 3) {
                return null;
            }
            int largest = 0;
            for (int i = 1; i < 3; i++) {
                if (Math.abs(h.parseDouble("space directions", c[i]))
                        > Math.abs(h.parseDouble("space directions", c[largest]))) {
                    largest = i;
                }
            }
            if (used[largest]) {
                return null;
            }
            used[largest] = true;
            of[axis] = largest;
            negative[axis] = h.parseDouble("space directions", c[largest]) < 0;
        }
        return space.permuted(of, negative);
    }

    private static Header parse(Path file) throws IOException {
        byte[] b = HeaderFields.readPrefix(file, MAX_HEADER_BYTES);
        String magic = new String(b, 0, Math.min(8, b.length), StandardCharsets.ISO_8859_1);
        if (!magic.startsWith(MAGIC) || magic.length() < 8 || magic.charAt(7) < '1' || magic.charAt(7) > '5') {
            throw new VolumeFormatException(file, "not a NRRD file: expected the magic 'NRRD0001'..'NRRD0005' at the start");
        }
        HeaderFields h = new HeaderFields(file);
        int start = 0;
        int lineNo = 0;
        while (start < b.length) {
            int nl = start;
            while (nl < b.length && b[nl] != '\n') {
                nl++;
            }
            lineNo++;
            String line = new String(b, start, nl - start, StandardCharsets.ISO_8859_1);
            line = line.endsWith("\r") ? line.substring(0, line.length() - 1) : line;
            start = nl + 1;
            if (!line.isBlank()) {
                HeaderFields.requireTextLine(file, lineNo, line);
            }
            if (lineNo == 1 || line.startsWith("#")) {
                continue;
            }
            if (line.isBlank()) {
                return new Header(h, Math.min(start, b.length));
            }
            int pair = line.indexOf(":=");
            int field = line.indexOf(": ");
            if (pair >= 0 && (field < 0 || pair < field)) {
                continue; // key:=value pairs carry no layout information
            }
            if (field <= 0) {
                throw new VolumeFormatException(file, "line " + lineNo + ": expected 'field: description', got " + UserText.quote(line));
            }
            String key = line.substring(0, field).trim().toLowerCase(Locale.ROOT);
            h.put(key.equals("datafile") ? "data file" : key, line.substring(field + 2).trim(), lineNo);
        }
        if (b.length == MAX_HEADER_BYTES) {
            throw new VolumeFormatException(file, "no blank line ending the header within the first " + MAX_HEADER_BYTES + " bytes");
        }
        return new Header(h, -1); // header only: needs a data file
    }

    private static ElementType type(HeaderFields h) throws VolumeFormatException {
        String t = h.require("type", "uchar, ushort, short or float").trim().toLowerCase(Locale.ROOT).replaceAll("\\s+", " ");
        return switch (t) {
            case "uchar", "unsigned char", "uint8", "uint8_t" -> ElementType.UINT8;
            case "signed char", "int8", "int8_t" -> ElementType.INT8;
            case "ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t" -> ElementType.UINT16;
            case "short", "short int", "signed short", "signed short int", "int16", "int16_t" -> ElementType.INT16;
            case "uint", "unsigned int", "uint32", "uint32_t" -> ElementType.UINT32;
            case "int", "signed int", "int32", "int32_t" -> ElementType.INT32;
            case "float" -> ElementType.FLOAT32;
            case "double" -> ElementType.FLOAT64;
            default -> throw h.error("type", "unsupported " + UserText.quote(t) + "; expected uchar, char, ushort, short, uint, int,"
                    + " float or double");
        };
    }

    private static ByteOrder endian(HeaderFields h, ElementType type) throws VolumeFormatException {
        Optional<String> e = h.optional("endian");
        if (e.isEmpty()) {
            if (type.bytes() > 1) {
                throw new VolumeFormatException(h.file(), "missing field 'endian' (expected little or big for "
                        + type.label() + " data)");
            }
            return ByteOrder.LITTLE_ENDIAN;
        }
        return switch (e.get().trim().toLowerCase(Locale.ROOT)) {
            case "little" -> ByteOrder.LITTLE_ENDIAN;
            case "big" -> ByteOrder.BIG_ENDIAN;
            default -> throw h.error("endian", "expected little or big, got " + UserText.quote(e.get().trim()));
        };
    }

    /** From space directions (vector lengths) when given, else from spacings, else 1, 1, 1. */
    private static double[] spacing(HeaderFields h) throws VolumeFormatException {
        double[] s = {1, 1, 1};
        if (h.has("space directions")) {
            Matcher m = VECTOR.matcher(h.require("space directions", ""));
            int axis = 0;
            while (m.find()) {
                if (axis == 3) {
                    throw h.error("space directions", "expected 3 vectors, got more");
                }
                if (m.group(1) != null) {
                    double sum = 0;
                    for (String c : m.group(1).split(",")) {
                        double v = h.parseDouble("space directions", c);
                        sum += v * v;
                    }
                    if (!(sum > 0)) {
                        throw h.error("space directions", "vector " + (axis + 1) + " has length 0; expected a non-zero vector");
                    }
                    s[axis] = Math.sqrt(sum);
                }
                axis++;
            }
            if (axis != 3) {
                throw h.error("space directions", "expected 3 vectors like (1,0,0), got " + axis);
            }
            h.checkSpacing("space directions", s, "the vector's length");
            return s;
        }
        Optional<String> sp = h.optional("spacings");
        if (sp.isPresent()) {
            String[] parts = HeaderFields.tokens(sp.get());
            if (parts.length != 3) {
                throw h.error("spacings", "expected 3 numbers, got " + parts.length + " values");
            }
            for (int a = 0; a < 3; a++) {
                if (!parts[a].equalsIgnoreCase("nan")) {
                    s[a] = Math.abs(h.parseDouble("spacings", parts[a]));
                    if (!(s[a] > 0)) {
                        throw h.error("spacings", "expected positive numbers, got " + parts[a]);
                    }
                }
            }
            h.checkSpacing("spacings", s, "");
        }
        return s;
    }

    private static Path dataFile(HeaderFields h, Path file, long attachedStart) throws VolumeFormatException {
        Optional<String> v = h.optional("data file");
        if (v.isEmpty()) {
            if (attachedStart < 0 || file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".nhdr")) {
                throw new VolumeFormatException(file, "missing field 'data file' (a detached header needs one; an attached"
                        + " .nrrd has its data after a blank line)");
            }
            return file;
        }
        String name = v.get().trim();
        if (name.isEmpty() || name.startsWith("LIST") || name.contains("%") || HeaderFields.tokens(name).length > 1) {
            throw h.error("data file", UserText.quote(name) + ": data split over several files is not supported; expected one file name");
        }
        return h.dataFileBeside("data file", name, file);
    }

    /** The offset after {@code lines} more newlines from {@code from} (line skip). */
    private static long skipLines(Path dataFile, long from, long lines, HeaderFields h) throws IOException {
        if (lines == 0) {
            return from;
        }
        try (FileChannel ch = FileChannel.open(dataFile, StandardOpenOption.READ)) {
            ch.position(from);
            InputStream in = new java.io.BufferedInputStream(Channels.newInputStream(ch), 1 << 16);
            long pos = from;
            long seen = 0;
            int c;
            while (seen < lines && (c = in.read()) >= 0) {
                pos++;
                if (c == '\n') {
                    seen++;
                }
            }
            if (seen < lines) {
                throw h.error("line skip", "the data file has only " + seen + " lines to skip, expected " + lines);
            }
            return pos;
        }
    }
}
