package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * MIP trusts the brick bounds it is given and does not sample a brick whose bound equals the running maximum (it
 * cannot raise it). Seen with lying bounds: those of a volume of the same grid that is 10 everywhere, while the
 * rendered one is 10 except one voxel of 200 in the second brick along the ray. The first brick's samples are all 10
 * (trilinear between 10s), so the maximum is 10 once it is walked, and every later brick's (lying) bound 10 does not
 * exceed it: 10 comes back, though the ray passes the 200. With the volume's own bounds, 200.
 */
class MipRaySkipsBrickBoundedByItsMaximumTest {
    @Test
    void aBrickWhoseBoundEqualsTheMaximumSoFarIsNotSampled() {
        Volume v = bytes(8, 8, 32, (i, j, k) -> i == 4 && j == 4 && k == 12 ? 200 : 10);
        Volume flat = bytes(8, 8, 32, (i, j, k) -> 10);
        Scene s = scene(Mode.MIP, 4, 4).build();
        MipRay lied = new MipRay(new Frame(s, exact(), v, null, null, 0, EmptySpace.bounds(flat, Filter.TRILINEAR)));
        MipRay own = new MipRay(new Frame(s, exact(), v, null, null, 0, EmptySpace.bounds(v, Filter.TRILINEAR)));
        for (int count : new int[] {14, 20, 32}) {
            // down z from z = 0, one voxel a step: brick 0 (z 0 … 7) first, then brick 1 with the 200 at z = 12
            assertEquals(10, lied.maximum(4, 4, 0, 0, 0, 1, count), 0, "count " + count);
            assertEquals(200, own.maximum(4, 4, 0, 0, 0, 1, count), 0, "count " + count);
        }
    }
}
