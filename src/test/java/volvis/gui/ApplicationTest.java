package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.awaitCurrentFrame;
import static volvis.gui.GuiTestSupport.capture;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.swing.JDialog;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.scene.Color3;
import volvis.scene.ControlPoint;
import volvis.scene.KnissSettings;
import volvis.scene.Mode;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.Scene;
import volvis.scene.SceneIO;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * The real window on a shared dataset with the real renderer: every mode, TF edits, the view
 * against headless renders, scene saving and a corrupt file.
 */
class ApplicationTest {
    private static final Path DATASET = GuiTestSupport.HEAD_CT;

    private VolVisApplication app;

    @BeforeEach
    void start() throws Exception {
        app = GuiTestSupport.openOn(DATASET);
        runOnEdt(() -> app.renderPanel().setShowBoundingBox(false));
        runOnEdt(() -> app.renderPanel().setShowAxes(false));
    }

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    /** The view (read back from GL) shows exactly the headless render of the model's scene. */
    private void assertViewIsHeadlessRender(String what) throws Exception {
        Frame f = awaitCurrentFrame(app);
        int[] seen = capture(app);
        Volume v = onEdt(() -> app.state().spacedVolume());
        int[] expected = new RaycastRenderer(v).render(f.scene(), RenderOptions.full());
        assertArrayEquals(expected, seen, what + ": the view shows the headless render");
        long distinct = java.util.Arrays.stream(seen).distinct().count();
        assertTrue(distinct > 1, what + ": the image is not blank");
    }

    @Test
    void everyModeShowsTheHeadlessRender() throws Exception {
        assertEquals("VolVis — " + onEdt(() -> app.state().volume().name()), onEdt(() -> app.frame().getTitle()));
        Scene s0 = onEdt(() -> app.state().scene());
        assertEquals(onEdt(() -> app.renderPanel().renderSize().width), s0.width());
        for (Mode m : Mode.values()) {
            runOnEdt(() -> app.raycasterPanel().selectMode(m));
            assertEquals(m, onEdt(() -> app.state().scene().mode()));
            assertViewIsHeadlessRender(m.key());
        }
    }

