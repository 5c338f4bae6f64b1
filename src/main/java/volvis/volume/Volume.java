package volvis.volume;

import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;

/**
 * A regular 3-D grid of unsigned 8- or 16-bit voxels with a physical voxel size.
 *
 * <p>Voxel (x, y, z) is stored at index {@code x + X·(y + Y·z)} (x fastest) and sits at the physical
 * point (x·sx, y·sy, z·sz). Instances are immutable: the voxel array is never exposed for writing.
 * Derived data (min/max, histogram, gradients) is computed once, on first use, and cached.
 */
public final class Volume {
    /** The smallest and largest voxel size accepted along any axis (see {@link #spacingProblem}). */
    private static final double MIN_SPACING = 1e-9;
    private static final double MAX_SPACING = 1e9;

    private final String name;
    private final int dimX;
    private final int dimY;
    private final int dimZ;
    private final double[] spacing;
    private final VoxelType type;
    private final byte[] bytes;   // UINT8 storage, else null
    private final short[] shorts; // UINT16 storage, else null
    private final ValueMapping mapping;
    private final DerivedData derived;
    private final VoxelGrid grid;
    private final AnatomicalOrientation orientation; // null: the file does not say

    private Volume(String name, int[] dims, double[] spacing, VoxelType type, byte[] bytes, short[] shorts,
                   ValueMapping mapping, DerivedData derived) {
        this(name, dims, spacing, type, bytes, shorts, mapping, derived, null);
    }

    private Volume(String name, int[] dims, double[] spacing, VoxelType type, byte[] bytes, short[] shorts,
                   ValueMapping mapping, DerivedData derived, AnatomicalOrientation orientation) {
        this.name = Objects.requireNonNull(name, "name");
        this.dimX = dims[0];
        this.dimY = dims[1];
        this.dimZ = dims[2];
        this.spacing = spacing.clone();
        this.type = type;
        this.bytes = bytes;
        this.shorts = shorts;
        this.mapping = Objects.requireNonNull(mapping, "mapping");
        this.derived = derived != null ? derived : new DerivedData();
        this.grid = new VoxelGrid(dimX, dimY, dimZ);
        this.orientation = orientation;
    }

    /** The addressing of the voxels and the clamp-to-edge rule of every filter. */
    public VoxelGrid grid() {
        return grid;
    }

    /** An 8-bit volume over {@code data} (taken, not copied: the caller must not change it afterwards). */
    public static Volume ofBytes(String name, int[] dims, double[] spacing, byte[] data) {
        checkShape(dims, spacing, data.length);
        return new Volume(name, dims, spacing, VoxelType.UINT8, data, null, ValueMapping.IDENTITY, null);
    }

    /** A 16-bit unsigned volume over {@code data} (taken, not copied); each short is read as 0..65535. */
    public static Volume ofShorts(String name, int[] dims, double[] spacing, short[] data) {
        checkShape(dims, spacing, data.length);
        return new Volume(name, dims, spacing, VoxelType.UINT16, null, data, ValueMapping.IDENTITY, null);
    }

    /** Checks dims and spacing; returns the voxel count. Dims must be ≥ 1 and their product fit an int array. */
    public static int voxelCount(int[] dims) {
        if (dims == null || dims.length != 3) {
            throw new IllegalArgumentException("dims must have three entries");
        }
        long n = 1;
        for (int d : dims) {
            if (d < 1) {
                throw new IllegalArgumentException("dims must be at least 1, got " + Arrays.toString(dims));
            }
            n *= d;
            if (n > Integer.MAX_VALUE - 8) {
                throw new IllegalArgumentException("dims " + Arrays.toString(dims) + " exceed the largest supported volume ("
                        + (Integer.MAX_VALUE - 8) + " voxels)");
            }
        }
        return (int) n;
    }

    private static void checkShape(int[] dims, double[] spacing, int length) {
        int n = voxelCount(dims);
        if (n != length) {
            throw new IllegalArgumentException("dims " + Arrays.toString(dims) + " need " + n + " voxels, data has " + length);
        }
        checkSpacing(spacing);
    }

    private static void checkSpacing(double[] spacing) {
        if (spacing == null || spacing.length != 3) {
            throw new IllegalArgumentException("spacing must have three entries");
        }
        for (double s : spacing) {
            String problem = spacingProblem(s);
            if (problem != null) {
                throw new IllegalArgumentException("spacing " + Arrays.toString(spacing) + ": " + problem);
            }
        }
    }

