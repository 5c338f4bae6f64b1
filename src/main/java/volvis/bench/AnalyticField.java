package volvis.bench;

/**
 * A continuous scalar field given in closed form over a volume's physical box, in the same value
 * units as the voxels that sample it, so that the scene's transfer function and iso value apply
 * unchanged. The ground truth samples it directly; no voxel grid is involved.
 */
public interface AnalyticField {

    /** The field at the physical point (x, y, z). */
    double value(double x, double y, double z);

    /** The gradient at the physical point (x, y, z), per physical unit, written to {@code out[0..2]}. */
    void gradient(double x, double y, double z, double[] out);

    /** The largest value the field takes (used for MIP's grey mapping and the default TF). */
    double max();
}
