package volvis.render;

/**
 * Interactive frames: turns one ray per k×k block (colours at the block centres) into the full image,
 * either filling each block with its ray's colour or interpolating bilinearly between block centres
 * (clamped at the image border).
 */
final class BlockUpsampler {
    private BlockUpsampler() {
    }

    /** ARGB pixels of width × height from the coarse colours (3 doubles per block, columns × rows blocks). */
    static int[] upsample(double[] coarse, int columns, int rows, int k, int width, int height, boolean bilinear) {
        int[] pixels = new int[width * height];
        double[] rgb = new double[3];
        for (int py = 0; py < height; py++) {
            for (int px = 0; px < width; px++) {
                int o = py * width + px;
                if (!bilinear) {
                    int c = 3 * ((py / k) * columns + px / k);
                    pixels[o] = RaycastRenderer.argb(coarse[c], coarse[c + 1], coarse[c + 2]);
                    continue;
                }
                // block centre i sits at pixel position (i + 0.5)·k, i.e. at coarse coordinate (p + 0.5)/k − 0.5
                double u = clamp((px + 0.5) / k - 0.5, columns - 1);
                double v = clamp((py + 0.5) / k - 0.5, rows - 1);
                int i0 = (int) u;
                int j0 = (int) v;
                int i1 = Math.min(i0 + 1, columns - 1);
                int j1 = Math.min(j0 + 1, rows - 1);
                double fu = u - i0;
                double fv = v - j0;
                for (int ch = 0; ch < 3; ch++) {
                    double top = lerp(coarse[3 * (j0 * columns + i0) + ch], coarse[3 * (j0 * columns + i1) + ch], fu);
                    double bottom = lerp(coarse[3 * (j1 * columns + i0) + ch], coarse[3 * (j1 * columns + i1) + ch], fu);
                    rgb[ch] = lerp(top, bottom, fv);
                }
                pixels[o] = RaycastRenderer.argb(rgb[0], rgb[1], rgb[2]);
            }
        }
        return pixels;
    }

    private static double clamp(double t, int hi) {
        return t < 0 ? 0 : (t > hi ? hi : t);
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }
}
