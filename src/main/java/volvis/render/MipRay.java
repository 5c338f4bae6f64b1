package volvis.render;


/** {@code mip}: the largest sample value along the ray, mapped by the scene's mapping. */
final class MipRay implements RayFunction {
    private final VoxelCursor sampler;
    /** No sample exceeds the volume's largest voxel (every filter stays within the volume's range). */
    private final double ceiling;
    private final ValueColoring coloring;
    private final EmptySpace space;

    MipRay(Frame frame) {
        this.sampler = frame.sampler.cursor();
        this.ceiling = frame.volume.max();
        this.space = frame.emptySpace;
        this.coloring = new ValueColoring(frame);
    }

    @Override
    public void trace(double x0, double y0, double z0, double dx, double dy, double dz, int count, double[] rgb) {
        coloring.color(maximum(x0, y0, z0, dx, dy, dz, count), rgb);
    }

    /**
     * The largest of the count samples (count ≥ 1), skipping bricks and cells whose values cannot exceed it
     * and stopping once it reaches the volume's largest voxel: all exact, the result is the same.
     */
    double maximum(double x0, double y0, double z0, double dx, double dy, double dz, int count) {
        double max = Double.NEGATIVE_INFINITY;
        double rx = EmptySpace.reciprocal(dx); // for the brick runs, once per ray
        double ry = EmptySpace.reciprocal(dy);
        double rz = EmptySpace.reciprocal(dz);
        int k = 0;
        while (k < count && max < ceiling) {
            int end = count;
            if (space != null) {
                long span = space.span(x0 + k * dx, y0 + k * dy, z0 + k * dz, dx, dy, dz, rx, ry, rz);
                end = (int) Math.min(count, (long) k + EmptySpace.run(span));
                if (space.upper(EmptySpace.brick(span)) <= max) {
                    k = end;
                    continue;
                }
            }
            max = sampler.maximum(x0, y0, z0, dx, dy, dz, k, end, max);
            k = end;
        }
        return max;
    }
}
