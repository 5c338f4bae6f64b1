package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.DoubleFunction;
import org.junit.jupiter.api.Test;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;

/**
 * The specular models need a finite positive shininess n (they rely on 0^n = 0): each refuses n ≤ 0, NaN and
 * infinity itself, not only through {@link Shading}. Also the factory's mapping with every coefficient, and
 * {@link Shader#power} outside the repeated-squaring range.
 */
class ShaderShininessTest {
    private static final double[] REFUSED = {0, -0.0, -1, -1e-300, Double.NaN, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY};

    private static void assertRefusesBadShininess(String model, DoubleFunction<Shader> make) {
        for (double n : REFUSED) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> make.apply(n),
                    model + " with shininess " + n);
            assertTrue(e.getMessage().contains("shininess"), e.getMessage());
        }
        // the smallest positive and a large finite one are fine
        assertTrue(make.apply(Double.MIN_VALUE).enabled());
        assertTrue(make.apply(1e300).enabled());
    }

    @Test
    void phongBlinnAndSchlickRefuseShininessAtOrBelowZeroNaNAndInfinity() {
        assertRefusesBadShininess("phong", n -> new Shader.Phong(0.1, 0.7, 0.2, n));
        assertRefusesBadShininess("blinn", n -> new Shader.Blinn(0.1, 0.7, 0.2, n));
        assertRefusesBadShininess("schlick", n -> new Shader.Schlick(0.1, 0.7, 0.2, n));
    }

    @Test
    void theFactoryKeepsEveryCoefficientOfEachModel() {
        for (ShadingModel model : new ShadingModel[] {ShadingModel.PHONG, ShadingModel.BLINN, ShadingModel.SCHLICK}) {
            Shader s = Shader.of(new Shading(model, 0.15, 0.55, 0.35, 6));
            Shader.Lit lit = assertInstanceOf(Shader.Lit.class, s, model.toString());
            assertEquals(0.15, lit.ka(), 0);
            assertEquals(0.55, lit.kd(), 0);
            // N·L = 1: R·V = 1 and N·H = 1, so every model's specular term is ks
            assertEquals(0.35, lit.specular(1), 1e-15, model.toString());
            double[] c = {0.5, 0.25, 1};
            s.shade(c, 0.8);
            double specular = lit.specular(0.8);
            assertEquals(0.5 * (0.15 + 0.55 * 0.8) + specular, c[0], 1e-15);
            assertEquals(0.25 * (0.15 + 0.55 * 0.8) + specular, c[1], 1e-15);
            assertEquals(1 * (0.15 + 0.55 * 0.8) + specular, c[2], 1e-15);
        }
        assertInstanceOf(Shader.Phong.class, Shader.of(Shading.of(ShadingModel.PHONG)));
        assertInstanceOf(Shader.Blinn.class, Shader.of(Shading.of(ShadingModel.BLINN)));
        assertInstanceOf(Shader.Schlick.class, Shader.of(Shading.of(ShadingModel.SCHLICK)));
        assertInstanceOf(Shader.Gooch.class, Shader.of(Shading.of(ShadingModel.GOOCH)));
        assertFalse(Shader.of(Shading.NONE).enabled());
        assertTrue(Shader.of(Shading.of(ShadingModel.GOOCH)).enabled());
    }

    @Test
    void specularTermsFollowTheirFormulasOnBothSidesOfTheirCutOffs() {
        double n = 5;
        Shader.Phong phong = new Shader.Phong(0, 1, 0.5, n);
        Shader.Blinn blinn = new Shader.Blinn(0, 1, 0.5, n);
        Shader.Schlick schlick = new Shader.Schlick(0, 1, 0.5, n);
        for (double nl = 0; nl <= 1.0; nl += 1.0 / 64) {
            double rv = 2 * nl * nl - 1; // R·V with L = V = W
            double t = Math.max(0, rv);
            assertEquals(rv > 0 ? 0.5 * Math.pow(rv, n) : 0, phong.specular(nl), 1e-15, "phong at " + nl);
            assertEquals(nl > 0 ? 0.5 * Math.pow(nl, n) : 0, blinn.specular(nl), 1e-15, "blinn at " + nl);
            assertEquals(0.5 * t / (n - n * t + t), schlick.specular(nl), 1e-15, "schlick at " + nl);
        }
    }

    @Test
    void powerOutsideTheWholeNumberRangeIsMathPow() {
        assertEquals(4, Shader.power(0.5, -2), 1e-15);
        assertEquals(Math.pow(0.9, 1024), Shader.power(0.9, 1024), 0);
        assertEquals(Math.pow(0.999, 5000), Shader.power(0.999, 5000), 0);
        assertEquals(Math.pow(0.3, 2.5), Shader.power(0.3, 2.5), 0);
        assertEquals(Math.pow(0.999, 1023), Shader.power(0.999, 1023), 1e-13);
        assertEquals(1, Shader.power(0.4, 0), 0);
    }
}
