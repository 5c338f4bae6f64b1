package volvis.scene;

import java.util.Objects;

/**
 * The slicer's plane (SCENE.md {@code slice}): with axis view, the plane through the volume's centre
 * normal to W shifted along W by {@code position}; with x, y or z, the plane where that physical
 * coordinate equals {@code position}.
 */
public record Slice(SliceAxis axis, double position) {
    /** SCENE.md's default: the view plane through the centre. */
    public static final Slice DEFAULT = new Slice(SliceAxis.VIEW, 0);

    public Slice {
        Objects.requireNonNull(axis, "axis");
        if (!Double.isFinite(position)) {
            throw new IllegalArgumentException("slice position must be a finite number, got " + position);
        }
        position += 0.0; // -0.0 and 0.0 are the same plane; keep equals and the default test simple
    }

    public boolean isDefault() {
        return equals(DEFAULT);
    }
}
