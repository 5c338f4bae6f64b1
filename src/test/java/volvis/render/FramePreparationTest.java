package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.GradientVolume;
import volvis.volume.OnTheFlyGradients;
import volvis.volume.Volume;

/**
 * What a frame is built from: a frame is a pure function of (volume, scene, options) (DESIGN.md), so a renderer
 * that has rendered other scenes before, and kept their tables, classifications and gradients, gives every pixel
 * a fresh renderer gives; and what each mode's frame holds (gradients only where the scene reads them, the table
 * only for composite, the skipping of the mode's classification).
 */
class FramePreparationTest {
    /** A smooth field with a bright ball: every mode shows something and every brick kind occurs. */
    private static final Volume VOLUME = bytes(26, 22, 18, (i, j, k) -> {
        double r = Math.sqrt((i - 13) * (i - 13) + (j - 11) * (j - 11) + (k - 9) * (k - 9));
        return (int) Math.max(0, Math.min(255, 240 - 22 * r + 10 * Math.sin(i * 0.7) * Math.cos(j * 0.5)));
    });
    private static final TransferFunction A = tf(point(0, 0, 0, 0, 0), point(90, 0.9, 0.3, 0.1, 0),
            point(150, 0.2, 0.8, 0.3, 0.3), point(255, 1, 1, 1, 0.9));
    private static final TransferFunction B = tf(point(0, 0, 0, 0, 0), point(40, 0.1, 0.2, 0.9, 0.05),
            point(100, 1, 0.5, 0.2, 0), point(255, 1, 1, 0.5, 0.6));

    private record Shot(Scene scene, RenderOptions options) {
    }

    private static Scene.Builder base(Mode mode) {
        return scene(mode, 20, 18).view(new View(25, -15, 10, 1.1, 0, 0)).background(new Color3(0.1, 0.2, 0.3)).step(0.6);
    }