    /**
     * Why {@code s} cannot be a voxel size, or null when it can: it must lie in
     * [{@link #MIN_SPACING}, {@link #MAX_SPACING}]. The bounds keep every box extent, diagonal and gradient
     * of a volume of up to 2³¹ voxels finite and normal in float and double; they span nanometres to
     * thousands of kilometres in one unit, so no real data set is refused.
     */
    public static String spacingProblem(double s) {
        if (s >= MIN_SPACING && s <= MAX_SPACING) {
            return null;
        }
        return "expected a positive voxel size from 1e-9 to 1e9, got " + UserText.number(s);
    }

    /** The same voxels with another physical voxel size (shares the data and the cached derived data). */
    public Volume withSpacing(double[] newSpacing) {
        checkSpacing(newSpacing);
        if (Arrays.equals(newSpacing, spacing)) {
            return this;
        }
        // Gradients depend on spacing, so only the spacing-free caches are shared.
        return new Volume(name, dims(), newSpacing, type, bytes, shorts, mapping, derived.forOtherSpacing(), orientation);
    }

    /** The same volume recording how stored values map to the file's original values. */
    public Volume withMapping(ValueMapping newMapping) {
        return new Volume(name, dims(), spacing, type, bytes, shorts, newMapping, derived, orientation);
    }

    /** The same volume with the patient orientation its file states (null: unknown); shares everything else. */
    public Volume withOrientation(AnatomicalOrientation newOrientation) {
        return Objects.equals(newOrientation, orientation) ? this
                : new Volume(name, dims(), spacing, type, bytes, shorts, mapping, derived, newOrientation);
    }

    /** Where the patient lies along the data's axes, as the file says; null when it does not. */
    public AnatomicalOrientation orientation() {
        return orientation;
    }

    public String name() {
        return name;
    }

    public int dimX() {
        return dimX;
    }

    public int dimY() {
        return dimY;
    }

    public int dimZ() {
        return dimZ;
    }

    /** A copy of the dimensions {X, Y, Z}. */
    public int[] dims() {
        return new int[] {dimX, dimY, dimZ};
    }

    public int voxelCount() {
        return dimX * dimY * dimZ;
    }

    /** A copy of the physical voxel size {sx, sy, sz}. */
    public double[] spacing() {
        return spacing.clone();
    }

    public double spacing(int axis) {
        return spacing[axis];
    }

    public VoxelType type() {
        return type;
    }

    public ValueMapping mapping() {
        return mapping;
    }

    /** The linear index of voxel (x, y, z); no bounds check. */
    public int index(int x, int y, int z) {
        return x + dimX * (y + dimY * z);
    }

    /** The stored (unsigned) value at a linear index. */
    public int value(int index) {
        return bytes != null ? bytes[index] & 0xFF : shorts[index] & 0xFFFF;
    }

    /** The stored (unsigned) value of voxel (x, y, z); the coordinates must lie inside the grid. */
    public int value(int x, int y, int z) {
        return value(x + dimX * (y + dimY * z));
    }

    /** The value of voxel (x, y, z) with each coordinate clamped to the grid (clamp-to-edge). */
    public int valueClamped(int x, int y, int z) {
        x = x < 0 ? 0 : (x >= dimX ? dimX - 1 : x);
        y = y < 0 ? 0 : (y >= dimY ? dimY - 1 : y);
        z = z < 0 ? 0 : (z >= dimZ ? dimZ - 1 : z);
        return value(x + dimX * (y + dimY * z));
    }

    /** Skeleton-compatible accessor: the value of voxel (x, y, z). */
    public short getVoxel(int x, int y, int z) {
        return (short) value(x, y, z);
    }

    /** A copy of the voxels as unsigned ints, in storage order. */
    public int[] toIntArray() {
        int[] out = new int[voxelCount()];
        for (int i = 0; i < out.length; i++) {
            out[i] = value(i);
        }
        return out;
    }

    /** The raw 8-bit data for fast paths (do not modify), or null for 16-bit volumes. */
    public byte[] rawBytes() {
        return bytes;
    }

    /** The raw 16-bit data for fast paths (do not modify; read with {@code & 0xFFFF}), or null for 8-bit volumes. */
    public short[] rawShorts() {
        return shorts;
    }

    /** The smallest stored value (computed once). */
    public int min() {
        return derived.voxels.range(this)[0];
    }

    /** The largest stored value (computed once). */
    public int max() {
        return derived.voxels.range(this)[1];
    }

    /**
     * A histogram of the stored values with one bin per value from 0 to {@link #max()}
     * (length {@code max() + 1}); computed once. Do not modify the returned array.
     */
    public long[] histogram() {
        return derived.voxels.histogram(this);
    }

    /** The gradient field of this volume in physical units, computed on first use and cached. */
    public GradientVolume gradients() {
        return derived.gradients(this);
    }

