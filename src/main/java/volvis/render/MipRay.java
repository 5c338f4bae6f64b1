package volvis.render;

import volvis.volume.Sampler;

/** {@code mip}: the largest sample value along the ray, mapped by the scene's mapping. */
final class MipRay implements RayFunction {
    private final Sampler sampler;
    private final ValueColoring coloring;

    MipRay(Frame frame) {
        this.sampler = frame.sampler;
        this.coloring = new ValueColoring(frame);
    }

    @Override
    public void trace(double x0, double y0, double z0, double dx, double dy, double dz, int count, double[] rgb) {
        coloring.color(maximum(sampler, x0, y0, z0, dx, dy, dz, count), rgb);
    }

    /** The largest of the count samples (count ≥ 1). */
    static double maximum(Sampler sampler, double x0, double y0, double z0, double dx, double dy, double dz, int count) {
        double max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < count; k++) {
            double v = sampler.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz);
            if (v > max) {
                max = v;
            }
        }
        return max;
    }
}
