package volvis.volume;

import java.util.List;
import java.util.stream.IntStream;

/**
 * Synthetic test volumes with known analytic content (Marschner–Lobb, spheres, shells, ramps, CT-like
 * phantom). All are deterministic, have spacing 1 (voxel units) and are named like their files,
 * e.g. {@code marschner_lobb_41x41x41_uint8}. Coordinates below are voxel coordinates.
 */
public final class Phantoms {
    /** The 12-bit levels of the CT-like phantom. */
    public static final int CT_AIR = 0;
    public static final int CT_CSF = 300;
    public static final int CT_SOFT_TISSUE = 1000;
    public static final int CT_SCALP = 1050;
    public static final int CT_BONE = 2000;
    /** Standard deviation of the CT phantom's noise (inside the head only: air stays exactly 0). */
    public static final double CT_NOISE_SIGMA = 12;
    public static final long CT_SEED = 20240607L;

    private Phantoms() {
    }

    /** The kinds {@link #create} makes: marschner-lobb, sphere, shell, ramp, ct-phantom. */
    public static List<String> kinds() {
        return List.of("marschner-lobb", "sphere", "shell", "ramp", "ct-phantom");
    }

    /** The voxel type {@link #create} gives a phantom of {@code kind} that is {@code nx} voxels wide. */
    public static VoxelType typeOf(String kind, int nx) {
        return kind.equals("ct-phantom") || (kind.equals("ramp") && nx > 256) ? VoxelType.UINT16 : VoxelType.UINT8;
    }

    /** A phantom of the given kind on an n×n×n grid (n ≥ 2). */
    public static Volume create(String kind, int n) {
        return create(kind, n, n, n);
    }

    /**
     * A phantom of the given kind on an nx×ny×nz grid (each ≥ 2) in its default type: uint8 for
     * marschner-lobb, sphere, shell and ramp (ramp: uint16 once nx > 256), uint16 for ct-phantom.
     */
    public static Volume create(String kind, int nx, int ny, int nz) {
        int[] dims = {nx, ny, nz};
        if (kind == null) {
            throw new IllegalArgumentException("phantom kind is missing (expected one of " + String.join(", ", kinds()) + ")");
        }
        return switch (kind) {
            case "marschner-lobb" -> marschnerLobb(dims, VoxelType.UINT8);
            case "sphere" -> sphere(dims, VoxelType.UINT8);
            case "shell" -> shell(dims, VoxelType.UINT8);
            case "ramp" -> ramp(dims, typeOf(kind, nx));
            case "ct-phantom" -> ctPhantom(dims, CT_SEED);
            default -> throw new IllegalArgumentException("unknown phantom kind " + UserText.quote(kind) + " (expected one of "
                    + String.join(", ", kinds()) + ")");
        };
    }

    /**
     * {@link MarschnerLobb#STANDARD} sampled at voxel i ↔ signal -1 + 2i/(n-1) per axis, stored as
     * round(ρ · typeMax): 0..255 for uint8, 0..65535 for uint16.
     */
    public static Volume marschnerLobb(int[] dims, VoxelType type) {
        checkDims(dims);
        MarschnerLobb ml = MarschnerLobb.STANDARD;
        int top = type.maxValue();
        return fill("marschner-lobb", dims, type,
                (x, y, z) -> top * ml.valueAtVoxel(x, y, z, dims[0], dims[1], dims[2]));
    }

    /** A solid ball, {@link SphereField#ballValue}, of {@link SphereField#ball(int[], VoxelType)}; rounded. */
    public static Volume sphere(int[] dims, VoxelType type) {
        checkDims(dims);
        SphereField f = SphereField.ball(dims, type);
        return fill("sphere", dims, type, f::ballValue);
    }

    /** A hollow shell, {@link SphereField#shellValue}, of {@link SphereField#shell(int[], VoxelType)}; rounded. */
    public static Volume shell(int[] dims, VoxelType type) {
        checkDims(dims);
        SphereField f = SphereField.shell(dims, type);
        return fill("shell", dims, type, f::shellValue);
    }

