package volvis.render;

import volvis.volume.CellMaxima;
import volvis.volume.CellRanges;
import volvis.volume.Volume;

/**
 * One thread's view of the frame's {@link VoxelSampler}: for trilinear over 8- or 16-bit voxels it keeps
 * the eight corner values of the last cell it read, so that consecutive samples in the same cell (about
 * two at step 0.5 voxel) skip the addressing and the loads. The arithmetic is exactly that of
 * {@link VoxelSampler} (same corners, same lerps in the same order), so every value is bit-identical.
 * Other filters go straight to the shared sampler. Mutable: one per ray function, never shared.
 */
final class VoxelCursor {
    private final VoxelSampler shared;
    private final boolean cached;
    private final byte[] bytes;
    private final short[] shorts;
    private final int[] xOffset;
    private final int[] yOffset;
    private final int[] zOffset;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    /** The last cell's lower corner per axis: a point on the far face lies at fraction 1 of it. */
    private final int lastX;
    private final int lastY;
    private final int lastZ;
    private int cellX = -1;
    private int cellY = -1;
    private int cellZ = -1;
    private int a000;
    private int a100;
    private int a010;
    private int a110;
    private int a001;
    private int a101;
    private int a011;
    private int a111;
    /** Whether v000 … v111 hold the current cell's corners (converted on the cell's first interpolation). */
    private boolean cellConverted;
    private double v000;
    private double v100;
    private double v010;
    private double v110;
    private double v001;
    private double v101;
    private double v011;
    private double v111;
    /** The largest of the cached cell's eight corners: no trilinear value in the cell exceeds it. */
    private double cellMax;
    /** For {@link #sampleVisible}: the composite table's range test by voxel value, when tabulated; else null. */
    private TransferTable.VoxelRanges classifier;
    /** Whether the classifier gives α' = 0 on the cached cell's whole corner range. */
    private boolean cellTransparent;
    /**
     * For {@link #maximum}: a table with every cell's largest corner, at ix + boundsY·iy + boundsZ·iz as
     * (entry >> boundsShift) & boundsMask ({@link CellMaxima}, or the max half of {@link CellRanges}), or null
     * (then the corners are read per cell).
     */
    private short[] bounds;
    private int boundsY;
    private int boundsZ;
    private int boundsShift;
    private int boundsMask;

    /** A pass-through cursor (filters without a cached path). */
    VoxelCursor(VoxelSampler shared) {
        this(shared, false, null, null, null, null, null, 0, 0, 0);
    }

    VoxelCursor(VoxelSampler shared, byte[] bytes, short[] shorts, int[] xOffset, int[] yOffset, int[] zOffset,
                int maxX, int maxY, int maxZ) {
        this(shared, true, bytes, shorts, xOffset, yOffset, zOffset, maxX, maxY, maxZ);
    }

    private VoxelCursor(VoxelSampler shared, boolean cached, byte[] bytes, short[] shorts, int[] xOffset,
                        int[] yOffset, int[] zOffset, int maxX, int maxY, int maxZ) {
        this.shared = shared;
        this.cached = cached;
        this.bytes = bytes;
        this.shorts = shorts;
        this.xOffset = xOffset;
        this.yOffset = yOffset;
        this.zOffset = zOffset;
        this.maxX = maxX;
        this.maxY = maxY;
        this.maxZ = maxZ;
        this.lastX = Math.max(maxX - 1, 0);
        this.lastY = Math.max(maxY - 1, 0);
        this.lastZ = Math.max(maxZ - 1, 0);
    }

    /**
     * Makes {@link #sampleVisible} skip cells on which {@code table} is transparent throughout (only for a
     * tabulated table, whose range test is two lookups by voxel value over {@code volume}'s range). Returns
     * this cursor.
     */
    VoxelCursor classifiedBy(TransferTable table, Volume volume) {
        this.classifier = cached && table != null && table.tabulated()
                ? table.voxelRanges(volume.min(), volume.max()) : null;
        this.cellX = -1; // recompute the cached cell's flag
        return this;
    }

    /**
     * Makes {@link #maximum} test a sample's cell against {@code maxima} (one read) before it reads the cell's
     * eight corners, which a cell that cannot raise the maximum then never needs. Only for the cached
     * trilinear path (elsewhere it changes nothing). Returns this cursor.
     */
    VoxelCursor boundedBy(CellMaxima maxima) {
        return bounded(maxima.raw(), maxima.strideY(), maxima.strideZ(), 0, 0xFFFF);
    }

    /** As {@link #boundedBy(CellMaxima)}, with the largest corners of an 8-bit volume's {@link CellRanges}. */
    VoxelCursor boundedBy(CellRanges ranges) {
        return bounded(ranges.raw(), ranges.strideY(), ranges.strideZ(), 8, 0xFF);
    }

    private VoxelCursor bounded(short[] table, int strideY, int strideZ, int shift, int mask) {
        if (cached) {
            this.bounds = table;
            this.boundsY = strideY;
            this.boundsZ = strideZ;
            this.boundsShift = shift;
            this.boundsMask = mask;
        }
        return this;
    }

