package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.KnissSettings;

/**
 * SCENE.md's Kniss widget, α = opacity·(1 − |f − b|/w), w = r·|g|/G, where gradientMin ≤ |g| ≤ gradientMax
 * (inclusive) and |f − b| ≤ w and w > 0, else 0: a gradient length exactly at either bound keeps the opacity, and
 * a zero half-width (|g| = 0 admitted by gradientMin = 0) gives 0, not 0/0.
 */
class KnissGradientBoundsTest {
    @Test
    void gradientLengthsExactlyAtTheBoundsAreInsideTheWidget() {
        KnissSettings s = new KnissSettings(100, 8, 2, 5, 0.6, Color3.WHITE);
        double largest = 10;
        // f = b: α = opacity at any admitted |g|
        assertEquals(0.6, KnissRay.knissOpacity(100, 2, s, largest), 0, "|g| = gradientMin");
        assertEquals(0.6, KnissRay.knissOpacity(100, 5, s, largest), 0, "|g| = gradientMax");
        assertEquals(0, KnissRay.knissOpacity(100, Math.nextDown(2.0), s, largest), 0, "just below gradientMin");
        assertEquals(0, KnissRay.knissOpacity(100, Math.nextUp(5.0), s, largest), 0, "just above gradientMax");
        // |g| = 5, G = 10, r = 8: w = 4; |f − b| = 1 gives 0.6·(1 − 1/4)
        assertEquals(0.6 * 0.75, KnissRay.knissOpacity(101, 5, s, largest), 1e-15);
        assertEquals(0.6 * 0.75, KnissRay.knissOpacity(99, 2 * 2.5, s, largest), 1e-15);
    }

    @Test
    void aZeroHalfWidthGivesNoOpacity() {
        KnissSettings s = new KnissSettings(100, 8, 0, 5, 0.6, Color3.WHITE);
        // |g| = 0 is admitted (gradientMin = 0) but w = 0: α = 0 even at f = b
        assertEquals(0.0, KnissRay.knissOpacity(100, 0, s, 10), 0);
        assertEquals(0.0, KnissRay.knissOpacity(100.5, 0, s, 10), 0);
    }

    @Test
    void noLargestGradientMeansNoOpacity() {
        // the documented "0 when G is 0", whatever |g| is passed (w = r·|g|/0 would be infinite)
        KnissSettings s = new KnissSettings(100, 8, 0, 5, 0.6, Color3.WHITE);
        assertEquals(0.0, KnissRay.knissOpacity(100, 3, s, 0), 0);
        assertEquals(0.0, KnissRay.knissOpacity(104, 3, s, 0), 0);
        assertEquals(0.6 * (1 - 1 / 2.4), KnissRay.knissOpacity(101, 3, s, 10), 1e-15);
    }
}
