package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.Mapping;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.TransferFunction;
import volvis.volume.Volume;

/**
 * SCENE.md's mappings of a projected value: gray = value / (the volume's maximum), 0 when that maximum is 0 (not
 * NaN, also before output clamping); the transfer-function mapping puts the TF colour with its uncorrected
 * opacity over the background, channel by channel.
 */
class ValueColoringTest {
    private static double[] color(Volume v, Scene s, double value) {
        double[] rgb = new double[3];
        new ValueColoring(new Frame(s, exact(), v, null)).color(value, rgb);
        return rgb;
    }

    @Test
    void grayIsTheValueOverTheVolumesMaximum() {
        Volume v = bytes(3, 3, 3, (i, j, k) -> i + 3 * j + 9 * k); // maximum 26
        Scene s = scene(Mode.MIP, 4, 4).build();
        for (double value : new double[] {0, 1, 13, 25.5, 26}) {
            double[] rgb = color(v, s, value);
            for (int c = 0; c < 3; c++) {
                assertEquals(value / 26, rgb[c], 1e-15);
            }
        }
    }

    @Test
    void grayOfAVolumeWhoseMaximumIsZeroIsZeroNotNaN() {
        Volume zero = bytes(3, 3, 3, (i, j, k) -> 0);
        Scene s = scene(Mode.MIP, 5, 5).background(Color3.WHITE).build();
        double[] rgb = color(zero, s, 0);
        for (int c = 0; c < 3; c++) {
            assertEquals(0.0, rgb[c], 0, "channel " + c);
        }
        double[] image = new RaycastRenderer(zero).renderColors(s, exact());
        assertEquals(0.0, image[3 * (2 * 5 + 2)], 0, "the centre ray's colour before output clamping");
    }

    @Test
    void theTransferFunctionsColourGoesOverTheBackgroundWithItsOpacity() {
        Volume v = bytes(3, 3, 3, (i, j, k) -> 10 * (i + j + k));
        TransferFunction f = tf(point(0, 0.9, 0.2, 0.4, 0.1), point(60, 0.3, 0.8, 0.6, 0.7));
        Color3 background = new Color3(0.25, 0.5, 0.75);
        Scene s = scene(Mode.MIP, 4, 4).mapping(Mapping.TRANSFER_FUNCTION).transferFunction(f).background(background)
                .build();
        for (double value : new double[] {0, 15, 30, 45.5, 60}) {
            double t = value / 60;
            double a = 0.1 + t * 0.6;
            double[] colour = {0.9 + t * (0.3 - 0.9), 0.2 + t * (0.8 - 0.2), 0.4 + t * (0.6 - 0.4)};
            double[] bg = {0.25, 0.5, 0.75};
            double[] rgb = color(v, s, value);
            for (int c = 0; c < 3; c++) {
                assertEquals(a * colour[c] + (1 - a) * bg[c], rgb[c], 1e-12, "value " + value + " channel " + c);
            }
        }
    }
}
