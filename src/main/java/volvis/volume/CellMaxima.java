package volvis.volume;

/**
 * The largest of the eight corner voxels of every trilinear cell: a cell's lower corner runs over
 * 0 … dim − 2 per axis (0 along an axis of one voxel, whose upper corner is then the same voxel), its upper
 * corner is the lower one plus one. No trilinear value inside a cell exceeds this, so a maximum search may
 * skip a cell by reading one number instead of eight. Stored unsigned in 16 bits, two bytes per cell (the
 * renderer's MIP takes an 8-bit volume's maxima from its {@link CellRanges} instead, which composite uses as
 * well); built in one parallel pass; obtain it through {@link Volume#cellMaxima()}.
 */
public final class CellMaxima {
    private final short[] maxima;
    private final int strideY;
    private final int strideZ;

    private CellMaxima(short[] maxima, int strideY, int strideZ) {
        this.maxima = maxima;
        this.strideY = strideY;
        this.strideZ = strideZ;
    }

    /** Computes the table for {@code v} (the corner pass of {@link CellRanges}, maxima only). */
    public static CellMaxima compute(Volume v) {
        int nx = Math.max(v.dimX() - 1, 1);
        int ny = Math.max(v.dimY() - 1, 1);
        int nz = Math.max(v.dimZ() - 1, 1);
        short[] maxima = new short[nx * ny * nz];
        int last = v.dimX() - 1;
        CellRanges.cornerColumns(v, ny, nz, false, (y, z, low, high) -> {
            int row = nx * (y + ny * z);
            for (int x = 0; x < nx; x++) {
                maxima[row + x] = (short) Math.max(high[x], high[Math.min(x + 1, last)]);
            }
        });
        return new CellMaxima(maxima, nx, nx * ny);
    }

    /** The largest corner of the cell whose lower corner is (x0, y0, z0). */
    public int at(int x0, int y0, int z0) {
        return maxima[x0 + strideY * y0 + strideZ * z0] & 0xFFFF;
    }

    /** The table itself, unsigned 16-bit, cell (x0, y0, z0) at x0 + {@link #strideY()}·y0 + {@link #strideZ()}·z0 (read only). */
    public short[] raw() {
        return maxima;
    }

    public int strideY() {
        return strideY;
    }

    public int strideZ() {
        return strideZ;
    }
}
