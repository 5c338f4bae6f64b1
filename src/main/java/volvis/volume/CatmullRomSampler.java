package volvis.volume;

/**
 * Tricubic Catmull-Rom interpolation (Keys, a = -0.5), clamp-to-edge, with the result clamped to the
 * volume's [min, max] so that overshoot next to sharp edges never reaches a transfer function.
 */
public final class CatmullRomSampler implements Sampler {
    private final Volume volume;
    private final double min;
    private final double max;
    private final ThreadLocal<double[][]> weights = ThreadLocal.withInitial(() -> new double[3][4]);

    public CatmullRomSampler(Volume volume) {
        this.volume = volume;
        this.min = volume.min();
        this.max = volume.max();
    }

    @Override
    public double sample(double x, double y, double z) {
        double[][] w = weights.get();
        double s = CubicKernels.convolve(volume, x, y, z, true, w[0], w[1], w[2]);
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
