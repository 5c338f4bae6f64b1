package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.ControlPoint;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * The transfer table's no-table path: where no grid of at most 2^18 intervals keeps the bound (or the value range
 * is a single value), lookups are the exact corrected function, and the range test that empty-space skipping
 * relies on is exact too: a range is transparent exactly when the opacity is 0 everywhere on it, so skipping
 * never drops visible material on this path. Truths: the function written out in {@link TransferTableBoundTest},
 * dense sampling of ranges, and renders without skipping.
 */
class TransferTableExactTest {
    /** A one-unit-wide step of opacity in 16-bit data, between two colour kinks that no power-of-two grid holds. */
    private static final TransferFunction CLIFF = tf(point(0, 0, 0, 0, 0), point(20000, 0.3, 0.1, 0, 0),
            point(20000.3, 1, 0.6, 0.2, 0.7), point(20001.1, 0.2, 0.9, 0.4, 0.7), point(20001.7, 0, 0, 0, 0),
            point(40000, 0, 0, 0, 0), point(40000.4, 0, 0, 1, 0.02), point(40000.5, 0, 0, 1, 0));

    private static final TransferTable[] CLIFF_TABLES = new TransferTable[2];

    /** The cliff's table for p = 1 (slot 0) or 0.5 (slot 1), built once. */
    private static synchronized TransferTable cliffTable(int slot) {
        if (CLIFF_TABLES[slot] == null) {
            TransferTable t = TransferTable.build(CLIFF, 0, 65535, slot == 0 ? 1 : 0.5);
            assertFalse(t.tabulated(), "the cliff needs more than 2^18 intervals");
            CLIFF_TABLES[slot] = t;
        }
        return CLIFF_TABLES[slot];
    }

    /** Whether the exact opacity is 0 throughout [from, to]: dense samples and every control point inside. */
    private static boolean bruteForceTransparent(TransferFunction f, double from, double to) {
        for (int n = 0; n <= 4000; n++) {
            double x = from + (to - from) * n / 4000.0;
            if (TransferTableBoundTest.channel(f.points(), x, 3) > 0) {
                return false;
            }
        }
        for (ControlPoint p : f.points()) {
            if (p.value() >= from && p.value() <= to && p.opacity() > 0) {
                return false;
            }
        }
        return true;
    }

    @Test
    void withoutATableLookupsAreTheExactCorrectedFunction() {
        Random random = new Random(12);
        double[] got = new double[4];
        for (int slot = 0; slot < 2; slot++) {
            double p = slot == 0 ? 1 : 0.5;
            TransferTable t = cliffTable(slot);
            assertEquals(0, t.intervals());
            for (int n = 0; n < 1500; n++) {
                double x = n % 3 == 0 ? 19999 + random.nextDouble() * 3 : -100 + random.nextDouble() * 65700;
                t.lookup(x, got);
                double[] want = TransferTableBoundTest.exact(CLIFF, p, x);
                for (int c = 0; c < 4; c++) {
                    assertEquals(want[c], got[c], 1e-12, "p " + p + " at " + x + " channel " + c);
                }
            }
            assertEquals(0, t.opaqueFraction(19000, 21000), 0, "no nodes to count without a table");
        }
    }

    @Test
    void aSingleValueRangeHasNoTable() {
        TransferFunction ramp = tf(point(0, 0, 0, 0, 0), point(100, 1, 1, 1, 1));
        for (double[] range : new double[][] {{50, 50}, {60, 40}}) {
            TransferTable t = TransferTable.build(ramp, range[0], range[1], 2);
            assertFalse(t.tabulated());
            double[] got = new double[4];
            t.lookup(50, got);
            assertEquals(0.5, got[0], 1e-15);
            assertEquals(0.75, got[3], 1e-15);
            assertTrue(t.transparent(-10, 0));
            assertFalse(t.transparent(0, 0.001));
        }
    }

