package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * One sample's Kniss and Levoy classification on a ramp f = 1000 + 100·x, where every gradient (central and
 * one-sided) is (100, 0, 0), so |g| = G = 100 and the formulas of SCENE.md give each opacity in closed form, also
 * right at the edge of the widget, where the opacity is tiny but not 0 and no margin may cut it off; the shading
 * of the ramp's normal; and the classifications under which every brick is empty.
 */
class KnissRayClassifyTest {
    /** f = 1000 + 100·i: trilinear gives f = 1550 at x = 5.5. */
    private static final Volume RAMP = shorts(12, 4, 4, (i, j, k) -> 1000 + 100 * i);
    private static final Color3 COLOR = new Color3(0.3, 0.6, 0.9);

    private static KnissRay kniss(KnissSettings s, Shading shading) {
        return new KnissRay(new FramePreparation(RAMP).frame(scene(Mode.KNISS, 4, 4).kniss(s).step(1.0).shading(shading)
                .build(), exact()));
    }

    private static LevoyRay levoy(LevoySettings s) {
        return new LevoyRay(new FramePreparation(RAMP).frame(scene(Mode.LEVOY, 4, 4).levoy(s).step(1.0).build(), exact()));
    }

    @Test
    void knissOpacityJustInsideTheWidgetsEdgeIsKept() {
        double[] rgba = new double[4];
        // w = r·|g|/G = r; |f − b| = r·(1 − 4e-7): α = opacity·4e-7
        for (double r : new double[] {50, 3}) {
            double distance = r * (1 - 4e-7);
            KnissSettings s = new KnissSettings(1550 - distance, r, 0, 1e6, 0.8, COLOR);
            assertTrue(kniss(s, Shading.NONE).classify(5.5, 1.5, 1.5, rgba), "r = " + r);
            assertEquals(0.8 * (1 - distance / r), rgba[3], 1e-12, "r = " + r);
            assertEquals(COLOR.g(), rgba[1], 0);
        }
        // half-way to the edge, from below and above the apex value, down to a radius of 2^-30 (exact distances)
        for (double r : new double[] {50, 3, 0x1p-30}) {
            for (double side : new double[] {-1, 1}) {
                KnissSettings half = new KnissSettings(1550 + side * r / 2, r, 0, 1e6, 0.8, COLOR);
                assertTrue(kniss(half, Shading.NONE).classify(5.5, 1.5, 1.5, rgba), "r = " + r);
                assertEquals(0.4, rgba[3], 1e-9, "r = " + r);
            }
        }
        // on and beyond the edge: nothing
        assertFalse(kniss(new KnissSettings(1500, 50, 0, 1e6, 0.8, COLOR), Shading.NONE).classify(5.5, 1.5, 1.5, rgba));
        assertFalse(kniss(new KnissSettings(1499, 50, 0, 1e6, 0.8, COLOR), Shading.NONE).classify(5.5, 1.5, 1.5, rgba));
        // |g| = 100 outside [gradientMin, gradientMax]: nothing
        assertFalse(kniss(new KnissSettings(1550, 50, 100.5, 1e6, 0.8, COLOR), Shading.NONE).classify(5.5, 1.5, 1.5, rgba));
        assertTrue(kniss(new KnissSettings(1550, 50, 100, 100, 0.8, COLOR), Shading.NONE).classify(5.5, 1.5, 1.5, rgba));
    }

    @Test
    void levoyOpacityJustInsideTheContoursEdgeIsKept() {
        double[] rgba = new double[4];
        // width r·|g| = 100·r; |fv − f| = 100·r·(1 − 4e-7)
        for (double r : new double[] {0.5, 0.03}) {
            double width = 100 * r;
            double distance = width * (1 - 4e-7);
            assertTrue(levoy(new LevoySettings(1550 + distance, r, 0.6, COLOR)).classify(5.5, 1.5, 1.5, rgba), "r = " + r);
            assertEquals(0.6 * (1 - distance / width), rgba[3], 1e-12, "r = " + r);
        }
        // a quarter of the way to the edge, down to a radius of 2^-37 (width 100·2^-37: exact distances)
        for (double r : new double[] {0.5, 0.03, 0x1p-37}) {
            double width = 100 * r;
            assertTrue(levoy(new LevoySettings(1550 - width / 4, r, 0.6, COLOR)).classify(5.5, 1.5, 1.5, rgba), "r = " + r);
            assertEquals(0.45, rgba[3], 1e-9, "r = " + r);
            assertEquals(COLOR.b(), rgba[2], 0);
        }
        assertFalse(levoy(new LevoySettings(1600, 0.5, 0.6, COLOR)).classify(5.5, 1.5, 1.5, rgba));
    }

