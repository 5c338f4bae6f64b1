package volvis.volume;

/** Weights of the separable cubic kernels for a fractional offset t in [0, 1), for taps -1, 0, 1, 2. */
final class CubicKernels {
    private CubicKernels() {
    }

    /** Catmull-Rom (Keys, a = -0.5): interpolating, reproduces quadratics. */
    static void catmullRom(double t, double[] w) {
        double t2 = t * t;
        double t3 = t2 * t;
        w[0] = 0.5 * (-t3 + 2 * t2 - t);
        w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
        w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
        w[3] = 0.5 * (t3 - t2);
    }

    /** Uniform cubic B-spline: smoothing, non-negative weights summing to one. */
    static void bSpline(double t, double[] w) {
        double u = 1 - t;
        double t2 = t * t;
        double t3 = t2 * t;
        w[0] = u * u * u / 6;
        w[1] = (3 * t3 - 6 * t2 + 4) / 6;
        w[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
        w[3] = t3 / 6;
    }

    /**
     * Separable 4×4×4 convolution around (x, y, z) with weights from {@code kernel}, clamp-to-edge.
     * The weight arrays are scratch space of length 4 owned by the caller's thread.
     */
    static double convolve(Volume v, double x, double y, double z, boolean catmullRom,
                           double[] wx, double[] wy, double[] wz) {
        int maxX = v.dimX() - 1;
        int maxY = v.dimY() - 1;
        int maxZ = v.dimZ() - 1;
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        int ix = (int) Math.floor(x);
        int iy = (int) Math.floor(y);
        int iz = (int) Math.floor(z);
        if (catmullRom) {
            catmullRom(x - ix, wx);
            catmullRom(y - iy, wy);
            catmullRom(z - iz, wz);
        } else {
            bSpline(x - ix, wx);
            bSpline(y - iy, wy);
            bSpline(z - iz, wz);
        }
        double sum = 0;
        for (int k = 0; k < 4; k++) {
            int zz = clamp(iz + k - 1, maxZ);
            double sy = 0;
            for (int j = 0; j < 4; j++) {
                int yy = clamp(iy + j - 1, maxY);
                int row = v.index(0, yy, zz);
                double sx = 0;
                for (int i = 0; i < 4; i++) {
                    sx += wx[i] * v.value(row + clamp(ix + i - 1, maxX));
                }
                sy += wy[j] * sx;
            }
            sum += wz[k] * sy;
        }
        return sum;
    }

    private static int clamp(int i, int hi) {
        return i < 0 ? 0 : (i > hi ? hi : i);
    }
}