    /**
     * As {@link #sample}, but NaN instead of the value when the classifier gives α' = 0 for every value the
     * sample's cell can take (its corners' [min, max]: trilinear values lie within them): the caller
     * skips such a sample, exactly as it skips a value whose α' is 0, so the image is the same.
     */
    double sampleVisible(double x, double y, double z) {
        if (classifier == null) {
            return sample(x, y, z);
        }
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        int x0 = Math.min((int) x, lastX);
        int y0 = Math.min((int) y, lastY);
        int z0 = Math.min((int) z, lastZ);
        if (((x0 ^ cellX) | (y0 ^ cellY) | (z0 ^ cellZ)) != 0) { // one branch, not three
            load(x0, y0, z0);
        }
        return cellTransparent ? Double.NaN : interpolate(x - x0, y - y0, z - z0);
    }

    /** The value at voxel coordinates (x, y, z), exactly as {@link VoxelSampler#sample} returns it. */
    double sample(double x, double y, double z) {
        if (!cached) {
            return shared.sample(x, y, z);
        }
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        int x0 = Math.min((int) x, lastX);
        int y0 = Math.min((int) y, lastY);
        int z0 = Math.min((int) z, lastZ);
        if (((x0 ^ cellX) | (y0 ^ cellY) | (z0 ^ cellZ)) != 0) { // one branch, not three
            load(x0, y0, z0);
        }
        return interpolate(x - x0, y - y0, z - z0);
    }

    /**
     * MIP over samples k = from … to − 1 at (x0, y0, z0) + k·(dx, dy, dz): the largest of {@code max} and
     * their values. A sample whose cell's corners are all ≤ the running maximum is not interpolated: a
     * trilinear value never exceeds its largest corner (each lerp a + (b − a)·t with t in [0, 1] rounds
     * to a value between a and b), so it could not raise the maximum and the result is identical.
     */
    double maximum(double x0, double y0, double z0, double dx, double dy, double dz, int from, int to, double max) {
        if (!cached) {
            for (int k = from; k < to; k++) {
                double v = shared.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz);
                if (v > max) {
                    max = v;
                }
            }
            return max;
        }
        // x0 + k·dx is monotone in k (rounding included): with both ends of the run inside, no sample needs clamping
        boolean clamp = !(inside(x0 + from * dx, y0 + from * dy, z0 + from * dz)
                && inside(x0 + (to - 1) * dx, y0 + (to - 1) * dy, z0 + (to - 1) * dz));
        for (int k = from; k < to; k++) {
            double x = x0 + k * dx;
            double y = y0 + k * dy;
            double z = z0 + k * dz;
            if (clamp) {
                x = x < 0 ? 0 : (x > maxX ? maxX : x);
                y = y < 0 ? 0 : (y > maxY ? maxY : y);
                z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
            }
            int ix = Math.min((int) x, lastX);
            int iy = Math.min((int) y, lastY);
            int iz = Math.min((int) z, lastZ);
            if (bounds != null && ((bounds[ix + boundsY * iy + boundsZ * iz] >> boundsShift) & boundsMask) <= max) {
                continue; // the cell's corners are not even read
            }
            if (((ix ^ cellX) | (iy ^ cellY) | (iz ^ cellZ)) != 0) { // one branch, not three
                load(ix, iy, iz);
            }
            if (cellMax <= max) {
                continue;
            }
            double v = interpolate(x - ix, y - iy, z - iz);
            if (v > max) {
                max = v;
            }
        }
        return max;
    }

    private boolean inside(double x, double y, double z) {
        return x >= 0 && x <= maxX && y >= 0 && y <= maxY && z >= 0 && z <= maxZ;
    }

    private double interpolate(double fx, double fy, double fz) {
        if (!cellConverted) {
            convert();
        }
        double c00 = lerp(v000, v100, fx);
        double c10 = lerp(v010, v110, fx);
        double c01 = lerp(v001, v101, fx);
        double c11 = lerp(v011, v111, fx);
        return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
    }

    /** Reads the cell's corners as integers and its bounds; they become doubles only if a sample interpolates. */
    private void load(int x0, int y0, int z0) {
        cellX = x0;
        cellY = y0;
        cellZ = z0;
        int ax = xOffset[x0];
        int bx = xOffset[x0 < maxX ? x0 + 1 : x0];
        int ay = yOffset[y0];
        int by = yOffset[y0 < maxY ? y0 + 1 : y0];
        int az = zOffset[z0];
        int bz = zOffset[z0 < maxZ ? z0 + 1 : z0];
        int i00 = ay + az;
        int i10 = by + az;
        int i01 = ay + bz;
        int i11 = by + bz;
        a000 = voxel(i00 + ax);
        a100 = voxel(i00 + bx);
        a010 = voxel(i10 + ax);
        a110 = voxel(i10 + bx);
        a001 = voxel(i01 + ax);
        a101 = voxel(i01 + bx);
        a011 = voxel(i11 + ax);
        a111 = voxel(i11 + bx);
        cellConverted = false;
        int max = Math.max(Math.max(Math.max(a000, a100), Math.max(a010, a110)),
                Math.max(Math.max(a001, a101), Math.max(a011, a111)));
        cellMax = max;
        if (classifier != null) {
            int min = Math.min(Math.min(Math.min(a000, a100), Math.min(a010, a110)),
                    Math.min(Math.min(a001, a101), Math.min(a011, a111)));
            cellTransparent = classifier.transparent(min, max);
        }
    }

    private void convert() {
        v000 = a000;
        v100 = a100;
        v010 = a010;
        v110 = a110;
        v001 = a001;
        v101 = a101;
        v011 = a011;
        v111 = a111;
        cellConverted = true;
    }

    /** The unsigned voxel at a bricked index (the test is on a final field: perfectly predicted). */
    private int voxel(int i) {
        return bytes != null ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
