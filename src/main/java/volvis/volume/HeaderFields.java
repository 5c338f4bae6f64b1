package volvis.volume;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * The key/value fields of a text header (AVS, MetaImage, NRRD), with typed getters whose errors name
 * the file, the field, its line and what was expected. Keys are matched case-insensitively.
 */
final class HeaderFields {
    private record Entry(String key, String value, int line) {
    }

    private final Path file;
    private final Map<String, Entry> entries = new LinkedHashMap<>();

    HeaderFields(Path file) {
        this.file = file;
    }

    Path file() {
        return file;
    }

    /** Adds a field; a repeated key is an error (two different values would be ambiguous). */
    void put(String key, String value, int line) throws VolumeFormatException {
        Entry old = entries.putIfAbsent(norm(key), new Entry(key, value, line));
        if (old != null) {
            throw new VolumeFormatException(file, "field " + UserText.quote(key) + " appears twice (lines " + old.line + " and " + line + ")");
        }
    }

    boolean has(String key) {
        return entries.containsKey(norm(key));
    }

    Optional<String> optional(String key) {
        Entry e = entries.get(norm(key));
        return e == null ? Optional.empty() : Optional.of(e.value);
    }

    String require(String key, String expected) throws VolumeFormatException {
        Entry e = entries.get(norm(key));
        if (e == null) {
            throw new VolumeFormatException(file, "missing field '" + key + "' (expected " + expected + ")");
        }
        return e.value;
    }

    int requireInt(String key) throws VolumeFormatException {
        return parseInt(key, require(key, "an integer"));
    }

    /** Exactly {@code count} positive integers, e.g. dimensions. */
    int[] requirePositiveInts(String key, int count) throws VolumeFormatException {
        String[] parts = tokens(require(key, count + " positive integers"));
        String expected = "expected " + count + " positive integers";
        if (parts.length != count) {
            throw error(key, expected + ", got " + parts.length + " values");
        }
        int[] out = new int[count];
        for (int i = 0; i < count; i++) {
            out[i] = parseInt(key, parts[i]);
            if (out[i] <= 0) {
                throw error(key, expected + ", got " + out[i]);
            }
        }
        return out;
    }

    /** Exactly {@code count} finite numbers, or empty when the field is absent. */
    Optional<double[]> optionalDoubles(String key, int count) throws VolumeFormatException {
        Optional<String> v = optional(key);
        if (v.isEmpty()) {
            return Optional.empty();
        }
        String[] parts = tokens(v.get());
        if (parts.length != count) {
            throw error(key, "expected " + count + " numbers, got " + parts.length + " values");
        }
        double[] out = new double[count];
        for (int i = 0; i < count; i++) {
            out[i] = parseDouble(key, parts[i]);
        }
        return Optional.of(out);
    }

    int parseInt(String key, String text) throws VolumeFormatException {
        try {
            return Integer.parseInt(text.trim());
        } catch (NumberFormatException e) {
            throw error(key, "expected an integer, got " + UserText.quote(text.trim()));
        }
    }

    long parseLong(String key, String text) throws VolumeFormatException {
        try {
            return Long.parseLong(text.trim());
        } catch (NumberFormatException e) {
            throw error(key, "expected an integer from " + Long.MIN_VALUE + " to " + Long.MAX_VALUE + ", got "
                    + UserText.quote(text.trim()));
        }
    }

    /** The whole number under {@code key}, or {@code fallback} when the header has no such key. */
    long optionalLong(String key, long fallback) throws VolumeFormatException {
        return has(key) ? parseLong(key, require(key, "")) : fallback;
    }

    /**
     * The data file {@code name} beside the header {@code file}, which must exist; the error names the
     * header key it came from.
     */
    Path dataFileBeside(String key, String name, Path file) throws VolumeFormatException {
        Path parent = file.toAbsolutePath().getParent();
        Path data = parent == null ? Path.of(name) : parent.resolve(name);
        if (!Files.isRegularFile(data)) {
            Path folder = data.toAbsolutePath().getParent();
            throw error(key, "data file " + UserText.quote(name) + (Files.exists(data) ? " is not a regular file"
                    : " not found") + (folder == null ? "" : " (looked in " + folder + ")"));
        }
        return data;
    }

