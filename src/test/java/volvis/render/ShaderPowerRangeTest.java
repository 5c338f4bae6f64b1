package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import org.junit.jupiter.api.Test;

/**
 * {@link Shader#power}'s documented dispatch: repeated squaring for every whole exponent up to and including 1023,
 * Math.pow above. At n = 1023 the two differ in the last bits for some bases, so the test picks such a base (found by
 * search here, and checked to differ) and requires the repeated-squaring value; at 1024 it requires Math.pow's.
 */
class ShaderPowerRangeTest {
    /** t^k by the textbook square-and-multiply over the bits of k, low bit first (independent of Shader). */
    private static double squareAndMultiply(double t, int k) {
        double result = 1;
        double base = t;
        boolean first = true;
        for (int e = k; e > 0; e >>= 1) {
            if ((e & 1) != 0) {
                result = first ? base : result * base;
                first = false;
            }
            base *= base;
        }
        return result;
    }

    @Test
    void wholeExponentsUpTo1023UseRepeatedSquaring() {
        double t = 0;
        for (int i = 1; i < 100000; i++) {
            double candidate = 1 - i * 1e-7;
            if (squareAndMultiply(candidate, 1023) != Math.pow(candidate, 1023)) {
                t = candidate;
                break;
            }
        }
        assertNotEquals(0, t, "a base where repeated squaring and Math.pow differ at 1023");
        assertEquals(squareAndMultiply(t, 1023), Shader.power(t, 1023), 0);
        assertEquals(squareAndMultiply(t, 1023), Shader.wholePower(t, 1023), 0);
        assertEquals(Math.pow(t, 1024), Shader.power(t, 1024), 0);
        assertEquals(Math.pow(t, 1023), Shader.power(t, 1023), 1e-13 * Math.pow(t, 1023));
    }
}
