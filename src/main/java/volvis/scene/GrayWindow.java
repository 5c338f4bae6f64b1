package volvis.scene;

/**
 * The gray mapping's window (SCENE.md {@code window}): grey = clamp((value − (level − width/2)) / width, 0, 1).
 * Named so as not to clash with {@code java.awt.Window} in the GUI.
 */
public record GrayWindow(double level, double width) {

    public GrayWindow {
        if (!Double.isFinite(level)) {
            throw new IllegalArgumentException("window level must be a finite number, got " + level);
        }
        if (!(width > 0) || !Double.isFinite(width)) {
            throw new IllegalArgumentException("window width must be finite and > 0, got " + width);
        }
    }

    /**
     * SCENE.md's default over a volume whose largest value is {@code max}: level max/2, width max, which gives
     * value / max; for max 0 (every value 0, grey 0 either way) level 1/2, width 1.
     */
    public static GrayWindow defaultFor(double max) {
        return max > 0 ? new GrayWindow(max / 2, max) : new GrayWindow(0.5, 1);
    }

    /** The value mapped to grey 0: level − width/2. */
    public double low() {
        return level - width / 2;
    }

    /** The value mapped to grey 1: level + width/2. */
    public double high() {
        return level + width / 2;
    }
}