    @Test
    void knissShadesWithTheRampsNormal() {
        // the normal is ±x, perpendicular to the view down −z: N·L = 0, so Phong leaves ka·c and no specular
        Shading phong = new Shading(ShadingModel.PHONG, 0.3, 0.7, 0.2, 10);
        double[] rgba = new double[4];
        KnissSettings s = new KnissSettings(1550, 50, 0, 1e6, 0.8, COLOR);
        assertTrue(kniss(s, phong).classify(5.5, 1.5, 1.5, rgba));
        assertEquals(0.3 * COLOR.r(), rgba[0], 1e-7);
        assertEquals(0.3 * COLOR.g(), rgba[1], 1e-7);
        assertEquals(0.3 * COLOR.b(), rgba[2], 1e-7);
        assertEquals(0.8, rgba[3], 1e-12, "shading leaves the opacity");
        // viewed along x the normal faces the light: N·L = 1, ka + kd and the full specular
        KnissRay along = new KnissRay(new FramePreparation(RAMP).frame(scene(Mode.KNISS, 4, 4).kniss(s).step(1.0)
                .shading(phong).view(new View(90, 0, 0, 1, 0, 0)).build(), exact()));
        assertTrue(along.classify(5.5, 1.5, 1.5, rgba));
        assertEquals((0.3 + 0.7) * COLOR.r() + 0.2, rgba[0], 1e-6);
    }

    @Test
    void classificationsThatShowNothingLeaveEveryBrickEmpty() {
        Volume v = shorts(40, 20, 20, (i, j, k) -> 1000 + 30 * i + 5 * j);
        Volume flat = shorts(20, 20, 20, (i, j, k) -> 700);
        Scene.Builder base = scene(Mode.KNISS, 8, 8);
        EmptySpace none = new FramePreparation(v).frame(base.kniss(new KnissSettings(1500, 100, 0, 1e6, 0, COLOR)).build(),
                exact()).emptySpace;
        assertEquals(none.bricks().count(), none.invisibleCount(), "opacity 0: nothing visible");
        EmptySpace some = new FramePreparation(v).frame(base.kniss(new KnissSettings(1500, 100, 0, 1e6, 0.5, COLOR)).build(),
                exact()).emptySpace;
        assertTrue(some.invisibleCount() > 0 && some.invisibleCount() < some.bricks().count(), "a band of visible bricks");
        EmptySpace constant = new FramePreparation(flat).frame(base.kniss(new KnissSettings(700, 100, 0, 1e6, 0.5, COLOR))
                .build(), exact()).emptySpace;
        assertEquals(constant.bricks().count(), constant.invisibleCount(), "G = 0: the widget has no width anywhere");
        Scene.Builder lev = scene(Mode.LEVOY, 8, 8);
        EmptySpace levoyNone = new FramePreparation(v).frame(lev.levoy(new LevoySettings(1500, 2, 0, COLOR)).build(),
                exact()).emptySpace;
        assertEquals(levoyNone.bricks().count(), levoyNone.invisibleCount(), "levoy opacity 0: nothing visible");
        EmptySpace levoySome = new FramePreparation(v).frame(lev.levoy(new LevoySettings(1500, 2, 0.4, COLOR)).build(),
                exact()).emptySpace;
        assertTrue(levoySome.invisibleCount() > 0 && levoySome.invisibleCount() < levoySome.bricks().count());
        for (Filter f : new Filter[] {Filter.NEAREST, Filter.TRILINEAR}) {
            // the contour value is the largest voxel of the volume: its bricks stay visible
            EmptySpace top = new FramePreparation(v).frame(lev.interpolation(f).levoy(new LevoySettings(v.max(), 0, 0.4, COLOR))
                    .build(), exact()).emptySpace;
            assertTrue(top.invisibleCount() < top.bricks().count(), f.toString());
        }
    }
}
