package volvis.volume;

/** The storage type of a volume's voxels. Both types are unsigned. */
public enum VoxelType {
    UINT8("uint8", 1, 255),
    UINT16("uint16", 2, 65535);

    private final String key;
    private final int bytesPerVoxel;
    private final int maxValue;

    VoxelType(String key, int bytesPerVoxel, int maxValue) {
        this.key = key;
        this.bytesPerVoxel = bytesPerVoxel;
        this.maxValue = maxValue;
    }

    /** The name used in file names, JSON and the CLI: {@code uint8} or {@code uint16}. */
    public String key() {
        return key;
    }

    public int bytesPerVoxel() {
        return bytesPerVoxel;
    }

    /** The largest value this type can hold. */
    public int maxValue() {
        return maxValue;
    }

    public static VoxelType fromKey(String key) {
        for (VoxelType t : values()) {
            if (t.key.equals(key)) {
                return t;
            }
        }
        throw new IllegalArgumentException("unknown voxel type " + UserText.quote(key) + " (expected uint8 or uint16)");
    }
}
