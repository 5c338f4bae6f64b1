package volvis.volume;

import java.nio.ByteBuffer;

/**
 * The sample types a file may store. {@link #UINT8} and {@link #UINT16} are kept as they are; every
 * other type is mapped onto 8 or 16 unsigned bits by {@link VoxelDecoder}, which records the mapping.
 */
enum ElementType {
    UINT8(1, "uint8"),
    INT8(1, "int8"),
    UINT16(2, "uint16"),
    INT16(2, "int16"),
    UINT32(4, "uint32"),
    INT32(4, "int32"),
    FLOAT32(4, "float32"),
    FLOAT64(8, "float64");

    private final int bytes;
    private final String label;

    ElementType(int bytes, String label) {
        this.bytes = bytes;
        this.label = label;
    }

    int bytes() {
        return bytes;
    }

    String label() {
        return label;
    }

    /** The storage type the samples end up in: 8-bit sources stay 8-bit, all others become 16-bit. */
    VoxelType target() {
        return bytes == 1 ? VoxelType.UINT8 : VoxelType.UINT16;
    }

    /** Decodes {@code count} samples from the buffer's position into {@code out} (the buffer's order applies). */
    void decode(ByteBuffer in, double[] out, int count) {
        switch (this) {
            case UINT8 -> { for (int i = 0; i < count; i++) out[i] = in.get() & 0xFF; }
            case INT8 -> { for (int i = 0; i < count; i++) out[i] = in.get(); }
            case UINT16 -> { for (int i = 0; i < count; i++) out[i] = in.getShort() & 0xFFFF; }
            case INT16 -> { for (int i = 0; i < count; i++) out[i] = in.getShort(); }
            case UINT32 -> { for (int i = 0; i < count; i++) out[i] = in.getInt() & 0xFFFFFFFFL; }
            case INT32 -> { for (int i = 0; i < count; i++) out[i] = in.getInt(); }
            case FLOAT32 -> { for (int i = 0; i < count; i++) out[i] = in.getFloat(); }
            case FLOAT64 -> { for (int i = 0; i < count; i++) out[i] = in.getDouble(); }
            default -> throw new AssertionError(this);
        }
    }
}
