package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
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
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * With empty-space skipping, an 8-bit volume with whole cells and a sample outside a dense brick, the fused composite
 * loop skips a cell by its {@link volvis.volume.CellRanges} entry alone (one read; the corners of a transparent cell
 * are never loaded). Made observable with a lying table: the ranges are computed (and cached) while the volume is all
 * 0, then one voxel is set to 200, which the TF shows (transparent up to 100, then a ramp). Every cell's cached range is then [0, 0], which the TF maps
 * to α' = 0: every sample of the ray is skipped and the ray returns the background exactly. A loop that tested the
 * eight corners instead (or nothing) would see the voxel and composite it; the same frame without empty space (no
 * cell ranges: the corner test) does, which shows the voxel is visible to the ray.
 */
class TrilinearCompositeRayTrustsCellRangesTest {
    private static final Color3 BACKGROUND = new Color3(0.25, 0.5, 0.75);

    @Test
    void aCellWhoseCachedRangeIsTransparentIsSkippedWithoutReadingItsCorners() {
        Volume v = bytes(16, 16, 16, (i, j, k) -> 0);
        v.cellRanges(); // cached now: every cell [0, 0]
        v.rawBytes()[8 + 16 * (8 + 16 * 8)] = (byte) 200; // the lie: the voxel changes after the table was made
        Scene s = scene(Mode.COMPOSITE, 4, 4).transferFunction(tf(point(0, 1, 0, 0, 0), point(100, 1, 0, 0, 0), point(255, 1, 0, 0, 1)))
                .background(BACKGROUND).step(1.0).build();
        TransferTable table = TransferTable.build(s.effectiveTransferFunction(v), v.min(), v.max(), 1.0);
        // bricks are made now, from the changed voxels: the voxel's brick is visible, and not dense (1 voxel of 512)
        EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR).visibleWhereOpaque(table);
        Frame skipping = new Frame(s, exact(), v, table, null, 0, space);
        Frame plain = new Frame(s, exact(), v, table);
        assertTrue(TrilinearCompositeRay.applies(skipping), "the fused loop takes it");
        int brick = EmptySpace.brick(space.span(8, 8, 8, 0, 0, 1));
        assertTrue(space.visible(brick), "the voxel's brick is visible");
        assertFalse(space.dense(brick), "and not dense");

        double[] rgb = new double[3];
        // down z through the voxel: samples at z = 0 … 15, one of them on the voxel (value 200)
        new TrilinearCompositeRay(skipping).trace(8, 8, 0, 0, 0, 1, 16, rgb);
        assertEquals(BACKGROUND.r(), rgb[0], 0, "every cell's cached range is [0, 0]: nothing composited");
        assertEquals(BACKGROUND.g(), rgb[1], 0);
        assertEquals(BACKGROUND.b(), rgb[2], 0);

        double[] seen = new double[3];
        new TrilinearCompositeRay(plain).trace(8, 8, 0, 0, 0, 1, 16, seen);
        // the corner test sees the voxel: α = (200 − 100)/155 of red over the background (step = spacing: α' = α)
        double alpha = 100 / 155.0;
        assertEquals(alpha + (1 - alpha) * BACKGROUND.r(), seen[0], 1e-6);
        assertEquals((1 - alpha) * BACKGROUND.g(), seen[1], 1e-6);
        assertNotEquals(BACKGROUND.g(), seen[1]);
    }
}
