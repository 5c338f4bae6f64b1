package volvis.render.reference;

/** A rendered image as unclamped linear RGB doubles, row-major, top row first, plus its 8-bit form. */
public record ReferenceImage(int width, int height, double[] rgb) {

    public ReferenceImage {
        if (rgb.length != 3 * width * height) {
            throw new IllegalArgumentException("rgb needs 3·" + width + "·" + height + " entries, has " + rgb.length);
        }
    }

    /** Channel c (0 = r, 1 = g, 2 = b) of pixel (px, py), unclamped. */
    public double channel(int px, int py, int c) {
        return rgb[3 * (py * width + px) + c];
    }

    /** SCENE.md's output: round(255 · clamp(x, 0, 1)). A NaN is a bug in the reference and throws. */
    public static int toByte(double x) {
        if (Double.isNaN(x)) {
            throw new IllegalStateException("the reference produced NaN");
        }
        return (int) Math.round(255 * Math.max(0, Math.min(1, x)));
    }

    /** Opaque ARGB pixels in the layout {@code RaycastRenderer.render} returns. */
    public int[] toArgb() {
        int[] out = new int[width * height];
        for (int p = 0; p < out.length; p++) {
            out[p] = 0xFF000000 | toByte(rgb[3 * p]) << 16 | toByte(rgb[3 * p + 1]) << 8 | toByte(rgb[3 * p + 2]);
        }
        return out;
    }
}