    /** A plain finite decimal number (no hex floats, no NaN or Infinity: see {@link UserText#parseDecimal}). */
    double parseDouble(String key, String text) throws VolumeFormatException {
        double d = UserText.parseDecimal(text);
        if (Double.isNaN(d)) {
            throw error(key, "expected a finite decimal number, got " + UserText.quote(text.trim()));
        }
        return d;
    }

    /** Refuses a voxel size outside the range every volume must keep ({@link Volume#spacingProblem}). */
    void checkSpacing(String key, double[] spacing, String derivation) throws VolumeFormatException {
        for (int axis = 0; axis < spacing.length; axis++) {
            String problem = Volume.spacingProblem(spacing[axis]);
            if (problem != null) {
                throw error(key, "axis " + (axis + 1) + " spacing" + (derivation.isEmpty() ? "" : " from " + derivation)
                        + ": " + problem);
            }
        }
    }

    /** True/False (MetaImage style; also 1/0 and yes/no). */
    boolean optionalBoolean(String key, boolean fallback) throws VolumeFormatException {
        Optional<String> v = optional(key);
        if (v.isEmpty()) {
            return fallback;
        }
        return switch (v.get().trim().toLowerCase(Locale.ROOT)) {
            case "true", "1", "yes" -> true;
            case "false", "0", "no" -> false;
            default -> throw error(key, "expected True or False, got " + UserText.quote(v.get().trim()));
        };
    }

    /** An error about one field, naming its line. */
    VolumeFormatException error(String key, String problem) {
        Entry e = entries.get(norm(key));
        String where = e == null ? "field '" + key + "'" : "field " + UserText.quote(e.key) + " (line " + e.line + ")";
        return new VolumeFormatException(file, where + ": " + problem);
    }

    static String[] tokens(String value) {
        String t = value.trim();
        return t.isEmpty() ? new String[0] : t.split("\\s+");
    }

    private static String norm(String key) {
        return key.trim().toLowerCase(Locale.ROOT);
    }

    /** The voxel count of {@code dims}, refusing counts beyond what a Java array holds (before any allocation). */
    static long voxelCount(Path file, int[] dims) throws VolumeFormatException {
        long limit = Integer.MAX_VALUE - 8;
        long n = (long) dims[0] * dims[1]; // below 2^62: no overflow
        if (n > limit || n * dims[2] > limit) {
            throw new VolumeFormatException(file, "dims " + dimsText(dims) + " give "
                    + java.math.BigInteger.valueOf(n).multiply(java.math.BigInteger.valueOf(dims[2]))
                    + " voxels, more than the largest supported volume (" + limit + " voxels)");
        }
        return n * dims[2];
    }

    /** The longest line a text header may have; header lines are short, so a longer one is binary data. */
    static final int MAX_LINE_CHARS = 4096;

    /**
     * Refuses a header line that cannot be text: control characters other than tab and carriage return, or
     * more than {@link #MAX_LINE_CHARS} characters (a binary file, or data where the header should end).
     */
    static void requireTextLine(Path file, int lineNo, String line) throws VolumeFormatException {
        if (line.length() > MAX_LINE_CHARS) {
            throw new VolumeFormatException(file, "line " + lineNo + " has " + line.length() + " characters, more than a"
                    + " text header line may have (" + MAX_LINE_CHARS + "): binary data in the header?");
        }
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) {
                throw new VolumeFormatException(file, "line " + lineNo + " holds the control character "
                        + String.format("0x%02X", (int) c) + " at column " + (i + 1) + ": binary data in a text header");
            }
        }
    }

    /** "1 byte", "2 bytes". */
    static String bytes(long n) {
        return n + (n == 1 ? " byte" : " bytes");
    }

    static String dimsText(int[] dims) {
        return dims[0] + "x" + dims[1] + "x" + dims[2];
    }

    /** The first {@code max} bytes of a file (fewer if it is shorter). */
    static byte[] readPrefix(Path file, int max) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return in.readNBytes(max);
        }
    }
}
