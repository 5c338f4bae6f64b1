package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.TransferFunction;

/**
 * What the tabulated table answers about value ranges, against its nodes read one by one through lookups (a
 * lookup at node i is node i): a range is transparent when every node its lookups interpolate (floor of the
 * range's start up to one past the floor of its end) has α' = 0, which makes every lookup in it 0; the visible
 * fraction counts those nodes; the whole-number range answers (by voxel value, for the ray loops) are the same
 * answers; and a table matches only the arguments it was built for.
 */
class TransferTableNodesTest {
    /** Opacity 0 up to 64, a tent to 96, 0 to 160, then 0.3 from 176 on: p = 1, whole numbers on a spacing-2 grid. */
    private static final TransferFunction TENTS = tf(point(0, 1, 0, 0, 0), point(64, 1, 0, 0, 0), point(80, 0, 1, 0, 0.5),
            point(96, 0, 0, 1, 0), point(160, 0, 0, 1, 0), point(176, 1, 1, 1, 0.3), point(255, 1, 1, 1, 0.3));
    private static final TransferTable TABLE = TransferTable.build(TENTS, 0, 255, 1);

    private static double nodeOpacity(int i) {
        double[] rgba = new double[4];
        TABLE.lookup(TABLE.origin() + i / TABLE.invDelta(), rgba);
        return rgba[3];
    }

    /** The node at or below v, clamped to the table. */
    private static int node(double v) {
        double x = Math.floor((v - TABLE.origin()) * TABLE.invDelta());
        return (int) Math.max(0, Math.min(TABLE.intervals(), x));
    }

    private static int[] nodesOf(double from, double to) {
        return new int[] {node(from), Math.min(node(to) + 1, TABLE.intervals())};
    }

    @Test
    void theTableIsTheOneItsNodesDescribe() {
        assertTrue(TABLE.tabulated());
        assertEquals(128, TABLE.intervals(), "spacing 2 over 0 .. 255: no refinement for a function linear between nodes");
    }

    @Test
    void transparencyAndTheVisibleFractionAreTheNodesOfTheRange() {
        Random random = new Random(5);
        double[] got = new double[4];
        for (int n = 0; n < 3000; n++) {
            double from = n % 4 == 0 ? Math.rint(random.nextDouble() * 270 - 10) : random.nextDouble() * 270 - 10;
            double to = from + (n % 3 == 0 ? random.nextInt(6) : random.nextDouble() * 80);
            int[] nodes = nodesOf(from, to);
            int visible = 0;
            for (int i = nodes[0]; i <= nodes[1]; i++) {
                visible += nodeOpacity(i) != 0 ? 1 : 0;
            }
            assertEquals(visible == 0, TABLE.transparent(from, to), from + " .. " + to);
            assertEquals(visible / (double) (nodes[1] - nodes[0] + 1), TABLE.opaqueFraction(from, to), 1e-15, from + " .. " + to);
            if (visible == 0) {
                for (int k = 0; k <= 20; k++) {
                    TABLE.lookup(from + (to - from) * k / 20, got);
                    assertEquals(0, got[3], 0, "a transparent range looks up nothing visible");
                }
            }
        }
        assertTrue(TABLE.transparent(0, 62));
        assertFalse(TABLE.transparent(0, 64), "the node after 64 is on the tent");
        assertTrue(TABLE.transparent(97, 158));
        assertFalse(TABLE.transparent(97, 160));
        assertEquals(1, TABLE.opaqueFraction(180, 250), 0);
        assertEquals(0, TABLE.opaqueFraction(100, 150), 0);
    }

    @Test
    void wholeNumberRangesAnswerAsTheTableDoesWhateverTheVoxelRangeAskedBefore() {
        Random random = new Random(9);
        int[][] voxelRanges = {{0, 255}, {0, 255}, {5, 200}, {5, 200}, {0, 100}, {0, 255}, {30, 31}, {30, 31}};
        TransferTable.VoxelRanges previous = null;
        for (int[] r : voxelRanges) {
            TransferTable.VoxelRanges ranges = TABLE.voxelRanges(r[0], r[1]);
            if (previous != null && previous.lowest() == r[0] && previous.before().length == r[1] - r[0] + 1) {
                assertSame(previous, ranges, "the same voxel range again: the kept answers");
            }
            for (int n = 0; n < 400; n++) {
                int min = r[0] + random.nextInt(r[1] - r[0] + 1);
                int max = min + random.nextInt(r[1] - min + 1);
                assertEquals(TABLE.transparent(min, max), ranges.transparent(min, max), min + " .. " + max + " in " + r[0] + ".." + r[1]);
                int[] c = new int[8];
                int lo = Integer.MAX_VALUE;
                int hi = Integer.MIN_VALUE;
                for (int i = 0; i < 8; i++) {
                    c[i] = min + random.nextInt(max - min + 1);
                    lo = Math.min(lo, c[i]);
                    hi = Math.max(hi, c[i]);
                }
                assertEquals(TABLE.transparent(lo, hi), ranges.transparentCell(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]),
                        "cell " + java.util.Arrays.toString(c));
            }
            previous = ranges;
        }
    }

    @Test
    void aTableWhoseFirstNodeIsNotZeroAnswersByItsOwnNodes() {
        // over 37.5 .. 300: node 0 at floor(37.5) = 37, spacing 4 (2^floor(log2(263 / 64)))
        TransferTable t = TransferTable.build(TENTS, 37.5, 300, 1);
        assertEquals(37, t.origin(), 0);
        double spacing = 1 / t.invDelta();
        double[] rgba = new double[4];
        Random random = new Random(2);
        for (int n = 0; n < 1000; n++) {
            double from = 30 + random.nextDouble() * 280;
            double to = from + random.nextDouble() * 40;
            int i0 = (int) Math.max(0, Math.min(t.intervals(), Math.floor((from - 37) / spacing)));
            int i1 = (int) Math.min(Math.max(0, Math.min(t.intervals(), Math.floor((to - 37) / spacing))) + 1, t.intervals());
            int visible = 0;
            for (int i = i0; i <= i1; i++) {
                t.lookup(37 + i * spacing, rgba);
                visible += rgba[3] != 0 ? 1 : 0;
            }
            assertEquals(visible == 0, t.transparent(from, to), from + " .. " + to);
            assertEquals(visible / (double) (i1 - i0 + 1), t.opaqueFraction(from, to), 1e-15, from + " .. " + to);
        }
    }

    @Test
    void aTableMatchesOnlyTheArgumentsItWasBuiltFor() {
        TransferTable t = TransferTable.build(TENTS, 3, 250, 1.5);
        TransferFunction same = tf(TENTS.points().toArray(new volvis.scene.ControlPoint[0]));
        assertTrue(t.matches(same, 3, 250, 1.5));
        assertFalse(t.matches(TENTS, 4, 250, 1.5));
        assertFalse(t.matches(TENTS, 3, 251, 1.5));
        assertFalse(t.matches(TENTS, 3, 250, 1.25));
        assertFalse(t.matches(tf(point(0, 1, 1, 1, 0), point(255, 1, 1, 1, 1)), 3, 250, 1.5));
    }
}
