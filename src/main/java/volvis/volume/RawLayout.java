package volvis.volume;

import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.Objects;

/** How the voxels of a headerless (or header-skipped) file are laid out. */
public record RawLayout(int[] dims, VoxelType type, ByteOrder byteOrder, long headerBytes) {
    public RawLayout {
        Volume.voxelCount(dims);
        dims = dims.clone();
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(byteOrder, "byteOrder");
        if (headerBytes < 0) {
            throw new IllegalArgumentException("header offset must be >= 0, got " + headerBytes);
        }
    }

    @Override
    public int[] dims() {
        return dims.clone();
    }

    /** Bytes the voxels take after the header. */
    public long payloadBytes() {
        return (long) dims[0] * dims[1] * dims[2] * type.bytesPerVoxel();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RawLayout r && Arrays.equals(dims, r.dims) && type == r.type
                && byteOrder.equals(r.byteOrder) && headerBytes == r.headerBytes;
    }

    @Override
    public int hashCode() {
        return Objects.hash(Arrays.hashCode(dims), type, byteOrder, headerBytes);
    }

    @Override
    public String toString() {
        return "RawLayout" + Arrays.toString(dims) + " " + type.key() + " " + byteOrder + " header " + headerBytes;
    }
}
