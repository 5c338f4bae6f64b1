package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import volvis.volume.Volume;

/**
 * SCENE.md: "where |g| ≤ 1e-6 a sample is unshaded: its colour is the unshaded colour". The fused loop tests
 * |g|² in float; here the gradient is exactly the float nearest 1e-6, g = 9.99999997e-7 ≤ 1e-6, whose float
 * square is exactly the float nearest 1e-12 (the loop's bound): the sample must stay unshaded, with the
 * gradients stored and per sample (deferred). The next float up, 1.0000001e-6 > 1e-6, is shaded. The truth is
 * the closed form of a ray through a slab of constant colour and opacity, computed here.
 */
class TrilinearCompositeRayShadingThresholdTest {
    private static final float AT_BOUND = (float) 1e-6;
    private static final double R = 0.8;
    private static final double G = 0.6;
    private static final double B = 0.4;
    private static final double ALPHA = 0.3;
    private static final int SAMPLES = 4;
    private static final Color3 BACKGROUND = new Color3(0.1, 0.2, 0.3);

    /** A ramp along x, one value per voxel, with spacing h such that every central difference 1/h is {@code gradient}. */
    private static Volume rampWithGradient(float gradient) {
        double h = 1 / (double) gradient;
        assertEquals(gradient, (float) (1 / h), 0, "the ramp's gradient is the float wanted");
        return bytes(8, 5, 6, (i, j, k) -> 100 + i).withSpacing(new double[] {h, h, h});
    }

    /** The colours of a ray down z through the middle, SAMPLES samples one voxel apart. */
    private static double[] trace(Volume v, Shading shading, GradientStorage storage) {
        TransferFunction flat = tf(point(0, R, G, B, ALPHA), point(255, R, G, B, ALPHA));
        // seen from +x: W = (1, 0, 0) is along the gradient, N·L = 1, so shading changes every channel
        Scene s = scene(Mode.COMPOSITE, 4, 4).view(new View(90, 0, 0, 1, 0, 0)).transferFunction(flat)
                .shading(shading).background(BACKGROUND).build();
        Frame frame = new FramePreparation(v).frame(s, exact().withGradientStorage(storage));
        assertTrue(TrilinearCompositeRay.applies(frame), "the fused loop renders it");
        assertTrue(shading.enabled() == (frame.gradients != null));
        assertEquals(1, frame.opacityExponent, 1e-12, "the step is the spacing: α' = α");
        if (frame.gradients != null) {
            // the same field both ways (stored, per sample): every voxel's gradient is (1/h, 0, 0) in float
            double[] g = new double[3];
            frame.gradients.interpolate(3.25, 2, 2.5, g);
            assertEquals((float) (1 / v.spacing(0)), g[0], 0, storage + ": the gradient is the float wanted");
            assertEquals(0, g[1], 0);
            assertEquals(0, g[2], 0);
        }
        double[] rgb = new double[3];
        new TrilinearCompositeRay(frame).trace(3.25, 2, 1, 0, 0, 1, SAMPLES, rgb);
        return rgb;
    }

    /** C = c·(1 − (1 − α)^n) + (1 − α)^n·background, shaded colour c. */
    private static double[] closedForm(double factor, double specular) {
        double t = Math.pow(1 - ALPHA, SAMPLES);
        return new double[] {(R * factor + specular) * (1 - t) + t * BACKGROUND.r(),
                (G * factor + specular) * (1 - t) + t * BACKGROUND.g(), (B * factor + specular) * (1 - t) + t * BACKGROUND.b()};
    }

    @Test
    void aGradientOfLengthExactlyAtTheBoundStaysUnshadedAndOneFloatAboveIsShaded() {
        Shading phong = new Shading(ShadingModel.PHONG, 0.25, 0.5, 0.125, 10);
        // Phong at N·L = 1: R = N, R·O = 1, so ka + kd and ks·1
        double[] unshaded = closedForm(1, 0);
        double[] shaded = closedForm(0.25 + 0.5, 0.125);
        for (GradientStorage storage : new GradientStorage[] {GradientStorage.STORED, GradientStorage.PER_SAMPLE}) {
            double[] at = trace(rampWithGradient(AT_BOUND), phong, storage);
            double[] above = trace(rampWithGradient(Math.nextUp(AT_BOUND)), phong, storage);
            double[] plain = trace(rampWithGradient(AT_BOUND), Shading.NONE, storage);
            for (int c = 0; c < 3; c++) {
                assertEquals(unshaded[c], plain[c], 1e-6, storage + " unshaded channel " + c);
                assertEquals(unshaded[c], at[c], 1e-6, storage + " |g| at the bound: unshaded, channel " + c);
                assertEquals(shaded[c], above[c], 1e-5, storage + " |g| one float above: shaded, channel " + c);
            }
        }
    }
}
