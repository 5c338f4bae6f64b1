package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;

import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * With empty-space skipping and trilinear samples, the MIP skips a cell by its largest corner (the 8-bit volume's
 * cached cell ranges, the 16-bit one's cell maxima), one read instead of eight. Made observable with a lying table:
 * the cell table is made while the volume is 10 everywhere, then one voxel is set to 200; the bricks, made after,
 * see the 200, so its brick is walked. A cursor that trusts the cells skips every cell (bound 10, not above the
 * maximum 10 found so far) and returns 10; one that reads the corners finds 200.
 */
class MipRayTrustsCellBoundsTest {
    private static final int VOXEL = 4 + 8 * (4 + 8 * 12);

    @Test
    void eightBitCellsAreSkippedByTheirCachedRange() {
        Volume v = bytes(8, 8, 32, (i, j, k) -> 10);
        v.cellRanges();
        v.rawBytes()[VOXEL] = (byte) 200;
        assertMaximum(v, 10);
    }

    @Test
    void sixteenBitCellsAreSkippedByTheirCachedMaxima() {
        Volume v = shorts(8, 8, 32, (i, j, k) -> 10);
        v.cellMaxima();
        v.rawShorts()[VOXEL] = 200;
        assertMaximum(v, 10);
    }

    @Test
    void withoutSkippingTheCornersAreRead() {
        Volume v = bytes(8, 8, 32, (i, j, k) -> 10);
        v.cellRanges();
        v.rawBytes()[VOXEL] = (byte) 200;
        Scene s = scene(Mode.MIP, 4, 4).build();
        MipRay plain = new MipRay(new Frame(s, exact(), v, null, null, 0, null));
        assertEquals(200, plain.maximum(4, 4, 0, 0, 0, 1, 32), 0);
    }

    private static void assertMaximum(Volume v, double expected) {
        Scene s = scene(Mode.MIP, 4, 4).build();
        MipRay ray = new MipRay(new Frame(s, exact(), v, null, null, 0, EmptySpace.bounds(v, Filter.TRILINEAR)));
        for (int count : new int[] {14, 20, 32}) {
            // down z from z = 0 through the changed voxel at z = 12, one voxel a step
            assertEquals(expected, ray.maximum(4, 4, 0, 0, 0, 1, count), 0, "count " + count);
        }
    }
}
