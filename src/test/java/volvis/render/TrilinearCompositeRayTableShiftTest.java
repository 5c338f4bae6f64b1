package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
import volvis.scene.TransferFunction;
import volvis.volume.Volume;

/**
 * The fused loop finds a value's table interval by shifting the value's fixed point (23 bits below the unit) by
 * 23 + log2(node spacing) bits; it takes every table whose shift is 0 or more. The finest such table has its
 * nodes 2^-23 apart (shift 0): built here over [0, 2^-5] (2^18 intervals, the most a table has) for a TF with a
 * step 2^-23 wide, which only that spacing interpolates exactly. On a volume of zeros the loop renders it, and
 * gives the closed form of a slab of constant α' and colour.
 */
class TrilinearCompositeRayTableShiftTest {
    @Test
    void aTableWithNodesTwoToTheMinus23ApartIsTakenAndRenderedExactly() {
        TransferFunction step = tf(point(0, 0.9, 0.5, 0.2, 0.25), point(0x1p-23, 0.1, 0.3, 0.7, 1));
        TransferTable table = TransferTable.build(step, 0, 0x1p-5, 1);
        assertTrue(table.tabulated(), "tabulated");
        assertEquals(0x1p23, table.invDelta(), 0, "nodes 2^-23 apart");
        Volume zeros = bytes(6, 5, 7, (i, j, k) -> 0);
        Color3 bg = new Color3(0.2, 0.6, 1);
        Scene s = scene(Mode.COMPOSITE, 4, 4).transferFunction(step).background(bg).step(1.0).build();
        Frame frame = new Frame(s, exact(), zeros, table);
        assertTrue(TrilinearCompositeRay.applies(frame), "the fused loop takes a table of shift 0");
        double[] rgb = new double[3];
        int n = 5;
        new TrilinearCompositeRay(frame).trace(1.5, 2.25, 0.5, 0.25, 0, 1, n, rgb);
        // value 0 everywhere: α' = α = 0.25, colour (0.9, 0.5, 0.2)
        double t = Math.pow(0.75, n);
        assertEquals(0.9 * (1 - t) + t * bg.r(), rgb[0], 1e-6);
        assertEquals(0.5 * (1 - t) + t * bg.g(), rgb[1], 1e-6);
        assertEquals(0.2 * (1 - t) + t * bg.b(), rgb[2], 1e-6);
    }
}
