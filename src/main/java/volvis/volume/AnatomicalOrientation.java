package volvis.volume;

import java.util.EnumSet;
import java.util.Locale;
import java.util.Objects;

/**
 * Where the patient's body lies along the data's axes, as a file states it: for each of x, y, z, the anatomical
 * direction its positive axis points to (NRRD {@code space: left-posterior-superior} reads +x → left, +y →
 * posterior, +z → superior). A volume whose file says nothing has none (null).
 */
public record AnatomicalOrientation(Direction x, Direction y, Direction z) {
    /** An anatomical direction, with the name of the view of a patient seen from that side. */
    public enum Direction {
        LEFT('L'), RIGHT('R'), ANTERIOR('A'), POSTERIOR('P'), SUPERIOR('S'), INFERIOR('I');

        private final char letter;

        Direction(char letter) {
            this.letter = letter;
        }

        public Direction opposite() {
            return switch (this) {
                case LEFT -> RIGHT;
                case RIGHT -> LEFT;
                case ANTERIOR -> POSTERIOR;
                case POSTERIOR -> ANTERIOR;
                case SUPERIOR -> INFERIOR;
                case INFERIOR -> SUPERIOR;
            };
        }

        /** "left", "anterior", … */
        public String word() {
            return name().toLowerCase(Locale.ROOT);
        }

        static Direction ofLetter(char c) {
            for (Direction d : values()) {
                if (d.letter == Character.toUpperCase(c)) {
                    return d;
                }
            }
            return null;
        }

        private int bodyAxis() {
            return ordinal() / 2;
        }
    }

    public AnatomicalOrientation {
        Objects.requireNonNull(x, "x");
        Objects.requireNonNull(y, "y");
        Objects.requireNonNull(z, "z");
        EnumSet<Direction> axes = EnumSet.of(x, y, z);
        if (axes.size() < 3 || x.bodyAxis() == y.bodyAxis() || y.bodyAxis() == z.bodyAxis()
                || x.bodyAxis() == z.bodyAxis()) {
            throw new IllegalArgumentException("the three axes must point along three different body axes, got "
                    + x + ", " + y + ", " + z);
        }
    }

    /** The direction the positive data axis {@code axis} (0 x, 1 y, 2 z) points to. */
    public Direction along(int axis) {
        return switch (axis) {
            case 0 -> x;
            case 1 -> y;
            case 2 -> z;
            default -> throw new IllegalArgumentException("axis must be 0, 1 or 2, got " + axis);
        };
    }

    /** These directions with the data axes permuted and flipped: data axis i lies along space axis {@code of[i]}, sign {@code sign[i]}. */
    AnatomicalOrientation permuted(int[] of, boolean[] negative) {
        Direction[] d = new Direction[3];
        for (int i = 0; i < 3; i++) {
            Direction space = along(of[i]);
            d[i] = negative[i] ? space.opposite() : space;
        }
        return new AnatomicalOrientation(d[0], d[1], d[2]);
    }

    /**
     * The orientation named by a NRRD {@code space} field ("left-posterior-superior" or "LPS", "RAS", "LAS", …,
     * with an optional "-time"); null for a space with no anatomy in it ("scanner-xyz", "3D-right-handed", …).
     */
    public static AnatomicalOrientation fromNrrdSpace(String space) {
        String s = space.trim().toLowerCase(Locale.ROOT).replace("-time", "");
        String letters;
        if (s.length() == 3 && s.chars().allMatch(Character::isLetter)) {
            letters = s;
        } else {
            String[] words = s.split("-");
            if (words.length != 3) {
                return null;
            }
            StringBuilder b = new StringBuilder();
            for (String w : words) {
                Direction d = Direction.ofLetter(w.isEmpty() ? '?' : w.charAt(0));
                if (d == null || !d.word().equals(w)) {
                    return null;
                }
                b.append(w.charAt(0));
            }
            letters = b.toString();
        }
        return ofLetters(letters, false);
    }

    /**
     * The orientation of a MetaImage {@code AnatomicalOrientation} code such as "RAI". MetaImage (ITK) names for each
     * axis the side it starts from, so "RAI" is +x → left, +y → posterior, +z → superior (DICOM's LPS); null when the
     * code is not three letters of three different body axes (e.g. "???").
     */
    public static AnatomicalOrientation fromMetaImage(String code) {
        return ofLetters(code.trim(), true);
    }

    private static AnatomicalOrientation ofLetters(String letters, boolean fromSide) {
        if (letters.length() != 3) {
            return null;
        }
        Direction[] d = new Direction[3];
        for (int i = 0; i < 3; i++) {
            d[i] = Direction.ofLetter(letters.charAt(i));
            if (d[i] == null) {
                return null;
            }
            if (fromSide) {
                d[i] = d[i].opposite();
            }
        }
        try {
            return new AnatomicalOrientation(d[0], d[1], d[2]);
        } catch (IllegalArgumentException e) {
            return null;
        }
    }
}
