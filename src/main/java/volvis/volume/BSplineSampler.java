package volvis.volume;

/**
 * Cubic B-spline applied to the voxel values directly (no prefilter): smoothing rather than
 * interpolating (at a grid point it is the 1-4-1 / 6 weighted average of the neighbours per axis),
 * reproduces linear functions, never outside the volume's [min, max]. Clamp-to-edge.
 */
public final class BSplineSampler implements Sampler {
    private final Volume volume;
    private final CubicKernels.Convolution convolution;
    private final double min;
    private final double max;

    public BSplineSampler(Volume volume) {
        this.volume = volume;
        this.convolution = new CubicKernels.Convolution(volume, CubicKernels.B_SPLINE);
        this.min = volume.min();
        this.max = volume.max();
    }

    @Override
    public double sample(double x, double y, double z) {
        // The weights are convex, so only rounding can step outside [min, max]; clamp that away too.
        double s = convolution.sample(x, y, z);
        return s < min ? min : (s > max ? max : s);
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
