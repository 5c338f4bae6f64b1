package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Interactive blocks: one colour per k×k block, either filled or interpolated bilinearly between block centres
 * (block i's centre at pixel position (i + 0.5)·k, clamped to the outermost centres at the border). The
 * expected pixels are computed here from that definition, each channel on its own, for images whose sides are
 * not multiples of k.
 */
class BlockUpsamplerTest {
    private static int channelOf(int argb, int c) {
        return (argb >> (16 - 8 * c)) & 0xFF;
    }

    /** SCENE.md's output of one channel. */
    private static int output(double x) {
        return (int) Math.round(255 * Math.max(0, Math.min(1, x)));
    }

    private static double[] randomColours(Random random, int columns, int rows) {
        double[] coarse = new double[3 * columns * rows];
        for (int i = 0; i < coarse.length; i++) {
            coarse[i] = random.nextDouble() * 1.2 - 0.1; // a little outside [0, 1]: clamped at output only
        }
        return coarse;
    }

    @Test
    void filledBlocksRepeatTheirColourOverEveryPixelOfTheBlock() {
        Random random = new Random(6);
        int k = 3;
        int width = 10;
        int height = 8;
        int columns = 4;
        int rows = 3;
        double[] coarse = randomColours(random, columns, rows);
        int[] pixels = BlockUpsampler.upsample(coarse, columns, rows, k, width, height, false);
        for (int py = 0; py < height; py++) {
            for (int px = 0; px < width; px++) {
                int block = (py / k) * columns + px / k;
                for (int c = 0; c < 3; c++) {
                    assertEquals(output(coarse[3 * block + c]), channelOf(pixels[py * width + px], c),
                            "pixel " + px + "," + py + " channel " + c);
                }
                assertEquals(0xFF, pixels[py * width + px] >>> 24, "opaque");
            }
        }
    }

    @Test
    void upsampledBlocksInterpolateBetweenBlockCentresAndClampAtTheBorder() {
        Random random = new Random(8);
        for (int[] size : new int[][] {{4, 11, 9}, {3, 7, 10}, {2, 5, 5}, {5, 23, 12}}) {
            int k = size[0];
            int width = size[1];
            int height = size[2];
            int columns = (width + k - 1) / k;
            int rows = (height + k - 1) / k;
            double[] coarse = randomColours(random, columns, rows);
            int[] pixels = BlockUpsampler.upsample(coarse, columns, rows, k, width, height, true);
            for (int py = 0; py < height; py++) {
                // the pixel centre in block-centre coordinates: centre i sits at (i + 0.5)·k
                double v = Math.max(0, Math.min(rows - 1, (py + 0.5) / k - 0.5));
                int j0 = (int) Math.floor(v);
                int j1 = Math.min(j0 + 1, rows - 1);
                double fv = v - j0;
                for (int px = 0; px < width; px++) {
                    double u = Math.max(0, Math.min(columns - 1, (px + 0.5) / k - 0.5));
                    int i0 = (int) Math.floor(u);
                    int i1 = Math.min(i0 + 1, columns - 1);
                    double fu = u - i0;
                    for (int c = 0; c < 3; c++) {
                        double top = (1 - fu) * coarse[3 * (j0 * columns + i0) + c] + fu * coarse[3 * (j0 * columns + i1) + c];
                        double bottom = (1 - fu) * coarse[3 * (j1 * columns + i0) + c] + fu * coarse[3 * (j1 * columns + i1) + c];
                        double expected = (1 - fv) * top + fv * bottom;
                        int got = channelOf(pixels[py * width + px], c);
                        // rounding of the two ways of writing the lerp may differ at a .5 boundary: at most 1
                        assertEquals(output(expected), got, 1, "k " + k + " pixel " + px + "," + py + " channel " + c);
                    }
                }
            }
        }
    }

    @Test
    void theOutermostPixelsTakeTheOutermostBlockColoursExactly() {
        // constant columns and rows beyond the last centre: right and bottom borders show the last block's colour
        int k = 4;
        int columns = 3;
        int rows = 2;
        double[] coarse = new double[3 * columns * rows];
        for (int b = 0; b < columns * rows; b++) {
            coarse[3 * b] = 0.1 * (b + 1);
            coarse[3 * b + 1] = 0.9 - 0.1 * b;
            coarse[3 * b + 2] = b % 2 == 0 ? 0.2 : 0.7;
        }
        int width = 12;
        int height = 8;
        int[] pixels = BlockUpsampler.upsample(coarse, columns, rows, k, width, height, true);
        int last = (rows - 1) * columns + columns - 1;
        for (int px = width - 2; px < width; px++) {
            for (int py = height - 2; py < height; py++) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(output(coarse[3 * last + c]), channelOf(pixels[py * width + px], c), px + "," + py);
                }
            }
        }
        for (int c = 0; c < 3; c++) {
            assertEquals(output(coarse[c]), channelOf(pixels[0], c), "top left");
        }
    }
}