    /** The ramp a·x with the largest integer a for which a·(nx - 1) fits the type (exact values). */
    public static Volume ramp(int[] dims, VoxelType type) {
        checkDims(dims);
        int slope = type.maxValue() / (dims[0] - 1);
        if (slope == 0) {
            throw new IllegalArgumentException("a ramp over " + dims[0] + " voxels does not fit " + type.key()
                    + " (at most " + (type.maxValue() + 1) + " voxels along x)");
        }
        return ramp(dims, type, slope, 0, 0);
    }

    /** The exact linear function ax·x + ay·y + az·z (non-negative integer coefficients that fit the type). */
    public static Volume ramp(int[] dims, VoxelType type, int ax, int ay, int az) {
        checkDims(dims);
        long top = (long) ax * (dims[0] - 1) + (long) ay * (dims[1] - 1) + (long) az * (dims[2] - 1);
        if (ax < 0 || ay < 0 || az < 0 || top > type.maxValue()) {
            throw new IllegalArgumentException("ramp coefficients " + ax + ", " + ay + ", " + az + " on "
                    + HeaderFields.dimsText(dims) + " reach " + top + ", outside " + type.key() + " 0.." + type.maxValue());
        }
        return fill("ramp", dims, type, (x, y, z) -> (double) ax * x + (double) ay * y + (double) az * z);
    }

    /**
     * A CT-like head, 12-bit uint16: an ellipsoidal head (semi-axes 0.40, 0.46, 0.44 of the extent)
     * of scalp ({@value #CT_SCALP}) outside a skull shell ({@value #CT_BONE}), soft tissue
     * ({@value #CT_SOFT_TISSUE}) inside with two ventricles ({@value #CT_CSF}), air {@value #CT_AIR}.
     * Boundaries are anti-aliased by 2×2×2 supersampling; Gaussian noise of σ = {@value #CT_NOISE_SIGMA}
     * from a hash of (seed, voxel) is added inside the head, so the result is the same on every run
     * and thread count.
     */
    public static Volume ctPhantom(int[] dims, long seed) {
        checkDims(dims);
        double cx = (dims[0] - 1) / 2.0;
        double cy = (dims[1] - 1) / 2.0;
        double cz = (dims[2] - 1) / 2.0;
        double rx = 0.40 * (dims[0] - 1);
        double ry = 0.46 * (dims[1] - 1);
        double rz = 0.44 * (dims[2] - 1);
        VoxelFunction tissue = (x, y, z) -> {
            double u = (x - cx) / rx;
            double v = (y - cy) / ry;
            double w = (z - cz) / rz;
            double q = Math.sqrt(u * u + v * v + w * w); // 1 on the skin
            if (q > 1) {
                return CT_AIR;
            }
            if (q > 0.95) {
                return CT_SCALP;
            }
            if (q > 0.86) {
                return CT_BONE;
            }
            boolean ventricle = inEllipsoid(u - 0.12, v + 0.05, w - 0.05, 0.07, 0.25, 0.12)
                    || inEllipsoid(u + 0.12, v + 0.05, w - 0.05, 0.07, 0.25, 0.12);
            return ventricle ? CT_CSF : CT_SOFT_TISSUE;
        };
        VoxelFunction head = (x, y, z) -> {
            double u = (x - cx) / rx;
            double v = (y - cy) / ry;
            double w = (z - cz) / rz;
            return u * u + v * v + w * w <= 1 ? 1 : 0;
        };
        int nx = dims[0];
        int ny = dims[1];
        return fill("ct-phantom", dims, VoxelType.UINT16, (x, y, z) -> {
            double mean = supersample(tissue, x, y, z);
            double inside = supersample(head, x, y, z);
            long index = (long) x + (long) nx * ((long) y + (long) ny * (long) z);
            return Math.min(4095, mean + inside * CT_NOISE_SIGMA * gaussian(seed, index));
        });
    }

    private static boolean inEllipsoid(double u, double v, double w, double a, double b, double c) {
        return (u / a) * (u / a) + (v / b) * (v / b) + (w / c) * (w / c) <= 1;
    }

    /** The mean of f over the 2×2×2 points at ±1/4 voxel around (x, y, z): partial-volume edges. */
    private static double supersample(VoxelFunction f, double x, double y, double z) {
        double sum = 0;
        for (int k = 0; k < 8; k++) {
            sum += f.value(x + ((k & 1) == 0 ? -0.25 : 0.25), y + ((k & 2) == 0 ? -0.25 : 0.25),
                    z + ((k & 4) == 0 ? -0.25 : 0.25));
        }
        return sum / 8;
    }

