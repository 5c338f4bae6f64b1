package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.volume.Volume;

/**
 * SCENE.md: "Where |g| ≤ 1e-6 a sample is unshaded". A gradient of length exactly 1e-6 keeps the unshaded colour;
 * one just above is shaded (ka·c + kd·c·N·L with N·L = 1 for g along W: 0.1 + 0.7 = 0.8 of c, no specular at
 * ks = 0).
 */
class ShadingThresholdTest {
    @Test
    void aGradientOfLengthExactlyTheEpsilonLeavesTheColourUnshaded() {
        Volume v = bytes(3, 3, 3, (i, j, k) -> i + j + k);
        Scene s = scene(Mode.ISOSURFACE, 4, 4).iso(new IsoSettings(1.0, Color3.WHITE, true))
                .shading(new Shading(ShadingModel.PHONG, 0.1, 0.7, 0, 10)).build();
        Frame frame = new Frame(s, exact(), v, null);
        // the default view looks down −z: W = (0, 0, 1)
        double[] atEpsilon = {0.5, 0.25, 1};
        frame.shadeWithGradient(1e-6, new double[] {0, 0, 1e-6}, atEpsilon);
        assertArrayEquals(new double[] {0.5, 0.25, 1}, atEpsilon, 0);
        double above = Math.nextUp(1e-6);
        double[] shaded = {0.5, 0.25, 1};
        frame.shadeWithGradient(above, new double[] {0, 0, above}, shaded);
        assertEquals(0.8 * 0.5, shaded[0], 1e-12);
        assertEquals(0.8 * 0.25, shaded[1], 1e-12);
        assertEquals(0.8, shaded[2], 1e-12);
        assertNotEquals(1.0, shaded[2]);
    }
}
