package volvis.scene;

import volvis.volume.UserText;

/** The plane the slicer shows (the scene's {@code slice.axis}): the view plane or one normal to a volume axis. */
public enum SliceAxis {
    VIEW("view", -1),
    X("x", 0),
    Y("y", 1),
    Z("z", 2);

    private final String key;
    private final int index;

    SliceAxis(String key, int index) {
        this.key = key;
        this.index = index;
    }

    public String key() {
        return key;
    }

    /** The volume axis the plane is normal to (0, 1, 2 for x, y, z), or -1 for the view plane. */
    public int index() {
        return index;
    }

    public static SliceAxis fromKey(String key) {
        for (SliceAxis a : values()) {
            if (a.key.equals(key)) {
                return a;
            }
        }
        throw new IllegalArgumentException("unknown slice axis " + UserText.quote(key) + " (expected view, x, y or z)");
    }

    @Override
    public String toString() {
        return key;
    }
}
