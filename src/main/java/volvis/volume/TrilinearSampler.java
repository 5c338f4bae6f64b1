package volvis.volume;

/** Trilinear interpolation between the eight voxels around a point, clamp-to-edge. */
public final class TrilinearSampler implements Sampler {
    private final Volume volume;
    private final int maxX;
    private final int maxY;
    private final int maxZ;

    public TrilinearSampler(Volume volume) {
        this.volume = volume;
        this.maxX = volume.dimX() - 1;
        this.maxY = volume.dimY() - 1;
        this.maxZ = volume.dimZ() - 1;
    }

    @Override
    public double sample(double x, double y, double z) {
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        int x0 = (int) x;
        int y0 = (int) y;
        int z0 = (int) z;
        double fx = x - x0;
        double fy = y - y0;
        double fz = z - z0;
        int x1 = x0 < maxX ? x0 + 1 : x0;
        int y1 = y0 < maxY ? y0 + 1 : y0;
        int z1 = z0 < maxZ ? z0 + 1 : z0;
        Volume v = volume;
        double c00 = lerp(v.value(x0, y0, z0), v.value(x1, y0, z0), fx);
        double c10 = lerp(v.value(x0, y1, z0), v.value(x1, y1, z0), fx);
        double c01 = lerp(v.value(x0, y0, z1), v.value(x1, y0, z1), fx);
        double c11 = lerp(v.value(x0, y1, z1), v.value(x1, y1, z1), fx);
        return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }

    @Override
    public Filter filter() {
        return Filter.TRILINEAR;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
