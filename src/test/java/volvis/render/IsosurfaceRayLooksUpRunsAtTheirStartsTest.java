package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * The isosurface ray asks the empty space for a run at the start of each run, the ray's first sample included, and
 * skips the run when its brick is invisible. Seen with lying bricks: those of an all-0 volume of the same grid, where
 * no brick meets iso 100, over a volume that is 200 everywhere. Every run is skipped, the first one from sample 0 on,
 * so there is no hit (NaN), though every sample is ≥ iso; without empty space the first sample is the hit.
 */
class IsosurfaceRayLooksUpRunsAtTheirStartsTest {
    @Test
    void theFirstSampleIsSkippedWhenItsBrickIsClaimedInvisible() {
        Volume v = bytes(20, 20, 20, (i, j, k) -> 200);
        Volume empty = bytes(20, 20, 20, (i, j, k) -> 0);
        for (boolean refine : new boolean[] {false, true}) {
            Scene s = scene(Mode.ISOSURFACE, 4, 4).iso(new IsoSettings(100.0, Color3.WHITE, refine)).build();
            EmptySpace lie = EmptySpace.bounds(empty, Filter.TRILINEAR).visibleWhereRangeMeets(100, Double.POSITIVE_INFINITY);
            assertEquals(lie.bricks().count(), lie.invisibleCount(), "the lie: no brick can reach iso");
            Frame lied = new Frame(s, exact(), v, null, Frame.needsGradients(s) ? v.gradients() : null, 0, lie);
            Frame plain = new Frame(s, exact(), v, null);
            for (double[] ray : new double[][] {{10, 10, 0.5, 0, 0, 0.7}, {0.5, 3, 17, 0.6, 0.3, -0.4}, {19, 19, 19, -1, -1, -1}}) {
                double skipped = new IsosurfaceRay(lied).hit(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5], 12);
                assertTrue(Double.isNaN(skipped), "refine " + refine + ": every run skipped, none sampled: " + skipped);
                assertEquals(0, new IsosurfaceRay(plain).hit(ray[0], ray[1], ray[2], ray[3], ray[4], ray[5], 12), 0,
                        "refine " + refine + ": without skipping the first sample (200) is the hit");
            }
        }
    }
}
