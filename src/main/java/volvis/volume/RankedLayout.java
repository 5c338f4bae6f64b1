package volvis.volume;

/**
 * One candidate layout of a headerless file with how rough the data looks under it: the mean difference
 * between neighbouring voxels along x, y and z, over the mean difference between voxels taken at random
 * (about 1 for noise, near 0 for smooth data read the right way). Lower is more plausible.
 */
public record RankedLayout(RawLayout layout, double roughness) {
    public RankedLayout {
        java.util.Objects.requireNonNull(layout, "layout");
    }
}
