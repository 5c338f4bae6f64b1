package volvis.volume;

/** The reconstruction filters a volume can be sampled with (the scene's {@code interpolation} key). */
public enum Filter {
    NEAREST("nearest", 0),
    TRILINEAR("trilinear", 1),
    TRICUBIC("tricubic", 2),
    BSPLINE("bspline", 2);

    private final String key;
    private final int support;

    Filter(String key, int support) {
        this.key = key;
        this.support = support;
    }

    /** The name used in scene files and the GUI. */
    public String key() {
        return key;
    }

    /** How many voxels beyond the cell containing a point the filter reads on each side (for brick borders). */
    public int support() {
        return support;
    }

    public static Filter fromKey(String key) {
        for (Filter f : values()) {
            if (f.key.equals(key)) {
                return f;
            }
        }
        throw new IllegalArgumentException("unknown interpolation " + UserText.quote(key)
                + " (expected nearest, trilinear, tricubic or bspline)");
    }
}