    /**
     * The min/max table over bricks for points sampled with {@code filter} (empty-space skipping), built on
     * first use and cached; independent of the spacing, so volumes made by {@link #withSpacing} share it.
     */
    public BrickMinMax bricks(Filter filter) {
        return derived.voxels.bricks(this, BrickMinMax.padFor(filter));
    }

    /**
     * The largest corner of every trilinear cell ({@link CellMaxima}), built on first use and cached; independent of
     * the spacing, like the bricks.
     */
    public CellMaxima cellMaxima() {
        return derived.voxels.cellMaxima(this);
    }

    /**
     * The smallest and largest corner of every trilinear cell of an 8-bit volume ({@link CellRanges}), built on
     * first use and cached; independent of the spacing. Throws for a 16-bit volume.
     */
    public CellRanges cellRanges() {
        return derived.voxels.cellRanges(this);
    }

    /** Whether the gradients have been computed already (for tests of laziness and for progress display). */
    public boolean hasGradients() {
        return derived.hasGradients();
    }

    /** Physical extent of the box along an axis: (dim - 1) · spacing. */
    public double extent(int axis) {
        int d = axis == 0 ? dimX : axis == 1 ? dimY : dimZ;
        return (d - 1) * spacing[axis];
    }

    @Override
    public String toString() {
        return name + " " + dimX + "x" + dimY + "x" + dimZ + " " + type.key() + " spacing " + Arrays.toString(spacing);
    }

    /** Lazily computed, cached data derived from one voxel array and spacing; thread-safe. */
    private static final class DerivedData {
        /** What depends on the voxels alone, shared by every spacing of them. */
        private final VoxelData voxels;
        private final Lazy<GradientVolume> gradients = new Lazy<>();

        DerivedData() {
            this(new VoxelData());
        }

        private DerivedData(VoxelData voxels) {
            this.voxels = voxels;
        }

        /**
         * A cache for the same voxels at another spacing: it shares their statistics, bricks and cell tables
         * (whichever volume computes one first, the others see it); the gradients are its own.
         */
        DerivedData forOtherSpacing() {
            return new DerivedData(voxels);
        }

        GradientVolume gradients(Volume v) {
            return gradients.get(v, GradientVolume::compute);
        }

        boolean hasGradients() {
            return gradients.isComputed();
        }
    }

    /** The cached data that depends on the voxel values alone (not on the spacing); thread-safe. */
    private static final class VoxelData {
        private final Lazy<int[]> range = new Lazy<>();
        private final Lazy<long[]> histogram = new Lazy<>();
        private final Lazy<CellMaxima> cellMaxima = new Lazy<>();
        private final Lazy<CellRanges> cellRanges = new Lazy<>();
        /** By padding (0 or 1). */
        private final List<Lazy<BrickMinMax>> bricks = List.of(new Lazy<>(), new Lazy<>());

        BrickMinMax bricks(Volume v, int pad) {
            return bricks.get(pad).get(v, w -> BrickMinMax.compute(w, pad));
        }

        int[] range(Volume v) {
            return range.get(v, Volume::computeRange);
        }

        long[] histogram(Volume v) {
            return histogram.get(v, Volume::computeHistogram);
        }

        CellMaxima cellMaxima(Volume v) {
            return cellMaxima.get(v, CellMaxima::compute);
        }

        CellRanges cellRanges(Volume v) {
            return cellRanges.get(v, CellRanges::compute);
        }
    }

    /**
     * A value computed from a volume on first use, once, by the first thread that asks (the others wait for it,
     * each value under its own lock, so one slow table does not hold up another); thread-safe.
     */
    private static final class Lazy<T> {
        private volatile T value;

        T get(Volume v, Function<Volume, T> compute) {
            T t = value;
            if (t == null) {
                synchronized (this) {
                    if (value == null) {
                        value = compute.apply(v);
                    }
                    t = value;
                }
            }
            return t;
        }

        boolean isComputed() {
            return value != null;
        }
    }

    private static int[] computeRange(Volume v) {
        int min = Integer.MAX_VALUE;
        int max = Integer.MIN_VALUE;
        int n = v.voxelCount();
        for (int i = 0; i < n; i++) {
            int s = v.value(i);
            if (s < min) {
                min = s;
            }
            if (s > max) {
                max = s;
            }
        }
        return new int[] {min, max};
    }

    private static long[] computeHistogram(Volume v) {
        int max = v.max();
        long[] h = new long[max + 1];
        int n = v.voxelCount();
        for (int i = 0; i < n; i++) {
            h[v.value(i)]++;
        }
        return h;
    }
}
