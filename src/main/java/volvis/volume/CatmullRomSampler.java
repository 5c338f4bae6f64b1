package volvis.volume;

/**
 * Tricubic Catmull-Rom interpolation (Keys, a = -0.5), clamp-to-edge, with the result clamped to the
 * volume's [min, max] so that overshoot next to sharp edges never reaches a transfer function.
 * Exact at grid points; reproduces quadratics away from the border.
 */
public final class CatmullRomSampler implements Sampler {
    private final Volume volume;
    private final CubicKernels.Convolution convolution;
    private final double min;
    private final double max;

    public CatmullRomSampler(Volume volume) {
        this.volume = volume;
        this.convolution = new CubicKernels.Convolution(volume, CubicKernels.CATMULL_ROM);
        this.min = volume.min();
        this.max = volume.max();
    }

    @Override
    public double sample(double x, double y, double z) {
        double s = convolution.sample(x, y, z);
        return s < min ? min : (s > max ? max : s);
    }

    @Override
    public Filter filter() {
        return Filter.TRICUBIC;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
