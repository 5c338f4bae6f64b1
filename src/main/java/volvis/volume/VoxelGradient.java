package volvis.volume;

/** The gradient at one voxel, in value units per physical unit, with its length (the skeleton's value class). */
public record VoxelGradient(float x, float y, float z, float mag) {
    public static final VoxelGradient ZERO = new VoxelGradient(0, 0, 0, 0);

    public static VoxelGradient of(float x, float y, float z) {
        return new VoxelGradient(x, y, z, (float) Math.sqrt((double) x * x + (double) y * y + (double) z * z));
    }
}
