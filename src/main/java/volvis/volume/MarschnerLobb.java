package volvis.volume;

/**
 * The Marschner–Lobb test signal (Marschner and Lobb, "An evaluation of reconstruction filters for
 * volume rendering", 1994), in its own coordinates (x, y, z) ∈ [-1, 1]³:
 *
 * <pre>
 *   ρ(x, y, z) = (1 - sin(πz/2) + α·(1 + ρr(√(x² + y²)))) / (2·(1 + α)),
 *   ρr(r)      = cos(2π·fM·cos(πr/2)),
 * </pre>
 *
 * with values in [0, 1]. The standard parameters are fM = 6, α = 0.25. On a grid of n voxels per axis
 * (41 is the classic size), voxel index i sits at the signal coordinate -1 + 2i/(n - 1).
 */
public record MarschnerLobb(double frequency, double alpha) {
    /** fM = 6, α = 0.25, as in the paper. */
    public static final MarschnerLobb STANDARD = new MarschnerLobb(6, 0.25);

    public MarschnerLobb {
        if (!(frequency > 0) || !(alpha > 0) || !Double.isFinite(frequency) || !Double.isFinite(alpha)) {
            throw new IllegalArgumentException("Marschner-Lobb needs finite frequency > 0 and alpha > 0, got "
                    + frequency + ", " + alpha);
        }
    }

    /** ρ at signal coordinates (x, y, z); in [0, 1]. */
    public double value(double x, double y, double z) {
        double r = Math.sqrt(x * x + y * y);
        double radial = Math.cos(2 * Math.PI * frequency * Math.cos(Math.PI * r / 2));
        return (1 - Math.sin(Math.PI * z / 2) + alpha * (1 + radial)) / (2 * (1 + alpha));
    }

    /** ∇ρ at signal coordinates (x, y, z), per signal unit, written to {@code out[0..2]}. */
    public void gradient(double x, double y, double z, double[] out) {
        double r = Math.sqrt(x * x + y * y);
        double norm = 2 * (1 + alpha);
        // d/dr ρr = π²·fM·sin(2π·fM·cos(πr/2))·sin(πr/2); divided by r for x/r, y/r (→ π/2 as r → 0)
        double sinOverR = r < 1e-12 ? Math.PI / 2 : Math.sin(Math.PI * r / 2) / r;
        double radial = alpha * Math.PI * Math.PI * frequency
                * Math.sin(2 * Math.PI * frequency * Math.cos(Math.PI * r / 2)) * sinOverR / norm;
        out[0] = radial * x;
        out[1] = radial * y;
        out[2] = -Math.PI / 2 * Math.cos(Math.PI * z / 2) / norm;
    }

    /** The signal coordinate of voxel coordinate {@code voxel} on an axis with {@code n} voxels (n ≥ 2). */
    public static double toSignal(double voxel, int n) {
        return -1 + voxel * signalPerVoxel(n);
    }

    /** The voxel coordinate of signal coordinate {@code s} on an axis with {@code n} voxels (n ≥ 2). */
    public static double toVoxel(double s, int n) {
        return (s + 1) / signalPerVoxel(n);
    }

    /** The signal length of one voxel on an axis with {@code n} voxels: 2 / (n - 1). */
    public static double signalPerVoxel(int n) {
        if (n < 2) {
            throw new IllegalArgumentException("an axis of the Marschner-Lobb grid needs at least 2 voxels, got " + n);
        }
        return 2.0 / (n - 1);
    }

    /** ρ at voxel coordinates (vx, vy, vz) of a grid with dims (nx, ny, nz). */
    public double valueAtVoxel(double vx, double vy, double vz, int nx, int ny, int nz) {
        return value(toSignal(vx, nx), toSignal(vy, ny), toSignal(vz, nz));
    }
}
