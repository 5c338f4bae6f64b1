package volvis.fuzz;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * A text volume header as an editable list of lines: {@code key SEP value} fields and raw lines. Written
 * as ISO-8859-1, so a raw line may hold any byte value.
 */
final class TextHeader {
    private record Line(String key, String text) {
        boolean isField() {
            return key != null;
        }
    }

    private final String separator;
    private final List<Line> lines = new ArrayList<>();

    /** {@code separator} joins key and value: {@code =} (AVS), {@code  = } (MetaImage), {@code : } (NRRD). */
    TextHeader(String separator) {
        this.separator = separator;
    }

    TextHeader raw(String text) {
        lines.add(new Line(null, text));
        return this;
    }

    TextHeader field(String key, String value) {
        lines.add(new Line(key, key + separator + value));
        return this;
    }

    List<String> keys() {
        return lines.stream().filter(Line::isField).map(Line::key).toList();
    }

    /** The value of a field, or null. */
    String value(String key) {
        int i = indexOf(key);
        return i < 0 ? null : lines.get(i).text().substring(key.length() + separator.length());
    }

    /** Replaces the first line (the magic of NRRD, the comment line of AVS). */
    void replaceFirstLine(String text) {
        lines.set(0, new Line(null, text));
    }

    boolean has(String key) {
        return indexOf(key) >= 0;
    }

    /** Sets a field's value; a missing field is added before the last field (MetaImage keeps ElementDataFile last). */
    void set(String key, String value) {
        int i = indexOf(key);
        if (i >= 0) {
            lines.set(i, new Line(key, key + separator + value));
        } else {
            lines.add(Math.max(lastFieldIndex(), 0), new Line(key, key + separator + value));
        }
    }

    void remove(String key) {
        int i = indexOf(key);
        if (i >= 0) {
            lines.remove(i);
        }
    }

    /** Repeats a field right after itself, with {@code value}. */
    void duplicate(String key, String value) {
        int i = indexOf(key);
        lines.add(i + 1, new Line(key, key + separator + value));
    }

    /** Inserts a raw line at a random position after the first (magic) line. */
    void insertRaw(Random r, String text) {
        int at = lines.isEmpty() ? 0 : 1 + r.nextInt(lines.size());
        lines.add(Math.min(at, lines.size()), new Line(null, text));
    }

    /** Appends a field after every other line (after MetaImage's ElementDataFile, for instance). */
    void append(String key, String value) {
        lines.add(new Line(key, key + separator + value));
    }

    byte[] bytes() {
        StringBuilder s = new StringBuilder();
        for (Line l : lines) {
            s.append(l.text()).append('\n');
        }
        return s.toString().getBytes(StandardCharsets.ISO_8859_1);
    }

    private int indexOf(String key) {
        for (int i = 0; i < lines.size(); i++) {
            if (key.equals(lines.get(i).key())) {
                return i;
            }
        }
        return -1;
    }

    private int lastFieldIndex() {
        for (int i = lines.size() - 1; i >= 0; i--) {
            if (lines.get(i).isField()) {
                return i;
            }
        }
        return -1;
    }
}
