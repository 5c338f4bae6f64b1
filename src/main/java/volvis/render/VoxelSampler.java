package volvis.render;

import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * The frame's sampler behind one final class, so that the per-sample call is monomorphic and inlined:
 * trilinear and nearest over raw 8- or 16-bit voxels are done here directly (the same arithmetic as
 * {@link volvis.volume.TrilinearSampler} and {@link volvis.volume.NearestSampler}), every other filter
 * goes through the volume's {@link Sampler}. The switch is on a final field, so it is predicted perfectly.
 * Immutable and thread-safe.
 */
final class VoxelSampler {
    private static final int GENERIC = 0;
    private static final int TRILINEAR_8 = 1;
    private static final int TRILINEAR_16 = 2;
    private static final int NEAREST_8 = 3;
    private static final int NEAREST_16 = 4;

    private final Sampler sampler;
    private final int kind;
    private final byte[] bytes;
    private final short[] shorts;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    private final int strideY;
    private final int strideZ;

    VoxelSampler(Filter filter, Volume volume) {
        this.sampler = Sampler.of(filter, volume);
        this.bytes = volume.rawBytes();
        this.shorts = volume.rawShorts();
        boolean eight = bytes != null;
        this.kind = switch (filter) {
            case TRILINEAR -> eight ? TRILINEAR_8 : TRILINEAR_16;
            case NEAREST -> eight ? NEAREST_8 : NEAREST_16;
            default -> GENERIC;
        };
        this.maxX = volume.dimX() - 1;
        this.maxY = volume.dimY() - 1;
        this.maxZ = volume.dimZ() - 1;
        this.strideY = volume.dimX();
        this.strideZ = volume.dimX() * volume.dimY();
    }

    Sampler sampler() {
        return sampler;
    }

    /** The value at voxel coordinates (x, y, z), as the scene's filter defines it. */
    double sample(double x, double y, double z) {
        return switch (kind) {
            case TRILINEAR_8, TRILINEAR_16 -> trilinear(x, y, z);
            case NEAREST_8, NEAREST_16 -> nearest(x, y, z);
            default -> sampler.sample(x, y, z);
        };
    }

    private int voxel(int i) {
        return kind == TRILINEAR_8 || kind == NEAREST_8 ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }

    private double trilinear(double x, double y, double z) {
        x = x < 0 ? 0 : (x > maxX ? maxX : x);
        y = y < 0 ? 0 : (y > maxY ? maxY : y);
        z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
        int x0 = (int) x;
        int y0 = (int) y;
        int z0 = (int) z;
        double fx = x - x0;
        double fy = y - y0;
        double fz = z - z0;
        int ox = x0 < maxX ? 1 : 0;
        int oy = y0 < maxY ? strideY : 0;
        int oz = z0 < maxZ ? strideZ : 0;
        int i = x0 + strideY * y0 + strideZ * z0;
        double c00 = lerp(voxel(i), voxel(i + ox), fx);
        double c10 = lerp(voxel(i + oy), voxel(i + oy + ox), fx);
        double c01 = lerp(voxel(i + oz), voxel(i + oz + ox), fx);
        double c11 = lerp(voxel(i + oz + oy), voxel(i + oz + oy + ox), fx);
        return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
    }

    private double nearest(double x, double y, double z) {
        int ix = (int) Math.floor(x + 0.5);
        int iy = (int) Math.floor(y + 0.5);
        int iz = (int) Math.floor(z + 0.5);
        ix = ix < 0 ? 0 : (ix > maxX ? maxX : ix);
        iy = iy < 0 ? 0 : (iy > maxY ? maxY : iy);
        iz = iz < 0 ? 0 : (iz > maxZ ? maxZ : iz);
        return voxel(ix + strideY * iy + strideZ * iz);
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
