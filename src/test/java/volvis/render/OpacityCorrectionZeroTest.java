package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/**
 * SCENE.md's α' = 1 − (1 − α)^p at α = 0, written either way (+0.0 or −0.0, which a control point may hold): 1 − 1^p
 * is +0.0 in IEEE arithmetic for every p, so the corrected opacity is +0.0, never −0.0 (assertEquals on doubles
 * tells the two apart), for the exponents the table special-cases (1, 1/2, 2) and the general one.
 */
class OpacityCorrectionZeroTest {
    @Test
    void zeroOpacityOfEitherSignCorrectsToPositiveZero() {
        for (double alpha : new double[] {0.0, -0.0}) {
            for (double p : new double[] {1, 0.5, 2, 0.3, 3.7}) {
                double formula = 1 - Math.pow(1 - alpha, p);
                assertEquals(0.0, formula, 0, "the formula itself");
                assertEquals(formula, TransferTable.correctOpacity(alpha, p), "α = " + alpha + ", p = " + p);
                double[] rgba = new double[4];
                TransferTable.evaluateExact(RaycastRendererFixtures.tf(RaycastRendererFixtures.point(0, 1, 1, 1, alpha),
                        RaycastRendererFixtures.point(10, 1, 1, 1, alpha)), p, 5, rgba);
                assertEquals(formula, rgba[3], "evaluated, α = " + alpha + ", p = " + p);
            }
        }
    }
}
