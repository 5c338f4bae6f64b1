package volvis.render;

import volvis.volume.BrickedVoxels;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * The frame's sampler behind one final class, so that the per-sample call is monomorphic and inlined:
 * trilinear and nearest over the bricked 8- or 16-bit voxels ({@link BrickedVoxels}: the eight neighbours
 * of a point mostly share a few cache lines) are done here directly, with the same arithmetic as
 * {@link volvis.volume.TrilinearSampler} and {@link volvis.volume.NearestSampler}; every other filter goes
 * through the volume's {@link Sampler}. The switch is on a final field, so it is predicted perfectly.
 * Immutable and thread-safe.
 */
final class VoxelSampler {
    private static final int GENERIC = 0;
    private static final int FAST_TRILINEAR = 1;
    private static final int FAST_NEAREST = 2;

    private final Sampler sampler;
    private final int kind;
    private final BrickedVoxels bricked;
    private final byte[] bytes;
    private final short[] shorts;
    private final int[] xOffset;
    private final int[] yOffset;
    private final int[] zOffset;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    private final int lastX;
    private final int lastY;
    private final int lastZ;

    /** @param bricked the volume's voxels in bricks, for the trilinear and nearest paths (null: generic only) */
    VoxelSampler(Filter filter, Volume volume, BrickedVoxels bricked) {
        this.sampler = Sampler.of(filter, volume);
        this.bricked = bricked;
        this.bytes = bricked == null ? null : bricked.bytes();
        this.shorts = bricked == null ? null : bricked.shorts();
        this.xOffset = bricked == null ? null : bricked.xOffsets();
        this.yOffset = bricked == null ? null : bricked.yOffsets();
        this.zOffset = bricked == null ? null : bricked.zOffsets();
        this.kind = bricked == null ? GENERIC : switch (filter) {
            case TRILINEAR -> FAST_TRILINEAR;
            case NEAREST -> FAST_NEAREST;
            default -> GENERIC;
        };
        this.maxX = volume.dimX() - 1;
        this.maxY = volume.dimY() - 1;
        this.maxZ = volume.dimZ() - 1;
        this.lastX = Math.max(maxX - 1, 0);
        this.lastY = Math.max(maxY - 1, 0);
        this.lastZ = Math.max(maxZ - 1, 0);
    }

    /** A per-thread cursor over this sampler (same values; caches the current cell for the trilinear paths). */
    VoxelCursor cursor() {
        return kind == FAST_TRILINEAR
                ? new VoxelCursor(this, bytes, shorts, xOffset, yOffset, zOffset, maxX, maxY, maxZ)
                : new VoxelCursor(this);
    }

    /** The voxels the fast trilinear path reads, or null when this sampler has no such path. */
    BrickedVoxels trilinearVoxels() {
        return kind == FAST_TRILINEAR ? bricked : null;
    }

    /** Whether the scene's filter uses the bricked voxels. */
    static boolean usesBricks(Filter filter) {
        return filter == Filter.TRILINEAR || filter == Filter.NEAREST;
    }

    /** The value at voxel coordinates (x, y, z), as the scene's filter defines it. */
    double sample(double x, double y, double z) {
        return switch (kind) {
            case FAST_TRILINEAR -> trilinear(x, y, z);
            case FAST_NEAREST -> voxel(nearest(x, y, z));
            default -> sampler.sample(x, y, z);
        };
    }

    private double trilinear(double x, double y, double z) {
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        // on the far face: fraction 1 of the last cell, as TrilinearSampler does (identical rounding)
        int x0 = Math.min((int) x, lastX);
        int y0 = Math.min((int) y, lastY);
        int z0 = Math.min((int) z, lastZ);
        double fx = x - x0;
        double fy = y - y0;
        double fz = z - z0;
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
        double c00 = lerp(voxel(i00 + ax), voxel(i00 + bx), fx);
        double c10 = lerp(voxel(i10 + ax), voxel(i10 + bx), fx);
        double c01 = lerp(voxel(i01 + ax), voxel(i01 + bx), fx);
        double c11 = lerp(voxel(i11 + ax), voxel(i11 + bx), fx);
        return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
    }

    /** The unsigned voxel at a bricked index (the test is on a final field: perfectly predicted). */
    private int voxel(int i) {
        return bytes != null ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }

    /** The bricked index of the nearest voxel, floor(x + 0.5) per axis, clamp-to-edge. */
    private int nearest(double x, double y, double z) {
        int ix = (int) Math.floor(x + 0.5);
        int iy = (int) Math.floor(y + 0.5);
        int iz = (int) Math.floor(z + 0.5);
        ix = ix < 0 ? 0 : (ix > maxX ? maxX : ix);
        iy = iy < 0 ? 0 : (iy > maxY ? maxY : iy);
        iz = iz < 0 ? 0 : (iz > maxZ ? maxZ : iz);
        return xOffset[ix] + yOffset[iy] + zOffset[iz];
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
