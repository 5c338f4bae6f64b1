package volvis.render;

/**
 * One worker's ray set-up: the ray of an image position, clipped to the box, its samples
 * t0 + k·step for k = 0, 1, … while k·step ≤ (t1 − t0) + 1e-6·step converted to voxel coordinates, and
 * the mode's {@link RayFunction} called on them. A ray that misses is the background. Holds scratch:
 * one per thread.
 */
final class RayTracer {
    private final Frame frame;
    private final Camera camera;
    private final RayFunction function;
    private final RayFunction primer;
    private final boolean planar;
    /** The slicer's plane where it is not the default view plane through the centre; else null. */
    private final SlicePlane slicePlane;
    private final double step;
    private final double invSx;
    private final double invSy;
    private final double invSz;
    private final double dirX;
    private final double dirY;
    private final double dirZ;
    private final double[] origin = new double[3];
    private final double[] span = new double[2];

    RayTracer(Frame frame) {
        this(frame, RayFunction.create(frame));
    }

    /** A tracer with a given ray function (tests compare two functions on the same rays). */
    RayTracer(Frame frame, RayFunction function) {
        this.frame = frame;
        this.camera = frame.camera;
        this.function = function;
        this.primer = function.primer();
        this.planar = function.samplesPlane();
        this.slicePlane = planar ? SlicePlane.of(frame.scene.slice()) : null;
        this.step = frame.step;
        this.invSx = 1 / frame.volume.spacing(0);
        this.invSy = 1 / frame.volume.spacing(1);
        this.invSz = 1 / frame.volume.spacing(2);
        this.dirX = -frame.wx;
        this.dirY = -frame.wy;
        this.dirZ = -frame.wz;
    }

    /** The colour of the ray through image position (x, y) in pixels (pixel centres at +0.5), written to rgb. */
    void trace(double x, double y, double[] rgb) {
        double[] p = origin;
        camera.worldFromImage(x, y, p);
        if (planar) {
            if ((slicePlane == null || slicePlane.meet(p, dirX, dirY, dirZ)) && camera.contains(p[0], p[1], p[2])) {
                function.trace(p[0] * invSx, p[1] * invSy, p[2] * invSz, 0, 0, 0, 1, rgb);
            } else {
                background(rgb);
            }
            return;
        }
        if (!camera.clip(p[0], p[1], p[2], span)) {
            background(rgb);
            return;
        }
        double t0 = span[0];
        int count = sampleCount(span[1] - t0, step);
        function.trace((p[0] + t0 * dirX) * invSx, (p[1] + t0 * dirY) * invSy, (p[2] + t0 * dirZ) * invSz,
                dirX * step * invSx, dirY * step * invSy, dirZ * step * invSz, count, rgb);
    }

    /**
     * Traces a ray in each of the eight direction octants (the result is discarded) before the frame's own rays.
     * Frames of one view all step the same way, so without this the JIT compiles the branches of the box
     * clipping and the brick walk for the other direction signs, for a run that starts outside the volume and
     * for the last brick along an axis as never taken, and the first drag frame that takes one throws the
     * compiled ray loop away (a frame of 40–200 ms in the middle of a drag). Each priming ray runs through the
     * centre from a little beyond the faces behind to a little beyond those ahead: a few thousand samples per
     * frame; with the function's {@link RayFunction#primer} too where it has one of its own.
     */
    void primeEveryDirection(double[] rgb) {
        if (planar) {
            return;
        }
        double slowest = 0.29; // the smallest step component below: it sets how many samples cross the box
        int n = (int) Math.ceil(Math.max(frame.volume.dimX(), Math.max(frame.volume.dimY(),
                frame.volume.dimZ())) / (2 * slowest)) + 2;
        double[] t = span;
        double cx = frame.volume.dimX() / 2.0;
        double cy = frame.volume.dimY() / 2.0;
        double cz = frame.volume.dimZ() / 2.0;
        for (int octant = 0; octant < 8; octant++) {
            double dx = (octant & 1) == 0 ? 0.37 : -0.37;
            double dy = (octant & 2) == 0 ? 0.41 : -0.41;
            double dz = (octant & 4) == 0 ? slowest : -slowest;
            Camera.intersectBox(cx, cy, cz, dx, dy, dz, 2 * cx, 2 * cy, 2 * cz, t);
            function.trace(cx - n * dx, cy - n * dy, cz - n * dz, dx, dy, dz, 2 * n + 1, rgb);
            if (primer != function) {
                primer.trace(cx - n * dx, cy - n * dy, cz - n * dz, dx, dy, dz, 2 * n + 1, rgb);
            }
        }
    }

    private void background(double[] rgb) {
        rgb[0] = frame.backgroundR;
        rgb[1] = frame.backgroundG;
        rgb[2] = frame.backgroundB;
    }

    /** The number of k ≥ 0 with k·step ≤ length + 1e-6·step (SCENE.md): floor(length/step) + 1 up to rounding. */
    static int sampleCount(double length, double step) {
        double limit = length + 1e-6 * step;
        long n = (long) Math.floor(limit / step) + 1;
        // no test for n > 1 here: length ≥ 0 (clip gives t0 ≤ t1), so limit > 0 and n = 1 always stays; such a
        // test is decided one way for every ray of an axis-aligned view, and the JIT compiled its other way
        // (a ray shorter than a step) as never taken: the first oblique frame threw the ray loop away
        while ((n - 1) * step > limit) {
            n--;
        }
        while (n * step <= limit) {
            n++;
        }
        if (n > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("step " + step + " gives more than 2^31 samples along one ray");
        }
        return (int) n;
    }
}
