package volvis.volume;

/** Nearest-neighbour sampling: the voxel at floor(x + 0.5) on each axis, clamp-to-edge. */
public final class NearestSampler implements Sampler {
    private final Volume volume;

    public NearestSampler(Volume volume) {
        this.volume = volume;
    }

    @Override
    public double sample(double x, double y, double z) {
        return volume.valueClamped((int) Math.floor(x + 0.5), (int) Math.floor(y + 0.5), (int) Math.floor(z + 0.5));
    }

    @Override
    public Filter filter() {
        return Filter.NEAREST;
    }

    @Override
    public Volume volume() {
        return volume;
    }
}
