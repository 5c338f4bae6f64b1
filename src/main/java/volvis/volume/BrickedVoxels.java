package volvis.volume;

import java.util.stream.IntStream;

/**
 * A copy of a volume's voxels in 8×8×8 bricks (512 consecutive values per brick, x fastest inside), for
 * samplers whose neighbours along y and z are then 8 and 64 values apart instead of a row and a slice: a ray
 * touches a few cache lines per brick instead of one per row and slice. Voxel (x, y, z) is at
 * {@code xOffset[x] + yOffset[y] + zOffset[z]}: three small tables replace the multiply. Immutable.
 */
public final class BrickedVoxels {
    private static final int SIDE = 8;

    private final byte[] bytes;
    private final short[] shorts;
    private final int[] xOffset;
    private final int[] yOffset;
    private final int[] zOffset;

    private BrickedVoxels(byte[] bytes, short[] shorts, int[] xOffset, int[] yOffset, int[] zOffset) {
        this.bytes = bytes;
        this.shorts = shorts;
        this.xOffset = xOffset;
        this.yOffset = yOffset;
        this.zOffset = zOffset;
    }

    /** The bricked copy of {@code v}'s voxels (one parallel pass). */
    public static BrickedVoxels of(Volume v) {
        int bx = (v.dimX() + SIDE - 1) / SIDE;
        int by = (v.dimY() + SIDE - 1) / SIDE;
        int bz = (v.dimZ() + SIDE - 1) / SIDE;
        long size = (long) bx * by * bz * SIDE * SIDE * SIDE;
        if (size > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("volume too large to brick: " + v);
        }
        int[] xo = offsets(v.dimX(), 1, SIDE * SIDE * SIDE);
        int[] yo = offsets(v.dimY(), SIDE, SIDE * SIDE * SIDE * bx);
        int[] zo = offsets(v.dimZ(), SIDE * SIDE, SIDE * SIDE * SIDE * bx * by);
        byte[] b = v.rawBytes() != null ? new byte[(int) size] : null;
        short[] s = v.rawShorts() != null ? new short[(int) size] : null;
        IntStream.range(0, v.dimZ()).parallel().forEach(z -> {
            for (int y = 0; y < v.dimY(); y++) {
                int from = v.index(0, y, z);
                int base = yo[y] + zo[z];
                for (int x = 0; x < v.dimX(); x++) {
                    if (b != null) {
                        b[base + xo[x]] = v.rawBytes()[from + x];
                    } else {
                        s[base + xo[x]] = v.rawShorts()[from + x];
                    }
                }
            }
        });
        return new BrickedVoxels(b, s, xo, yo, zo);
    }

    /** The same addressing over the volume's own x-fastest arrays (no copy): for comparisons and tight memory. */
    public static BrickedVoxels linear(Volume v) {
        int[] xo = new int[v.dimX()];
        int[] yo = new int[v.dimY()];
        int[] zo = new int[v.dimZ()];
        for (int i = 0; i < xo.length; i++) {
            xo[i] = i;
        }
        for (int i = 0; i < yo.length; i++) {
            yo[i] = i * v.dimX();
        }
        for (int i = 0; i < zo.length; i++) {
            zo[i] = i * v.dimX() * v.dimY();
        }
        return new BrickedVoxels(v.rawBytes(), v.rawShorts(), xo, yo, zo);
    }

    private static int[] offsets(int dim, int inner, int brick) {
        int[] o = new int[dim];
        for (int i = 0; i < dim; i++) {
            o[i] = (i / SIDE) * brick + (i % SIDE) * inner;
        }
        return o;
    }

    /** Whether this is the volume's own x-fastest layout ({@link #linear}): voxel (x, y, z) at x + nx·(y + ny·z). */
    public boolean isLinear() {
        int nx = xOffset.length;
        int ny = yOffset.length;
        return (nx < 2 || xOffset[1] == 1) && (ny < 2 || yOffset[1] == nx)
                && (zOffset.length < 2 || zOffset[1] == nx * ny);
    }

    /** The bricked 8-bit values (read with {@code & 0xFF}), or null for 16-bit volumes. Do not modify. */
    public byte[] bytes() {
        return bytes;
    }

    /** The bricked 16-bit values (read with {@code & 0xFFFF}), or null for 8-bit volumes. Do not modify. */
    public short[] shorts() {
        return shorts;
    }

    /** Offsets per x index (length dimX); do not modify. */
    public int[] xOffsets() {
        return xOffset;
    }

    public int[] yOffsets() {
        return yOffset;
    }

    public int[] zOffsets() {
        return zOffset;
    }

    /** The value of voxel (x, y, z) (inside the grid). */
    public int value(int x, int y, int z) {
        int i = xOffset[x] + yOffset[y] + zOffset[z];
        return bytes != null ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }
}
