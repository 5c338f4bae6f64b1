package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * What a frame derives from the scene for every sample: the gradient (trilinear, or the nearest voxel's for the
 * nearest filter) and the shading from it, and the opacity exponent p = step / h0 with h0 the smallest spacing of
 * the scene's anisotropic spacing. Closed forms on linear fields, whose central and one-sided differences are the
 * field's constant gradient.
 */
class FrameShadingTest {
    /** f = 10·i + 5·k: g = (10, 0, 5) physical (spacing 1), so seen down −z N·L = 5 / √125. */
    private static final Volume TILTED = bytes(12, 6, 20, (i, j, k) -> 10 * i + 5 * k);

    @Test
    void theNearestFiltersGradientsShadeAsTheTrilinearOnesDo() {
        double nDotL = 5 / Math.sqrt(125);
        for (Filter filter : new Filter[] {Filter.NEAREST, Filter.TRILINEAR}) {
            Scene s = scene(Mode.ISOSURFACE, 9, 9).interpolation(filter).iso(new IsoSettings(100.0, Color3.WHITE, true))
                    .shading(new Shading(ShadingModel.PHONG, 0.1, 0.7, 0.2, 10)).build();
            Frame frame = new Frame(s, exact(), TILTED, null);
            double[] g = new double[3];
            assertEquals(Math.sqrt(125), frame.gradient(5.3, 2.6, 7.8, g), 1e-5, filter.toString());
            assertEquals(10, g[0], 1e-5);
            assertEquals(0, g[1], 1e-5);
            assertEquals(5, g[2], 1e-5);
            double[] rgb = {1, 1, 1};
            frame.shade(5.3, 2.6, 7.8, rgb, g);
            // R·V = 2(N·L)² − 1 < 0: no specular
            assertEquals(0.1 + 0.7 * nDotL, rgb[0], 1e-6, filter.toString());
            double[] colors = new RaycastRenderer(TILTED).renderColors(s, exact());
            assertEquals(0.1 + 0.7 * nDotL, colors[3 * (4 * 9 + 4)], 1e-6, filter + ": the centre pixel's hit");
        }
    }

    @Test
    void theOpacityExponentIsTheStepOverTheSmallestSpacing() {
        // a constant slab 10 physical units deep (z spacing 0.5, 21 voxels): α = 0.1 per h0 = 0.5
        Volume slab = bytes(3, 3, 21, (i, j, k) -> 100);
        TransferFunction constant = tf(point(100, 1, 0.5, 0.25, 0.1));
        for (double[] spacing : new double[][] {{2, 3, 0.5}, {0.5, 4, 1.5}}) {
            double h0 = 0.5;
            double depth = 20 * spacing[2];
            for (double step : new double[] {0.25, 0.4, 1}) {
                Scene s = scene(Mode.COMPOSITE, 5, 5).spacing(spacing).transferFunction(constant).step(step).build();
                Volume spaced = s.applySpacing(slab);
                assertEquals(step / h0, Frame.opacityExponent(s, exact(), spaced), 1e-15);
                assertEquals(h0, Frame.smallestSpacing(spaced), 0);
                int n = (int) Math.floor(depth / step + 1e-9) + 1;
                double opacity = 1 - Math.pow(1 - 0.1, n * step / h0);
                double[] c = new RaycastRenderer(slab).renderColors(s, exact());
                assertEquals(opacity, c[3 * 12], 1e-6, "spacing " + java.util.Arrays.toString(spacing) + " step " + step);
            }
        }
    }
}
