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

    /**
     * The corners of the trilinear cell whose lower corner is (x0, y0, z0) (as {@link #interpolate} picks it:
     * x0 = min(floor(x), dimX − 2) clamped at 0), for callers that interpolate many samples in one cell.
     * For component c (0 … 2) and edge e (0: y0 z0, 1: y1 z0, 2: y0 z1, 3: y1 z1), out[8c + 2e] is the
     * value at the edge's x0 end and out[8c + 2e + 1] the difference to its x1 end, exactly as
     * {@link #interpolate} forms them; {@link #interpolateCell} then gives interpolate's very result.
     */
    void cellCorners(int x0, int y0, int z0, double[] out);

    /**
     * Component c of the gradient at fractions (fx, fy, fz) of a cell given by {@link #cellCorners}: the
     * same operations in the same order as {@link #interpolate}, so the value is bit-identical.
     */
    static double interpolateCell(double[] corners, int c, double fx, double fy, double fz) {
        int o = 8 * c;
        double c00 = corners[o] + fx * corners[o + 1];
        double c10 = corners[o + 2] + fx * corners[o + 3];
        double c01 = corners[o + 4] + fx * corners[o + 5];
        double c11 = corners[o + 6] + fx * corners[o + 7];
        double c0 = c00 + fy * (c10 - c00);
        double c1 = c01 + fy * (c11 - c01);
        return c0 + fz * (c1 - c0);
    }
}