    /** A standard normal deviate from (seed, index) alone: SplitMix64 bits, Box–Muller. */
    static double gaussian(long seed, long index) {
        long a = mix(seed + 0x9E3779B97F4A7C15L * (2 * index + 1));
        long b = mix(a ^ 0xD1B54A32D192ED03L);
        double u1 = ((a >>> 11) + 1) * 0x1.0p-53; // (0, 1]
        double u2 = (b >>> 11) * 0x1.0p-53;
        return Math.sqrt(-2 * Math.log(u1)) * Math.cos(2 * Math.PI * u2);
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    /** A real-valued function of voxel coordinates. */
    @FunctionalInterface
    interface VoxelFunction {
        double value(double x, double y, double z);
    }

    /** Evaluates f at every voxel (in parallel over slices), rounds and clamps to the type. */
    private static Volume fill(String kind, int[] dims, VoxelType type, VoxelFunction f) {
        int n = Volume.voxelCount(dims);
        int nx = dims[0];
        int ny = dims[1];
        int top = type.maxValue();
        byte[] bytes = type == VoxelType.UINT8 ? new byte[n] : null;
        short[] shorts = type == VoxelType.UINT16 ? new short[n] : null;
        IntStream.range(0, dims[2]).parallel().forEach(z -> {
            for (int y = 0; y < ny; y++) {
                for (int x = 0; x < nx; x++) {
                    int i = x + nx * (y + ny * z);
                    long v = Math.max(0, Math.min(top, Math.round(f.value(x, y, z))));
                    if (bytes != null) {
                        bytes[i] = (byte) v;
                    } else {
                        shorts[i] = (short) v;
                    }
                }
            }
        });
        String name = kind.replace('-', '_') + "_" + HeaderFields.dimsText(dims) + "_" + type.key();
        double[] spacing = {1, 1, 1};
        return bytes != null ? Volume.ofBytes(name, dims, spacing, bytes) : Volume.ofShorts(name, dims, spacing, shorts);
    }

    private static void checkDims(int[] dims) {
        Volume.voxelCount(dims);
        for (int d : dims) {
            if (d < 2) {
                throw new IllegalArgumentException("phantom dims must be at least 2 per axis, got " + HeaderFields.dimsText(dims));
            }
        }
    }

    /**
     * The analytic fields of the sphere and shell phantoms, before rounding: r is the distance from
     * the centre (the grid's middle), R the radius (0.3 of the smallest extent) and w a half-width.
     * The ball is a linear ramp across its surface, top·clamp(1/2 + (R - r)/(2w), 0, 1), so its
     * isosurface at top/2 is exactly r = R and its gradient inside the ramp is top/(2w) radially
     * inwards. The shell is the tent top·max(0, 1 - |r - R|/w), peaking on r = R.
     */
    public record SphereField(double cx, double cy, double cz, double radius, double halfWidth, double top) {
        public static SphereField ball(int[] dims, VoxelType type) {
            return centred(dims, 0.5, type);
        }

        public static SphereField shell(int[] dims, VoxelType type) {
            return centred(dims, 1.0 / 3, type);
        }

        private static SphereField centred(int[] dims, double widthOverRadius, VoxelType type) {
            double radius = 0.3 * (Math.min(dims[0], Math.min(dims[1], dims[2])) - 1);
            return new SphereField((dims[0] - 1) / 2.0, (dims[1] - 1) / 2.0, (dims[2] - 1) / 2.0,
                    radius, widthOverRadius * radius, type.maxValue());
        }

        /** The distance of (x, y, z) from the centre. */
        public double distance(double x, double y, double z) {
            return Math.sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz));
        }

        public double ballValue(double x, double y, double z) {
            double t = 0.5 + (radius - distance(x, y, z)) / (2 * halfWidth);
            return top * Math.max(0, Math.min(1, t));
        }

        public double shellValue(double x, double y, double z) {
            return top * Math.max(0, 1 - Math.abs(distance(x, y, z) - radius) / halfWidth);
        }
    }
}