    @Test
    void transferFunctionEditsReachTheView() throws Exception {
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.COMPOSITE));
        runOnEdt(() -> {
            TransferFunctionEditor ed = app.transferFunctionPanel().editor();
            int i = ed.addPoint(new ControlPoint(1500, new Color3(0.2, 0.6, 1), 0.4));
            ed.movePoint(i, 1700, 0.5, true); // a drag: interactive frame, then the release
            app.state().refine();
        });
        Scene s = onEdt(() -> app.state().scene());
        assertTrue(s.transferFunction().points().stream().anyMatch(p -> p.value() == 1700 && p.opacity() == 0.5));
        assertViewIsHeadlessRender("composite after a TF edit");
        runOnEdt(() -> app.state().undoTf());
        assertTrue(onEdt(() -> app.state().scene().transferFunction().points().stream()
                .noneMatch(p -> p.value() == 1700)), "undo removes the edit");
        runOnEdt(() -> {
            app.raycasterPanel().selectMode(Mode.KNISS);
            KnissSettings k = app.state().scene().kniss();
            app.transferFunction2DPanel().editor().setKniss(new KnissSettings(k.value() * 1.1, k.radius(),
                    k.gradientMin(), k.gradientMax(), 0.8, new Color3(1, 0.5, 0.2)), false);
        });
        assertEquals(0.8, onEdt(() -> app.state().scene().kniss().opacity()));
        assertViewIsHeadlessRender("kniss after a triangle edit");
    }

    @Test
    void savedSceneRoundTripsAndRendersTheView(@TempDir Path dir) throws Exception {
        runOnEdt(() -> {
            app.raycasterPanel().selectMode(Mode.ISOSURFACE);
            app.state().update(app.state().scene().toBuilder().view(new volvis.scene.View(30, 20, 5, 1.2, 3, -2))
                    .build(), false);
        });
        Frame f = awaitCurrentFrame(app);
        int[] seen = capture(app);
        Path file = dir.resolve("view.json");
        runOnEdt(() -> {
            try {
                app.saveScene(file);
            } catch (java.io.IOException e) {
                throw new IllegalStateException(e);
            }
        });
        Scene read = SceneIO.read(file);
        assertEquals(f.scene().mode(), read.mode());
        assertEquals(f.scene().view(), read.view());
        assertEquals(f.scene().width(), read.width());
        Volume v = read.applySpacing(VolumeIO.read(read.volume()));
        int[] fromFile = new RaycastRenderer(v).render(read, RenderOptions.full());
        assertArrayEquals(seen, fromFile, "the saved scene renders the picture in the view");

        // The same file through the command line, as a user would: `volvis render view.json -o view.png`.
        Path png = dir.resolve("view.png");
        java.io.ByteArrayOutputStream err = new java.io.ByteArrayOutputStream();
        int status = volvis.cli.Main.run(new String[] {"render", file.toString(), "-o", png.toString()},
                new java.io.PrintStream(new java.io.ByteArrayOutputStream()), new java.io.PrintStream(err));
        assertEquals(0, status, "volvis render: " + err);
        java.awt.image.BufferedImage image = javax.imageio.ImageIO.read(png.toFile());
        assertEquals(f.width(), image.getWidth());
        assertEquals(f.height(), image.getHeight());
        int[] rendered = image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
        for (int i = 0; i < seen.length; i++) {
            assertEquals(seen[i] & 0xFFFFFF, rendered[i] & 0xFFFFFF, "pixel " + i + " of the CLI's PNG");
        }
    }

    @Test
    void exportRendersTheSceneShownAtALargerSize(@TempDir Path dir) throws Exception {
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.MIP));
        Frame f = awaitCurrentFrame(app);
        Path png = dir.resolve("big.png");
        CompletableFuture<Void> export = onEdt(() -> app.exportImage(png, 2 * f.width(), 2 * f.height()));
        export.get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        java.awt.image.BufferedImage image = javax.imageio.ImageIO.read(png.toFile());
        assertEquals(2 * f.width(), image.getWidth());
        assertEquals(2 * f.height(), image.getHeight());
        Scene big = f.scene().toBuilder().image(2 * f.width(), 2 * f.height()).build();
        Volume v = onEdt(() -> app.state().spacedVolume());
        int[] expected = new RaycastRenderer(v).render(big, RenderOptions.full());
        int[] written = image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i] & 0xFFFFFF, written[i] & 0xFFFFFF, "pixel " + i + " of the exported PNG");
        }
    }

    @Test
    void openedSceneKeepsItsImageSize(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("wide.json");
        Files.writeString(file, "{\"volume\": \"" + DATASET.toAbsolutePath().toString().replace("\\", "/")
                + "\", \"image\": [300, 140], \"mode\": \"mip\", \"view\": {\"azimuth\": 40}}");
        CompletableFuture<VolumeLoader.Loaded> load = onEdt(() -> app.openScene(file));
        load.get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        Scene shown = onEdt(() -> app.state().scene());
        assertEquals(300, shown.width(), "the scene's image width survives opening");
        assertEquals(140, shown.height(), "the scene's image height survives opening");
        assertEquals(40, shown.view().azimuth());
        assertViewIsHeadlessRender("opened scene");
    }

    @Test
    void corruptFileShowsTheReaderMessageAndKeepsTheVolume(@TempDir Path dir) throws Exception {
        Frame before = awaitCurrentFrame(app);
        Volume loaded = onEdt(() -> app.state().volume());
        Path bad = dir.resolve("broken.fld");
        Files.writeString(bad, "# AVS field file\nndim=3\ndim1=64\ndim2=64\ndim3=93\ndata=short\n\f\fshort");
        CompletableFuture<VolumeLoader.Loaded> load = onEdt(() -> app.openVolume(bad));
        waitFor("the error dialog", () -> GuiTestSupport.visibleDialog() != null);
        JDialog dialog = onEdt(GuiTestSupport::visibleDialog);
        assertNotNull(dialog);
        String text = onEdt(() -> GuiTestSupport.text(dialog));
        assertTrue(text.contains("broken.fld"), "the dialog names the file: " + text);
        runOnEdt(dialog::dispose);
        waitFor("the load to finish", load::isDone);
        assertTrue(load.isCompletedExceptionally());
        assertSame(loaded, onEdt(() -> app.state().volume()), "the earlier volume stays loaded");
        runOnEdt(() -> app.state().refine());
        Frame after = awaitCurrentFrame(app);
        assertArrayEquals(before.argb(), after.argb(), "and is still shown");
    }

    @Test
    void contradictingChannelCountOffersTheOneChannelReading() throws Exception {
        Path teddy = Path.of("..", "shared", "datasets", "volvis", "original", "Teddybear.mhd");
        Assumptions.assumeTrue(Files.isRegularFile(teddy), "shared datasets not present");
        CompletableFuture<VolumeLoader.Loaded> load = onEdt(() -> app.openVolume(teddy));
        waitFor("the question", () -> GuiTestSupport.visibleDialog() != null);
        JDialog dialog = onEdt(GuiTestSupport::visibleDialog);
        String text = onEdt(() -> GuiTestSupport.text(dialog));
        assertTrue(text.contains("ElementNumberOfChannels = 4") && text.contains("one channel"), text);
        runOnEdt(() -> findButton(dialog, "Yes").doClick());
        VolumeLoader.Loaded loaded = load.get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        assertArrayEquals(new int[] {128, 128, 62}, loaded.volume().dims());
        assertEquals("Teddybear.mhd", onEdt(() -> app.state().volume().name()));
        assertViewIsHeadlessRender("teddy bear read as one channel");
    }

    private static javax.swing.AbstractButton findButton(java.awt.Container c, String label) {
        for (java.awt.Component child : c.getComponents()) {
            if (child instanceof javax.swing.AbstractButton b && label.equals(b.getText())) {
                return b;
            }
            if (child instanceof java.awt.Container inner) {
                javax.swing.AbstractButton found = findButton(inner, label);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }
}
