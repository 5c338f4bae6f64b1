package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Gradients computed at the sample equal the stored field's (which is float-rounded), at random points; and
 * both fields' cell corners interpolate to exactly what {@link GradientField#interpolate} gives.
 */
class OnTheFlyGradientsTest {

    @Test
    void matchesTheStoredFieldEverywhereIncludingBorders() {
        Random random = new Random(3);
        int[] dims = {7, 5, 6};
        byte[] data = new byte[7 * 5 * 6];
        random.nextBytes(data);
        Volume v = Volume.ofBytes("random", dims, new double[] {1.5, 0.7, 2.5}, data);
        GradientVolume stored = v.gradients();
        OnTheFlyGradients computed = new OnTheFlyGradients(v);
        double[] a = new double[3];
        double[] b = new double[3];
        for (int n = 0; n < 5000; n++) {
            // a little beyond the box on every side: clamp-to-edge
            double x = -0.5 + random.nextDouble() * 7;
            double y = -0.5 + random.nextDouble() * 5;
            double z = -0.5 + random.nextDouble() * 6;
            if (n % 10 == 0) {
                x = Math.rint(x);
                y = Math.rint(y);
            }
            stored.interpolate(x, y, z, a);
            computed.interpolate(x, y, z, b);
            for (int c = 0; c < 3; c++) {
                assertEquals(a[c], b[c], 1e-4 * (1 + Math.abs(a[c])), "trilinear at " + x + "," + y + "," + z);
            }
            stored.nearest(x, y, z, a);
            computed.nearest(x, y, z, b);
            for (int c = 0; c < 3; c++) {
                assertEquals(a[c], b[c], 1e-4 * (1 + Math.abs(a[c])), "nearest at " + x + "," + y + "," + z);
            }
        }
        assertEquals(stored.maxMagnitude(), computed.maxMagnitude(), 1e-4 * stored.maxMagnitude());
    }

    @Test
    void cellCornersInterpolateToExactlyTheSampleGradient() {
        Random random = new Random(8);
        // 8- and 16-bit (16-bit interior cells take a path of their own), with and without interior cells; the
        // last shape's strides (11, 44) at spacing (0.9, 1.3, 2.1) make the y and z scales (1/h)·s / (2s) differ
        // from a plain (1/h) / 2, which an interior path must not take instead
        double[][] spacings = {{0.9, 1.3, 2.1}, {1.40625, 1.40625, 2.5}, {0.7, 3.3, 1.1}, {0.9, 1.3, 2.1}};
        int[][] shapes = {{9, 6, 7}, {2, 5, 3}, {12, 2, 2}, {11, 4, 6}};
        for (int test = 0; test < 2 * shapes.length; test++) {
            boolean eightBit = test >= shapes.length;
            int[] dims = shapes[test % shapes.length];
            double[] spacing = spacings[test % shapes.length];
            int n0 = dims[0] * dims[1] * dims[2];
            short[] data = new short[n0];
            byte[] bytes = new byte[n0];
            for (int i = 0; i < n0; i++) {
                data[i] = (short) random.nextInt(65536);
                bytes[i] = (byte) random.nextInt(256);
            }
            Volume v = eightBit ? Volume.ofBytes("random", dims, spacing, bytes) : Volume.ofShorts("random", dims, spacing, data);
            GradientField[] fields = {v.gradients(), new OnTheFlyGradients(v)};
            double[] corners = new double[24];
            double[] expected = new double[3];
            for (GradientField field : fields) {
                for (int n = 0; n < 4000; n++) {
                    double x = random.nextDouble() * (dims[0] - 1);
                    double y = random.nextDouble() * (dims[1] - 1);
                    double z = n % 9 == 0 ? dims[2] - 1 : random.nextDouble() * (dims[2] - 1); // the far face too
                    int x0 = Math.min((int) x, Math.max(dims[0] - 2, 0));
                    int y0 = Math.min((int) y, Math.max(dims[1] - 2, 0));
                    int z0 = Math.min((int) z, Math.max(dims[2] - 2, 0));
                    field.interpolate(x, y, z, expected);
                    field.cellCorners(x0, y0, z0, corners);
                    for (int c = 0; c < 3; c++) {
                        assertEquals(expected[c], GradientField.interpolateCell(corners, c, x - x0, y - y0, z - z0), 0,
                                field.getClass().getSimpleName() + " component " + c + " at " + x + "," + y + "," + z);
                    }
                }
            }
        }
    }
}
