package volvis.volume;

import java.util.stream.IntStream;

/**
 * The smallest and largest voxel value a filter can read for a point in each brick: the volume's cells
 * are grouped into bricks of {@link #SIDE}³ (brick b along an axis holds the points whose cell index
 * floor(x) lies in [SIDE·b, SIDE·b + SIDE − 1]; the last cell index dim − 1 belongs to the last brick), and
 * each brick records the range over voxels [SIDE·b − pad, SIDE·b + SIDE + pad] (clamped to the grid).
 * With pad = 0 that covers nearest (floor(x + 0.5) ≤ floor(x) + 1) and trilinear (floor(x), floor(x) + 1);
 * with pad = 1 the 4×4×4 cubic kernels. Each brick also keeps a coarse histogram of those voxels
 * ({@link #BINS} equal bins over its own [min, max]), for guesses of how much of a brick a classification
 * shows. Built in one parallel pass; obtain it through {@link Volume#bricks(Filter)}, which builds it once
 * per volume and padding.
 */
public final class BrickMinMax {
    /** Brick side in cells (a power of two: the brick of a cell is a shift). */
    public static final int SIDE = 8;
    public static final int SHIFT = 3;
    /** Histogram bins per brick. */
    public static final int BINS = 8;

    private final int bricksX;
    private final int bricksY;
    private final int bricksZ;
    private final int pad;
    private final int[] min;
    private final int[] max;
    private final short[] histogram; // BINS counts per brick

    private BrickMinMax(int bricksX, int bricksY, int bricksZ, int pad, int[] min, int[] max, short[] histogram) {
        this.histogram = histogram;
        this.bricksX = bricksX;
        this.bricksY = bricksY;
        this.bricksZ = bricksZ;
        this.pad = pad;
        this.min = min;
        this.max = max;
    }

    /** The padding (in voxels beyond the brick's own cells and their upper corner) a filter needs. */
    public static int padFor(Filter filter) {
        return filter.support() >= 2 ? 1 : 0;
    }

    /** Computes the table for {@code v} with {@code pad} extra voxels on each side of every brick. */
    public static BrickMinMax compute(Volume v, int pad) {
        if (pad < 0) {
            throw new IllegalArgumentException("brick padding must be >= 0, got " + pad);
        }
        int nx = bricks(v.dimX());
        int ny = bricks(v.dimY());
        int nz = bricks(v.dimZ());
        int[] min = new int[nx * ny * nz];
        int[] max = new int[nx * ny * nz];
        short[] histogram = new short[BINS * nx * ny * nz];
        IntStream.range(0, nz).parallel().forEach(bz -> {
            for (int by = 0; by < ny; by++) {
                for (int bx = 0; bx < nx; bx++) {
                    int lo = Integer.MAX_VALUE;
                    int hi = Integer.MIN_VALUE;
                    int x0 = Math.max(bx * SIDE - pad, 0);
                    int x1 = Math.min(bx * SIDE + SIDE + pad, v.dimX() - 1);
                    int y0 = Math.max(by * SIDE - pad, 0);
                    int y1 = Math.min(by * SIDE + SIDE + pad, v.dimY() - 1);
                    int z0 = Math.max(bz * SIDE - pad, 0);
                    int z1 = Math.min(bz * SIDE + SIDE + pad, v.dimZ() - 1);
                    for (int z = z0; z <= z1; z++) {
                        for (int y = y0; y <= y1; y++) {
                            int row = v.index(0, y, z);
                            for (int x = x0; x <= x1; x++) {
                                int s = v.value(row + x);
                                lo = Math.min(lo, s);
                                hi = Math.max(hi, s);
                            }
                        }
                    }
                    int b = bx + nx * (by + ny * bz);
                    min[b] = lo;
                    max[b] = hi;
                    long range = (long) hi - lo + 1;
                    for (int z = z0; z <= z1; z++) {
                        for (int y = y0; y <= y1; y++) {
                            int row = v.index(0, y, z);
                            for (int x = x0; x <= x1; x++) {
                                histogram[BINS * b + (int) ((v.value(row + x) - lo) * (long) BINS / range)]++;
                            }
                        }
                    }
                }
            }
        });
        return new BrickMinMax(nx, ny, nz, pad, min, max, histogram);
    }

    /** Bricks along an axis of {@code dim} voxels: cell indices 0 … dim − 1 (the last one at the border). */
    static int bricks(int dim) {
        return ((dim - 1) >> SHIFT) + 1;
    }

    public int bricksX() {
        return bricksX;
    }

    public int bricksY() {
        return bricksY;
    }

    public int bricksZ() {
        return bricksZ;
    }

    public int count() {
        return min.length;
    }

    public int pad() {
        return pad;
    }

    /** The linear index of brick (bx, by, bz). */
    public int index(int bx, int by, int bz) {
        return bx + bricksX * (by + bricksY * bz);
    }

    /** The smallest voxel value read for points in brick {@code b}. */
    public int min(int b) {
        return min[b];
    }

    /** The largest voxel value read for points in brick {@code b}. */
    public int max(int b) {
        return max[b];
    }

    /**
     * How many of the voxels read for brick {@code b} fall in histogram bin {@code bin}: values v with
     * floor((v − min)·BINS / (max − min + 1)) = bin. At most 10³ voxels per brick, so a short holds it.
     */
    public int binCount(int b, int bin) {
        return histogram[BINS * b + bin];
    }
}
