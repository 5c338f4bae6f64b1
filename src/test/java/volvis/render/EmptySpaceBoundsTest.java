package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.TransferFunction;
import volvis.volume.BrickMinMax;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * What empty-space skipping knows of each brick: the bound on every value a filter returns there (exactly the
 * largest voxel read for nearest and trilinear, which never leave their voxels' range; widened for the cubic
 * filters by Catmull-Rom's proven overshoot of 0.4766 of the range and by a rounding margin), which bricks the
 * composite table shows densely, and the clearance: the chessboard distance in bricks to the nearest visible one.
 */
class EmptySpaceBoundsTest {
    @Test
    void nearestAndTrilinearBoundsAreTheLargestVoxelReadAndCubicOnesAreWidened() {
        Random random = new Random(21);
        Volume v = shorts(30, 21, 19, (i, j, k) -> random.nextInt(5) == 0 ? random.nextInt(60000) : 500 + random.nextInt(10));
        int top = v.max();
        for (Filter f : Filter.values()) {
            EmptySpace space = EmptySpace.bounds(v, f);
            BrickMinMax b = space.bricks();
            assertEquals(BrickMinMax.padFor(f), b.pad(), f.toString());
            for (int i = 0; i < b.count(); i++) {
                double max = b.max(i);
                double range = b.max(i) - b.min(i);
                double upper = space.upper(i);
                switch (f) {
                    case NEAREST, TRILINEAR -> assertEquals(max, upper, 0, f + " brick " + i);
                    case TRICUBIC -> {
                        double proven = Math.min(max + 0.4766 * range, top);
                        assertTrue(upper >= proven, f + " brick " + i + ": " + upper + " < " + proven);
                        assertTrue(upper <= Math.min(max + 0.48 * range, top) + 1e-6 * top, f + " brick " + i);
                    }
                    default -> {
                        // B-spline values stay within the voxels' range; the margin covers the rounding of 4³ products
                        assertTrue(upper - max >= 1e-10 * top && upper - max <= 1e-6 * top, f + " brick " + i + ": " + upper);
                    }
                }
            }
        }
    }

    @Test
    void bricksMostlyAtValuesTheTableShowsAreDense() {
        // 8-bit values 10 (transparent) and 200 (visible) in four bricks (they share their border voxels, x or y = 8):
        // none, about 27 %, about 67 % and most of their voxels at 200
        Random random = new Random(4);
        Volume v = bytes(17, 17, 9, (i, j, k) -> {
            double share = i <= 8 && j <= 8 ? 0 : j <= 8 ? 0.3 : i <= 8 ? 0.75 : 1;
            return random.nextDouble() < share ? 200 : 10;
        });
        TransferFunction above100 = tf(point(0, 1, 1, 1, 0), point(100, 1, 1, 1, 0), point(150, 1, 1, 1, 0.5), point(255, 1, 1, 1, 0.5));
        FramePreparation p = new FramePreparation(v);
        EmptySpace space = p.frame(scene(Mode.COMPOSITE, 4, 4).transferFunction(above100).build(), exact()).emptySpace;
        BrickMinMax b = space.bricks();
        int[][] expectVisible = {{0, 1}, {1, 1}};
        boolean[][] expectDense = {{false, false}, {true, true}};
        for (int by = 0; by < 2; by++) {
            for (int bx = 0; bx < 2; bx++) {
                int i = b.index(bx, by, 0);
                assertEquals(expectVisible[by][bx] == 1, space.visible(i), "brick " + bx + "," + by);
                assertEquals(expectDense[by][bx], space.dense(i), "brick " + bx + "," + by + " dense");
            }
        }
        // the value bounds alone (MIP) and the range classifications keep no density
        assertFalse(EmptySpace.bounds(v, Filter.TRILINEAR).dense(b.index(1, 1, 0)));
        assertFalse(EmptySpace.bounds(v, Filter.TRILINEAR).visibleWhereRangeMeets(0, 255).dense(b.index(1, 1, 0)));
    }

    @Test
    void aBrickWithExactlyHalfItsVoxelsVisibleIsDense() {
        // brick 1 along x holds the cells x = 8, 9: voxels x = 8 (81 of them at 200, visible) and x = 9 (81 at 10)
        Volume v = bytes(10, 9, 9, (i, j, k) -> i == 8 ? 200 : 10);
        TransferFunction above100 = tf(point(0, 1, 1, 1, 0), point(100, 1, 1, 1, 0), point(150, 1, 1, 1, 0.5), point(255, 1, 1, 1, 0.5));
        EmptySpace space = new FramePreparation(v).frame(scene(Mode.COMPOSITE, 4, 4).transferFunction(above100).build(),
                exact()).emptySpace;
        int brick = space.bricks().index(1, 0, 0);
        assertEquals(162, countVoxels(space.bricks(), brick));
        assertTrue(space.visible(brick));
        assertTrue(space.dense(brick), "at least half: dense");
    }

    private static int countVoxels(BrickMinMax b, int brick) {
        int n = 0;
        for (int bin = 0; bin < BrickMinMax.BINS; bin++) {
            n += b.binCount(brick, bin);
        }
        return n;
    }

    @Test
    void densityCountsTheVoxelsOfEachValueTheTableShowsAtThatValue() {
        // brick (1, 0, 0) holds 3 and 10 only, 10 at about 70 %; the table shows 10 and nothing below 9 or from 11 on
        // (one voxel of 20 elsewhere widens the table's range): each value is a histogram bin of its own
        Random random = new Random(14);
        Volume v = bytes(17, 17, 9, (i, j, k) -> i == 0 && j == 16 && k == 0 ? 20 : (random.nextDouble() < 0.7 ? 10 : 3));
        TransferFunction onlyTen = tf(point(0, 1, 1, 1, 0), point(9, 1, 1, 1, 0), point(10, 1, 1, 1, 0.5), point(11, 1, 1, 1, 0),
                point(255, 1, 1, 1, 0));
        EmptySpace space = new FramePreparation(v).frame(scene(Mode.COMPOSITE, 4, 4).transferFunction(onlyTen).build(),
                exact()).emptySpace;
        BrickMinMax b = space.bricks();
        int brick = b.index(1, 0, 0);
        assertEquals(3, b.min(brick));
        assertEquals(10, b.max(brick));
        assertTrue(space.visible(brick));
        assertTrue(space.dense(brick), "about 70 % of the voxels are at the visible value");
    }

    @Test
    void aStillAxisHasAnInfiniteReciprocalWhicheverZeroItIs() {
        assertEquals(Double.POSITIVE_INFINITY, EmptySpace.reciprocal(0.0), 0);
        assertEquals(Double.POSITIVE_INFINITY, EmptySpace.reciprocal(-0.0), 0);
        assertEquals(0.5, EmptySpace.reciprocal(2), 0);
        assertEquals(-0.25, EmptySpace.reciprocal(-4), 0);
    }

    /** The chessboard distance from brick (x, y, z) to the nearest visible brick, capped, by brute force. */
    private static int bruteForceClearance(boolean[] visible, int nx, int ny, int nz, int x, int y, int z) {
        int best = EmptySpace.MAX_CLEARANCE;
        for (int c = 0; c < nz; c++) {
            for (int b = 0; b < ny; b++) {
                for (int a = 0; a < nx; a++) {
                    if (visible[a + nx * (b + ny * c)]) {
                        best = Math.min(best, Math.max(Math.abs(a - x), Math.max(Math.abs(b - y), Math.abs(c - z))));
                    }
                }
            }
        }
        return best;
    }

    @Test
    void clearanceFromOneOrAFewVisibleBricksAnywhereIsTheChessboardDistance() {
        int nx = 9;
        int ny = 7;
        int nz = 6;
        Random random = new Random(12);
        for (int trial = 0; trial < 60; trial++) {
            boolean[] visible = new boolean[nx * ny * nz];
            int sources = trial < 20 ? 1 : 1 + random.nextInt(3);
            for (int s = 0; s < sources; s++) {
                // the first trials walk the single source through the corners and edges
                int x = trial < 8 ? ((trial & 1) == 0 ? 0 : nx - 1) : random.nextInt(nx);
                int y = trial < 8 ? ((trial & 2) == 0 ? 0 : ny - 1) : random.nextInt(ny);
                int z = trial < 8 ? ((trial & 4) == 0 ? 0 : nz - 1) : random.nextInt(nz);
                visible[x + nx * (y + ny * z)] = true;
            }
            byte[] clearance = EmptySpace.clearance(visible, nx, ny, nz);
            for (int z = 0; z < nz; z++) {
                for (int y = 0; y < ny; y++) {
                    for (int x = 0; x < nx; x++) {
                        assertEquals(bruteForceClearance(visible, nx, ny, nz, x, y, z), clearance[x + nx * (y + ny * z)],
                                "trial " + trial + " brick " + x + "," + y + "," + z);
                    }
                }
            }
        }
        boolean[] none = new boolean[nx * ny * nz];
        byte[] far = EmptySpace.clearance(none, nx, ny, nz);
        for (byte d : far) {
            assertEquals(EmptySpace.MAX_CLEARANCE, d, "nothing visible: the cap");
        }
    }
}
