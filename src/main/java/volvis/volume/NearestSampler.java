package volvis.volume;

/** Nearest-neighbour sampling: the voxel at floor(x + 0.5) on each axis, clamp-to-edge. */
public final class NearestSampler implements Sampler {
    private final Volume volume;
    private final byte[] bytes;
    private final short[] shorts;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    private final int strideY;
    private final int strideZ;

    public NearestSampler(Volume volume) {
        this.volume = volume;
        this.bytes = volume.rawBytes();
        this.shorts = volume.rawShorts();
        this.maxX = volume.dimX() - 1;
        this.maxY = volume.dimY() - 1;
        this.maxZ = volume.dimZ() - 1;
        this.strideY = volume.dimX();
        this.strideZ = volume.dimX() * volume.dimY();
    }

    @Override
    public double sample(double x, double y, double z) {
        int i = nearest(x, maxX) + strideY * nearest(y, maxY) + strideZ * nearest(z, maxZ);
        return bytes != null ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }

    /** floor(t + 0.5) clamped to [0, max]: clamping first keeps t ≥ 0, where truncation is floor. */
    private static int nearest(double t, int max) {
        return (int) (CubicKernels.clampToGrid(t, max) + 0.5);
    }

    @Override
    public Filter filter() {
        return Filter.NEAREST;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
