package volvis.render;

import volvis.scene.Slice;
import volvis.scene.SliceAxis;

/**
 * Where a pixel's ray meets the slicer's plane (SCENE.md {@code slice}), for every slice but the default
 * view plane through the centre (whose point is the ray's own P, found without this class). Axis x, y or z:
 * the plane where that physical coordinate is {@code position}, met per ray from its origin and direction, so
 * it holds for any ray; a ray parallel to it misses. Axis view: the view plane shifted along W by
 * {@code position}, P + position·W (an orthographic ray's P lies on the centre plane). Immutable.
 */
final class SlicePlane {
    /** The volume axis the plane is normal to, or -1 for the view plane. */
    private final int axis;
    private final double position;

    private SlicePlane(int axis, double position) {
        this.axis = axis;
        this.position = position;
    }

    /** The plane of {@code slice}, or null for the default (the point is P itself). */
    static SlicePlane of(Slice slice) {
        if (slice.isDefault()) {
            return null;
        }
        return new SlicePlane(slice.axis() == SliceAxis.VIEW ? -1 : slice.axis().index(), slice.position());
    }

    /**
     * Moves the ray origin p (world coordinates) along the direction d to the plane; false where the ray is
     * parallel to it (p is then left as it was).
     */
    boolean meet(double[] p, double dx, double dy, double dz) {
        if (axis < 0) {
            // W = -d
            p[0] -= position * dx;
            p[1] -= position * dy;
            p[2] -= position * dz;
            return true;
        }
        double along = axis == 0 ? dx : axis == 1 ? dy : dz;
        if (along == 0) {
            return false;
        }
        double t = (position - p[axis]) / along;
        p[0] += t * dx;
        p[1] += t * dy;
        p[2] += t * dz;
        p[axis] = position; // exactly on the plane, so a plane on a face of the box stays inside it
        return true;
    }
}