    @Test
    void aRendererThatRenderedOtherScenesGivesTheFreshRenderersPixels() {
        Shading phong = Shading.of(ShadingModel.PHONG);
        List<Shot> frames = new ArrayList<>();
        RenderOptions full = exact();
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).step(0.9).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).build(), full.withStepMultiplier(2)));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).spacing(new double[] {1, 1.5, 1}).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).spacing(new double[] {1, 1.5, 1}).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).spacing(new double[] {2, 1, 1}).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).interpolation(Filter.NEAREST).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(), full.withBlocks(4, true)));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).shading(phong).spacing(new double[] {1, 1, 2}).build(),
                full.withBlocks(4, true)));
        frames.add(new Shot(base(Mode.ISOSURFACE).iso(new IsoSettings(120.0, Color3.WHITE, true)).shading(phong).build(), full));
        frames.add(new Shot(base(Mode.ISOSURFACE).iso(new IsoSettings(200.0, Color3.WHITE, true)).shading(phong).build(), full));
        frames.add(new Shot(base(Mode.ISOSURFACE).iso(new IsoSettings(120.0, Color3.WHITE, true)).shading(phong).build(), full));
        LevoySettings levoy = new LevoySettings(150, 2, 0.6, new Color3(1, 0.8, 0.6));
        frames.add(new Shot(base(Mode.LEVOY).levoy(levoy).build(), full));
        frames.add(new Shot(base(Mode.LEVOY).levoy(new LevoySettings(80, 1, 0.6, Color3.WHITE)).build(), full));
        frames.add(new Shot(base(Mode.LEVOY).levoy(levoy).spacing(new double[] {1.5, 1, 1}).build(), full));
        KnissSettings kniss = new KnissSettings(150, 40, 0, 1e9, 0.7, new Color3(0.9, 0.9, 1));
        frames.add(new Shot(base(Mode.KNISS).kniss(kniss).build(), full));
        frames.add(new Shot(base(Mode.KNISS).kniss(new KnissSettings(60, 30, 1, 1e9, 0.7, Color3.WHITE)).build(), full));
        frames.add(new Shot(base(Mode.KNISS).kniss(kniss).build(), full.withBlocks(3, false)));
        frames.add(new Shot(base(Mode.MIP).build(), full));
        frames.add(new Shot(base(Mode.MIP).interpolation(Filter.TRICUBIC).build(), full));
        frames.add(new Shot(base(Mode.LMIP).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(B).build(), full));
        frames.add(new Shot(base(Mode.COMPOSITE).transferFunction(A).build(), full));
        RaycastRenderer kept = new RaycastRenderer(VOLUME);
        for (int n = 0; n < frames.size(); n++) {
            Shot f = frames.get(n);
            double[] expected = new RaycastRenderer(VOLUME).renderColors(f.scene(), f.options());
            double[] actual = kept.renderColors(f.scene(), f.options());
            int shown = 0;
            for (int i = 0; i < expected.length; i++) {
                assertEquals(expected[i], actual[i], 0, "frame " + n + " (" + f.scene().mode() + ") channel " + i);
                shown += Math.abs(expected[i] - (i % 3 == 0 ? 0.1 : i % 3 == 1 ? 0.2 : 0.3)) > 1e-3 ? 1 : 0;
            }
            assertTrue(shown > 0, "frame " + n + " shows the volume");
        }
    }

    @Test
    void aFilterChangeRebuildsTheValueBounds() {
        // Catmull-Rom undershoots next to the steps, where only the undershoot is visible: bounds kept from the
        // trilinear frame (the voxels' own range) would skip those bricks
        Volume steps = shorts(26, 20, 18, (i, j, k) -> i == 0 && j == 0 && k == 0 ? 0 : (i > 12 && j > 6 && j < 14 ? 3000 : 1000));
        TransferFunction undershoot = tf(point(0, 0, 0, 0, 0), point(850, 0, 0, 0, 0), point(900, 1, 0.3, 0.1, 0.8),
                point(990, 1, 0.3, 0.1, 0.8), point(995, 0, 0, 0, 0));
        RaycastRenderer kept = new RaycastRenderer(steps);
        Scene.Builder b = scene(Mode.COMPOSITE, 24, 20).transferFunction(undershoot).step(0.5);
        for (Filter f : new Filter[] {Filter.TRILINEAR, Filter.TRICUBIC, Filter.NEAREST, Filter.TRICUBIC}) {
            Scene s = b.interpolation(f).build();
            double[] expected = new RaycastRenderer(steps).renderColors(s, exact());
            double[] actual = kept.renderColors(s, exact());
            for (int i = 0; i < expected.length; i++) {
                assertEquals(expected[i], actual[i], 0, f + " channel " + i);
            }
        }
    }

    @Test
    void eachFrameHoldsWhatItsModeReads() {
        FramePreparation p = new FramePreparation(VOLUME);
        Shading phong = Shading.of(ShadingModel.PHONG);
        Frame composite = p.frame(base(Mode.COMPOSITE).transferFunction(A).build(), exact());
        assertNotNull(composite.transferTable);
        assertNull(composite.gradients, "unshaded composite reads no gradients");
        assertEquals(0, composite.largestGradient, 0);
        assertNotNull(composite.emptySpace);
        Frame mip = p.frame(base(Mode.MIP).shading(phong).build(), exact());
        assertNull(mip.transferTable);
        assertNull(mip.gradients, "MIP never reads gradients");
        assertNotNull(mip.emptySpace);
        Frame slicer = p.frame(base(Mode.SLICER).build(), exact());
        assertNull(slicer.emptySpace, "the slicer skips nothing");
        assertNull(p.frame(base(Mode.LMIP).build(), exact()).emptySpace, "LMIP skips nothing");
        Frame shaded = p.frame(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(), exact());
        assertTrue(shaded.gradients instanceof GradientVolume, "a small volume's full frames read stored gradients");
        assertEquals(0, shaded.largestGradient, 0, "composite does not read G");
        Frame drag = p.frame(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(),
                exact().withBlocks(FramePreparation.PER_SAMPLE_GRADIENTS_FROM_BLOCK, true));
        assertTrue(drag.gradients instanceof OnTheFlyGradients, "coarse interactive blocks read per-sample gradients");
        Frame fine = p.frame(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(),
                exact().withBlocks(FramePreparation.PER_SAMPLE_GRADIENTS_FROM_BLOCK - 1, true));
        assertTrue(fine.gradients instanceof GradientVolume, "finer blocks keep the stored ones");
        Frame stored = p.frame(base(Mode.COMPOSITE).transferFunction(A).shading(phong).build(),
                exact().withBlocks(6, true).withGradientStorage(GradientStorage.STORED));
        assertTrue(stored.gradients instanceof GradientVolume, "asked for stored gradients");
        Frame perSample = p.frame(base(Mode.LEVOY).levoy(new LevoySettings(150, 2, 0.6, Color3.WHITE)).build(),
                exact().withGradientStorage(GradientStorage.PER_SAMPLE));
        assertTrue(perSample.gradients instanceof OnTheFlyGradients);
        double g = VOLUME.gradients().maxMagnitude();
        assertTrue(g > 0);
        assertEquals(g, perSample.largestGradient, 1e-4 * g, "G from per-sample gradients");
        Frame kniss = p.frame(base(Mode.KNISS).kniss(new KnissSettings(150, 40, 0, 1e9, 0.7, Color3.WHITE))
                .build(), exact().withGradientStorage(GradientStorage.STORED));
        assertEquals(g, kniss.largestGradient, 0, "G from stored gradients");
        assertTrue(kniss.gradients instanceof GradientVolume);
    }

    @Test
    void framesOfOneScenesSettingsShareTheirTablesAndClassifications() {
        FramePreparation p = new FramePreparation(VOLUME);
        Scene a = base(Mode.COMPOSITE).transferFunction(A).build();
        Scene b = base(Mode.COMPOSITE).transferFunction(B).build();
        Frame first = p.frame(a, exact());
        assertSame(first.transferTable, p.frame(a, exact()).transferTable);
        assertSame(first.emptySpace, p.frame(a, exact()).emptySpace);
        Frame other = p.frame(b, exact());
        assertNotSame(first.transferTable, other.transferTable);
        assertNotSame(first.emptySpace, other.emptySpace);
        assertSame(first.transferTable, p.frame(a, exact()).transferTable, "the last two tables are kept");
        assertSame(first.emptySpace, p.lastClassified(), "and the last two classifications");
        assertSame(other.emptySpace, p.frame(b, exact()).emptySpace);
        // a third table pushes the oldest out
        Scene c = base(Mode.COMPOSITE).transferFunction(A).step(0.8).build();
        p.frame(b, exact());
        p.frame(c, exact());
        assertNotSame(first.transferTable, p.frame(a, exact()).transferTable);
        // the spaced volume is kept while the spacing stays
        Scene spaced = base(Mode.COMPOSITE).transferFunction(A).spacing(new double[] {1, 2, 1}).build();
        Volume v = p.volumeFor(spaced);
        assertSame(v, p.volumeFor(base(Mode.MIP).spacing(new double[] {1, 2, 1}).build()));
        assertEquals(2, v.spacing(1), 0);
        assertSame(VOLUME, p.volumeFor(a), "no spacing in the scene: the loaded volume");
        assertFalse(p.volumeFor(base(Mode.MIP).spacing(new double[] {1, 3, 1}).build()) == v);
    }

    @Test
    void everySkippingModesFrameHasItsClassificationAndNoneWithoutSkipping() {
        FramePreparation p = new FramePreparation(VOLUME);
        Scene[] scenes = {base(Mode.COMPOSITE).transferFunction(A).build(), base(Mode.MIP).build(),
                base(Mode.ISOSURFACE).iso(new IsoSettings(200.0, Color3.WHITE, true)).build(),
                base(Mode.LEVOY).levoy(new LevoySettings(150, 2, 0.6, Color3.WHITE)).build(),
                base(Mode.KNISS).kniss(new KnissSettings(150, 40, 0, 1e9, 0.7, Color3.WHITE)).build()};
        for (Scene s : scenes) {
            EmptySpace space = p.frame(s, exact()).emptySpace;
            assertNotNull(space, s.mode().key());
            if (s.mode() != Mode.MIP) {
                assertTrue(space.invisibleCount() > 0, s.mode().key() + ": some bricks hold nothing visible");
            }
        }
        p.skipEmptySpace(false);
        for (Scene s : scenes) {
            assertNull(p.frame(s, exact()).emptySpace, s.mode().key() + " without skipping");
        }
    }

    @Test
    void automaticStorageKeepsGradientsThatFitAQuarterOfTheHeap() {
        Volume small = bytes(4, 4, 4, (i, j, k) -> i);
        assertTrue(FramePreparation.storesGradients(small, GradientStorage.AUTO));
        assertFalse(FramePreparation.storesGradients(small, GradientStorage.PER_SAMPLE));
        // 12 bytes a voxel beyond a quarter of the heap: computed per sample (the volume itself is a twelfth of that)
        long voxels = Runtime.getRuntime().maxMemory() / 4 / 12 + 1;
        int depth = (int) (voxels / (256 * 256)) + 1;
        Volume big = Volume.ofBytes("big", new int[] {256, 256, depth}, new double[] {1, 1, 1}, new byte[256 * 256 * depth]);
        assertFalse(FramePreparation.storesGradients(big, GradientStorage.AUTO));
        assertTrue(FramePreparation.storesGradients(big, GradientStorage.STORED));
        assertFalse(big.hasGradients());
    }

    @Test
    void aFrameThatNeedsGradientsRefusesNone() {
        Scene levoy = base(Mode.LEVOY).levoy(new LevoySettings(150, 2, 0.6, Color3.WHITE)).build();
        assertThrows(IllegalArgumentException.class,
                () -> new Frame(levoy, exact(), VOLUME, null, null, 0, null));
    }

    @Test
    void theSimpleFrameReadsStoredGradientsOnlyWhereTheSceneNeedsThem() {
        Volume fresh = bytes(6, 6, 6, (i, j, k) -> 7 * i + 3 * j + k);
        Frame mip = new Frame(base(Mode.MIP).shading(Shading.of(ShadingModel.PHONG)).build(), exact(), fresh, null);
        assertNull(mip.gradients);
        assertEquals(0, mip.largestGradient, 0);
        assertFalse(fresh.hasGradients(), "a MIP frame computes no gradients");
        assertNull(mip.emptySpace, "nor skips");
        Frame levoy = new Frame(base(Mode.LEVOY).levoy(new LevoySettings(50, 1, 0.5, Color3.WHITE)).build(), exact(), fresh,
                null);
        assertSame(fresh.gradients(), levoy.gradients);
        // G of the field (7, 3, 1) everywhere (central and one-sided differences of a linear field)
        assertEquals(Math.sqrt(59), levoy.largestGradient, 1e-5);
    }
}
