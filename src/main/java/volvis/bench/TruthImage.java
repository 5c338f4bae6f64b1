package volvis.bench;

/**
 * A ground-truth frame in linear RGB before output clamping: {@code rgb} holds 3 doubles per pixel,
 * row-major, top row first. For isosurfaces {@code normals} holds the analytic unit normal facing the
 * viewer (3 per pixel) and {@code hitDepth} the ray parameter of the hit, NaN where the ray misses;
 * both are null for other modes.
 */
public record TruthImage(int width, int height, double[] rgb, double[] normals, double[] hitDepth) {

    /** The 8-bit value SCENE.md's output rule gives channel {@code c} of pixel {@code p}, unrounded. */
    public double channel255(int p, int c) {
        double x = rgb[3 * p + c];
        return 255 * (x < 0 ? 0 : (x > 1 ? 1 : x));
    }

    /** The frame as 8-bit ARGB, round(255·clamp(x, 0, 1)) per channel. */
    public int[] toArgb() {
        int[] out = new int[width * height];
        for (int p = 0; p < out.length; p++) {
            int r = (int) Math.round(channel255(p, 0));
            int g = (int) Math.round(channel255(p, 1));
            int b = (int) Math.round(channel255(p, 2));
            out[p] = 0xFF000000 | (r << 16) | (g << 8) | b;
        }
        return out;
    }
}
