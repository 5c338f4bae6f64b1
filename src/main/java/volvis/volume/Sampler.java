package volvis.volume;

/**
 * Reconstructs a continuous value from a volume's voxels at a point given in voxel coordinates
 * (voxel (i, j, k) is at (i, j, k)), clamp-to-edge beyond the border. Implementations are
 * immutable, thread-safe and allocate nothing per sample.
 */
public sealed interface Sampler permits NearestSampler, TrilinearSampler, CatmullRomSampler, BSplineSampler {

    /** The value at voxel coordinates (x, y, z). */
    double sample(double x, double y, double z);

    Filter filter();

    Volume volume();

    /** The sampler for {@code filter} over {@code volume}. */
    static Sampler of(Filter filter, Volume volume) {
        return switch (filter) {
            case NEAREST -> new NearestSampler(volume);
            case TRILINEAR -> new TrilinearSampler(volume);
            case TRICUBIC -> new CatmullRomSampler(volume);
            case BSPLINE -> new BSplineSampler(volume);
        };
    }
}
