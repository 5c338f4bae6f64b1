package volvis.volume;

import java.util.stream.IntStream;

/**
 * The gradient field of a volume: central differences of voxel values in physical units,
 * (f(i+1) - f(i-1)) / (2h), one-sided (f1 - f0) / h at the borders, and 0 along an axis with one voxel.
 *
 * <p>Stored as one interleaved float array (x, y, z per voxel: 12 bytes a voxel, against the
 * skeleton's one object per voxel), computed in parallel over slices. Obtain it through
 * {@link Volume#gradients()}, which computes it once on first use.
 */
public final class GradientVolume {
    private final int dimX;
    private final int dimY;
    private final int dimZ;
    private final float[] components;
    private final float maxMagnitude;

    private GradientVolume(int dimX, int dimY, int dimZ, float[] components, float maxMagnitude) {
        this.dimX = dimX;
        this.dimY = dimY;
        this.dimZ = dimZ;
        this.components = components;
        this.maxMagnitude = maxMagnitude;
    }

    /** Computes the gradients of {@code v} (prefer {@link Volume#gradients()}, which caches them). */
    public static GradientVolume compute(Volume v) {
        int nx = v.dimX();
        int ny = v.dimY();
        int nz = v.dimZ();
        double sx = v.spacing(0);
        double sy = v.spacing(1);
        double sz = v.spacing(2);
        float[] g = new float[3 * v.voxelCount()];
        double[] sliceMax = new double[nz];
        IntStream.range(0, nz).parallel().forEach(z -> {
            double localMax = 0;
            for (int y = 0; y < ny; y++) {
                for (int x = 0; x < nx; x++) {
                    double gx = difference(v, x, y, z, 0, nx, sx);
                    double gy = difference(v, x, y, z, 1, ny, sy);
                    double gz = difference(v, x, y, z, 2, nz, sz);
                    int o = 3 * v.index(x, y, z);
                    g[o] = (float) gx;
                    g[o + 1] = (float) gy;
                    g[o + 2] = (float) gz;
                    localMax = Math.max(localMax, Math.sqrt(gx * gx + gy * gy + gz * gz));
                }
            }
            sliceMax[z] = localMax;
        });
        double max = 0;
        for (double m : sliceMax) {
            max = Math.max(max, m);
        }
        return new GradientVolume(nx, ny, nz, g, (float) max);
    }

    private static double difference(Volume v, int x, int y, int z, int axis, int n, double h) {
        if (n < 2) {
            return 0;
        }
        int c = axis == 0 ? x : axis == 1 ? y : z;
        int lo = Math.max(c - 1, 0);
        int hi = Math.min(c + 1, n - 1);
        int fLo = axis == 0 ? v.value(lo, y, z) : axis == 1 ? v.value(x, lo, z) : v.value(x, y, lo);
        int fHi = axis == 0 ? v.value(hi, y, z) : axis == 1 ? v.value(x, hi, z) : v.value(x, y, hi);
        return (fHi - fLo) / ((hi - lo) * h);
    }

    public int dimX() {
        return dimX;
    }

    public int dimY() {
        return dimY;
    }

    public int dimZ() {
        return dimZ;
    }

    /** The gradient at voxel (x, y, z) as a value object (the skeleton's accessor; allocates). */
    public VoxelGradient getGradient(int x, int y, int z) {
        int o = 3 * (x + dimX * (y + dimY * z));
        return VoxelGradient.of(components[o], components[o + 1], components[o + 2]);
    }

    /** The gradient length at voxel (x, y, z). */
    public float magnitude(int x, int y, int z) {
        int o = 3 * (x + dimX * (y + dimY * z));
        float gx = components[o];
        float gy = components[o + 1];
        float gz = components[o + 2];
        return (float) Math.sqrt(gx * gx + gy * gy + gz * gz);
    }

    /** The largest gradient length over all voxels. */
    public float maxMagnitude() {
        return maxMagnitude;
    }

    /**
     * The trilinearly interpolated gradient at voxel coordinates (x, y, z), clamp-to-edge, written to
     * {@code out[0..2]}; no allocation.
     */
    public void interpolate(double x, double y, double z, double[] out) {
        x = clamp(x, dimX - 1);
        y = clamp(y, dimY - 1);
        z = clamp(z, dimZ - 1);
        int x0 = Math.min((int) x, Math.max(dimX - 2, 0));
        int y0 = Math.min((int) y, Math.max(dimY - 2, 0));
        int z0 = Math.min((int) z, Math.max(dimZ - 2, 0));
        double fx = x - x0;
        double fy = y - y0;
        double fz = z - z0;
        int x1 = Math.min(x0 + 1, dimX - 1);
        int y1 = Math.min(y0 + 1, dimY - 1);
        int z1 = Math.min(z0 + 1, dimZ - 1);
        for (int c = 0; c < 3; c++) {
            double c00 = lerp(at(x0, y0, z0, c), at(x1, y0, z0, c), fx);
            double c10 = lerp(at(x0, y1, z0, c), at(x1, y1, z0, c), fx);
            double c01 = lerp(at(x0, y0, z1, c), at(x1, y0, z1, c), fx);
            double c11 = lerp(at(x0, y1, z1, c), at(x1, y1, z1, c), fx);
            out[c] = lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
        }
    }

    /** The gradient of the nearest voxel, floor(x + 0.5) per axis, clamp-to-edge, written to {@code out[0..2]}. */
    public void nearest(double x, double y, double z, double[] out) {
        int ix = (int) Math.floor(clamp(x, dimX - 1) + 0.5);
        int iy = (int) Math.floor(clamp(y, dimY - 1) + 0.5);
        int iz = (int) Math.floor(clamp(z, dimZ - 1) + 0.5);
        int o = 3 * (Math.min(ix, dimX - 1) + dimX * (Math.min(iy, dimY - 1) + dimY * Math.min(iz, dimZ - 1)));
        out[0] = components[o];
        out[1] = components[o + 1];
        out[2] = components[o + 2];
    }

    private double at(int x, int y, int z, int c) {
        return components[3 * (x + dimX * (y + dimY * z)) + c];
    }

    private static double clamp(double t, int hi) {
        return t < 0 ? 0 : (t > hi ? hi : t);
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
