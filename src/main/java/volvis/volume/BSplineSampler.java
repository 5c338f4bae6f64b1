package volvis.volume;

/**
 * Cubic B-spline applied to the voxel values directly (no prefilter): smoothing rather than
 * interpolating, always within the volume's [min, max]. Clamp-to-edge.
 */
public final class BSplineSampler implements Sampler {
    private final Volume volume;
    private final ThreadLocal<double[][]> weights = ThreadLocal.withInitial(() -> new double[3][4]);

    public BSplineSampler(Volume volume) {
        this.volume = volume;
    }

    @Override
    public double sample(double x, double y, double z) {
        double[][] w = weights.get();
        return CubicKernels.convolve(volume, x, y, z, false, w[0], w[1], w[2]);
    }

    @Override
    public Filter filter() {
        return Filter.BSPLINE;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
