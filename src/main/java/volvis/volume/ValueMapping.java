package volvis.volume;

/**
 * How stored voxel values relate to the file's original values: {@code original = stored * scale + offset}.
 * Identity for integer data read as is; set by readers that rescale (float MetaImage, signed data).
 */
public record ValueMapping(double scale, double offset) {
    public static final ValueMapping IDENTITY = new ValueMapping(1, 0);

    public ValueMapping {
        if (!Double.isFinite(scale) || scale == 0 || !Double.isFinite(offset)) {
            throw new IllegalArgumentException("value mapping needs a finite non-zero scale and a finite offset");
        }
    }

    public double toOriginal(double stored) {
        return stored * scale + offset;
    }

    public boolean isIdentity() {
        return scale == 1 && offset == 0;
    }
}
