package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Gradients computed at the sample equal the stored field's (which is float-rounded), at random points. */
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
}