    @Test
    void theRangeTestIsExactWithoutATable() {
        TransferTable t = cliffTable(0);
        // around the opaque step: both ends transparent and the step inside; ends on the control points
        double[][] ranges = {{0, 19999}, {0, 20000}, {0, 20000.3}, {19990, 20010}, {20001.7, 39999}, {20001.69, 39999},
                {20001.7, 40000}, {40000, 40000.4}, {40000.45, 40000.45}, {40000.5, 65535}, {40000.49, 65535},
                {20000.1, 20000.2}, {-50, -10}, {70000, 80000}, {39990, 40010}, {40000.41, 40000.42}};
        for (double[] r : ranges) {
            assertEquals(bruteForceTransparent(CLIFF, r[0], r[1]), t.transparent(r[0], r[1]), r[0] + " .. " + r[1]);
        }
        Random random = new Random(3);
        for (int n = 0; n < 400; n++) {
            double from = n % 2 == 0 ? 19990 + random.nextDouble() * 20 : random.nextDouble() * 65535;
            double to = from + (n % 3 == 0 ? random.nextDouble() : random.nextDouble() * 30000);
            assertEquals(bruteForceTransparent(CLIFF, from, to), t.transparent(from, to), from + " .. " + to);
        }
    }

    @Test
    void aSpikeBetweenTransparentEndsAndZeroPointsInsideAreJudgedByTheOpacity() {
        // the opacity is 0 at both ends of [990, 1010] and only the control point inside reveals the spike
        TransferFunction spike = tf(point(0, 1, 1, 1, 0), point(1000, 1, 1, 1, 0), point(1000.0004, 1, 1, 1, 0.8),
                point(1000.0008, 1, 1, 1, 0), point(3000, 1, 1, 1, 0), point(60000, 1, 1, 1, 0));
        TransferTable t = TransferTable.build(spike, 0, 65535, 1);
        assertFalse(t.tabulated());
        assertFalse(t.transparent(990, 1010), "the spike lies inside");
        // zero-opacity control points (1000, 3000) inside a range do not make it visible
        assertTrue(t.transparent(1500, 50000));
        assertTrue(t.transparent(1000.001, 4000));
        assertTrue(t.transparent(0, 1000));
    }

    @Test
    void emptySpaceSkippingOnTheExactPathLeavesEveryPixel() {
        // 16-bit values on both sides of the cliff and inside it in a few voxels: only those are visible
        Random random = new Random(77);
        Volume v = shorts(30, 26, 22, (i, j, k) -> {
            int r = random.nextInt(100);
            if (i < 12) {
                return random.nextInt(19000); // transparent bricks: every value below the step
            }
            if (r < 2) {
                return 20000 + random.nextInt(2); // 20000 or 20001: the step is visible from 20000 on
            }
            return r < 50 ? random.nextInt(19000) : 41000 + random.nextInt(20000);
        });
        TransferTable check = TransferTable.build(CLIFF, v.min(), v.max(), 1);
        assertFalse(check.tabulated(), "the frame's table is the exact one");
        int visible = 0;
        RaycastRenderer skipping = new RaycastRenderer(v);
        RaycastRenderer plain = new RaycastRenderer(v);
        plain.preparation().skipEmptySpace(false);
        for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST, Filter.BSPLINE}) {
            for (View view : new View[] {View.DEFAULT, new View(35, -20, 10, 1.2, 0, 0)}) {
                Scene s = scene(Mode.COMPOSITE, 30, 24).transferFunction(CLIFF).interpolation(filter).step(0.5).view(view)
                        .build();
                double[] expected = plain.renderColors(s, exact());
                double[] actual = skipping.renderColors(s, exact());
                for (int i = 0; i < expected.length; i++) {
                    assertEquals(expected[i], actual[i], 0, filter + " " + view + " channel " + i);
                    visible += expected[i] != 0 ? 1 : 0;
                }
                EmptySpace space = skipping.preparation().lastClassified();
                assertTrue(space.invisibleCount() > 0, "some bricks hold no visible value and are skipped");
            }
        }
        assertTrue(visible > 100, "the voxels inside the step show: " + visible);
    }
}
