package volvis.volume;

/**
 * A volume's gradient field as SCENE.md defines it (central differences in physical units, one-sided at
 * the borders), sampled at voxel coordinates: stored ({@link GradientVolume}) or computed from the voxels
 * at each sample ({@link OnTheFlyGradients}). Both give the same field; neither allocates per sample.
 */
public sealed interface GradientField permits GradientVolume, OnTheFlyGradients {

    /** The trilinearly interpolated gradient at voxel coordinates (x, y, z), clamp-to-edge, into out[0..2]. */
    void interpolate(double x, double y, double z, double[] out);

    /** The gradient of the nearest voxel, floor(x + 0.5) per axis, clamp-to-edge, into out[0..2]. */
    void nearest(double x, double y, double z, double[] out);
}
