package volvis.volume;

/** Trilinear interpolation between the eight voxels around a point, clamp-to-edge. */
public final class TrilinearSampler implements Sampler {
    private final Volume volume;
    private final byte[] bytes;
    private final short[] shorts;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    // The last cell's lower corner per axis, and the offset to the upper corner (0 along a one-voxel axis).
    private final int lastX;
    private final int lastY;
    private final int lastZ;
    private final int stepX;
    private final int stepY;
    private final int stepZ;
    private final int strideY;
    private final int strideZ;

    public TrilinearSampler(Volume volume) {
        this.volume = volume;
        this.bytes = volume.rawBytes();
        this.shorts = volume.rawShorts();
        this.maxX = volume.dimX() - 1;
        this.maxY = volume.dimY() - 1;
        this.maxZ = volume.dimZ() - 1;
        this.lastX = Math.max(maxX - 1, 0);
        this.lastY = Math.max(maxY - 1, 0);
        this.lastZ = Math.max(maxZ - 1, 0);
        this.strideY = volume.dimX();
        this.strideZ = volume.dimX() * volume.dimY();
        this.stepX = maxX > 0 ? 1 : 0;
        this.stepY = maxY > 0 ? strideY : 0;
        this.stepZ = maxZ > 0 ? strideZ : 0;
    }

    @Override
    public double sample(double x, double y, double z) {
        x = CubicKernels.clampToGrid(x, maxX);
        y = CubicKernels.clampToGrid(y, maxY);
        z = CubicKernels.clampToGrid(z, maxZ);
        // On the far face the point lies at fraction 1 of the last cell, so the cell is always whole.
        int ix = Math.min((int) x, lastX);
        int iy = Math.min((int) y, lastY);
        int iz = Math.min((int) z, lastZ);
        double fx = x - ix;
        double fy = y - iy;
        double fz = z - iz;
        int i = ix + strideY * iy + strideZ * iz;
        int dx = stepX;
        int dy = stepY;
        int dz = stepZ;
        double v000, v100, v010, v110, v001, v101, v011, v111;
        if (bytes != null) {
            byte[] d = bytes;
            v000 = d[i] & 0xFF;
            v100 = d[i + dx] & 0xFF;
            v010 = d[i + dy] & 0xFF;
            v110 = d[i + dx + dy] & 0xFF;
            v001 = d[i + dz] & 0xFF;
            v101 = d[i + dx + dz] & 0xFF;
            v011 = d[i + dy + dz] & 0xFF;
            v111 = d[i + dx + dy + dz] & 0xFF;
        } else {
            short[] d = shorts;
            v000 = d[i] & 0xFFFF;
            v100 = d[i + dx] & 0xFFFF;
            v010 = d[i + dy] & 0xFFFF;
            v110 = d[i + dx + dy] & 0xFFFF;
            v001 = d[i + dz] & 0xFFFF;
            v101 = d[i + dx + dz] & 0xFFFF;
            v011 = d[i + dy + dz] & 0xFFFF;
            v111 = d[i + dx + dy + dz] & 0xFFFF;
        }
        double c00 = v000 + fx * (v100 - v000);
        double c10 = v010 + fx * (v110 - v010);
        double c01 = v001 + fx * (v101 - v001);
        double c11 = v011 + fx * (v111 - v011);
        double c0 = c00 + fy * (c10 - c00);
        double c1 = c01 + fy * (c11 - c01);
        return c0 + fz * (c1 - c0);
    }

    @Override
    public Filter filter() {
        return Filter.TRILINEAR;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
