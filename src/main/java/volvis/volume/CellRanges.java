package volvis.volume;

import java.util.stream.IntStream;

/**
 * For an 8-bit volume, the smallest and largest of the eight corner voxels of every trilinear cell, packed
 * as min | max << 8 in one short at the index of the cell's lower corner in the volume's x-fastest layout
 * (upper corners clamped to the grid, so every voxel has an entry). A classification that is transparent on
 * a cell's [min, max] is transparent on every trilinear value in it, so a ray may skip the cell by reading
 * one number instead of eight. Two bytes a voxel; built in one parallel pass; obtain it through
 * {@link Volume#cellRanges()}.
 */
public final class CellRanges {
    private final short[] ranges;
    private final int strideY;
    private final int strideZ;

    private CellRanges(short[] ranges, int strideY, int strideZ) {
        this.ranges = ranges;
        this.strideY = strideY;
        this.strideZ = strideZ;
    }

    /** Computes the table for the 8-bit volume {@code v}. */
    public static CellRanges compute(Volume v) {
        if (v.rawBytes() == null) {
            throw new IllegalArgumentException("cell ranges are packed for 8-bit volumes only, not " + v);
        }
        int dimX = v.dimX();
        int dimY = v.dimY();
        short[] ranges = new short[dimX * dimY * v.dimZ()];
        cornerColumns(v, dimY, v.dimZ(), true, (y, z, low, high) -> {
            int row = dimX * (y + dimY * z);
            for (int x = 0; x < dimX; x++) {
                int next = Math.min(x + 1, dimX - 1);
                ranges[row + x] = (short) (Math.min(low[x], low[next]) | Math.max(high[x], high[next]) << 8);
            }
        });
        return new CellRanges(ranges, dimX, dimX * dimY);
    }

    /** One row of cells for {@link #cornerColumns}: per x, the smallest (if asked for) and largest of its four voxels. */
    interface CornerRow {
        void accept(int y, int z, int[] low, int[] high);
    }

    /**
     * For the cell rows y = 0 … rows − 1 of the slabs z = 0 … slabs − 1 (slabs in parallel), per x = 0 … dimX − 1
     * the smallest ({@code low}, only with {@code minima}, else null) and largest ({@code high}) of the four
     * voxels (x, y|y + 1, z|z + 1), clamped to the grid; a cell's eight corners are those of x and x + 1 (the
     * caller takes that step as it stores the row). The arrays are the row's only until {@code row} returns.
     */
    static void cornerColumns(Volume v, int rows, int slabs, boolean minima, CornerRow row) {
        int dimX = v.dimX();
        int dimY = v.dimY();
        int dimZ = v.dimZ();
        IntStream.range(0, slabs).parallel().forEach(z -> {
            int[] low = minima ? new int[dimX] : null;
            int[] high = new int[dimX];
            int z0 = z * dimX * dimY;
            int z1 = Math.min(z + 1, dimZ - 1) * dimX * dimY;
            for (int y = 0; y < rows; y++) {
                int y0 = y * dimX;
                int y1 = Math.min(y + 1, dimY - 1) * dimX;
                for (int x = 0; x < dimX; x++) {
                    int a = v.value(x + y0 + z0);
                    int b = v.value(x + y1 + z0);
                    int c = v.value(x + y0 + z1);
                    int d = v.value(x + y1 + z1);
                    high[x] = Math.max(Math.max(a, b), Math.max(c, d));
                    if (minima) {
                        low[x] = Math.min(Math.min(a, b), Math.min(c, d));
                    }
                }
                row.accept(y, z, low, high);
            }
        });
    }

    /** The packed range of the cell whose lower corner has layout index i: see {@link #min} and {@link #max}. */
    public int at(int i) {
        return ranges[i];
    }

    public static int min(int packed) {
        return packed & 0xFF;
    }

    public static int max(int packed) {
        return (packed >> 8) & 0xFF;
    }

    /** The table itself (read only): cell (x0, y0, z0) at x0 + {@link #strideY()}·y0 + {@link #strideZ()}·z0, the voxel layout. */
    public short[] raw() {
        return ranges;
    }

    public int strideY() {
        return strideY;
    }

    public int strideZ() {
        return strideZ;
    }
}
