package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.awaitCurrentFrame;
import static volvis.gui.GuiTestSupport.capture;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.Component;
import java.awt.Container;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JRadioButton;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.cli.Main;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.SceneIO;
import volvis.scene.ShadingModel;
import volvis.volume.Volume;

/**
 * How rendering feels in the real window, driven by real mouse events (java.awt.Robot): a frame on its way shows
 * in the status line, the progress bar and a dimmed picture until it arrives; the wheel gets quick frames and then
 * a full one; a surface mode opens shaded at the histogram's valley, and the scene saved then renders the same
 * picture on the command line.
 */
class RenderFeelGuiTest {
    static final Path SCREENSHOTS = Path.of("target", "gui-screenshots");

    private VolVisApplication app;
    /** While set, full frames wait for it (a stand-in for a slow frame). */
    private volatile CountDownLatch gate;

    @AfterEach
    void stop() throws Exception {
        CountDownLatch g = gate;
        if (g != null) {
            g.countDown();
        }
        GuiTestSupport.close(app);
    }

    private VolVisApplication openSlowable(Path dataset) throws Exception {
        GuiTestSupport.assumeDisplay();
        Assumptions.assumeTrue(Files.isRegularFile(dataset), "shared datasets not present");
        FrameRenderer slowable = (renderer, scene, options, cancelled) -> {
            CountDownLatch g = gate;
            if (g != null && options.blockSize() == 1) {
                try {
                    g.await(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
            return renderer.render(scene, options, cancelled);
        };
        VolVisApplication a = onEdt(() -> {
            VolVisApplication v = new VolVisApplication(slowable);
            v.renderPanel().setViewSize(200, 160);
            v.frame().pack();
            v.frame().setLocation(0, 0);
            v.frame().setVisible(true);
            return v;
        });
        onEdt(() -> a.openVolume(dataset)).get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        runOnEdt(() -> {
            a.renderPanel().setShowBoundingBox(false);
            a.renderPanel().setShowAxes(false);
        });
        return a;
    }

    /** Clicks the centre of {@code c} with the left button, as a user would. */
    static void click(Robot robot, Component c) throws Exception {
        Point p = onEdt(() -> {
            Point at = c.getLocationOnScreen();
            return new Point(at.x + c.getWidth() / 2, at.y + c.getHeight() / 2);
        });
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /** Clicks tab {@code index} of the application's tabs. */
    static void clickTab(Robot robot, VolVisApplication app, int index) throws Exception {
        Point p = onEdt(() -> {
            Rectangle r = app.tabs().getBoundsAt(index);
            Point at = app.tabs().getLocationOnScreen();
            return new Point(at.x + r.x + r.width / 2, at.y + r.y + r.height / 2);
        });
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    static JRadioButton modeButton(Container c, Mode m) {
        List<AbstractButton> found = new ArrayList<>();
        collect(c, m.key(), found);
        return found.isEmpty() ? null : (JRadioButton) found.get(0);
    }

    private static void collect(Container c, String text, List<AbstractButton> out) {
        for (Component child : c.getComponents()) {
            if (child instanceof JRadioButton b && text.equals(b.getText())) {
                out.add(b);
            }
            if (child instanceof Container inner) {
                collect(inner, text, out);
            }
        }
    }

    static void screenshot(VolVisApplication app, String name) throws Exception {
        Rectangle r = onEdt(() -> app.frame().getBounds());
        BufferedImage img = new Robot().createScreenCapture(r);
        Files.createDirectories(SCREENSHOTS);
        ImageIO.write(img, "png", SCREENSHOTS.resolve(name).toFile());
    }

    private static double meanLevel(int[] argb) {
        double sum = 0;
        for (int p : argb) {
            sum += (p >> 16 & 0xFF) + (p >> 8 & 0xFF) + (p & 0xFF);
        }
        return sum / (3.0 * argb.length);
    }

    @Test
    void switchingModeShowsTheBusyStateUntilTheFrameArrives() throws Exception {
        app = openSlowable(GuiTestSupport.HEAD_CT);
        Frame before = awaitCurrentFrame(app);
        int[] shownBefore = capture(app);
        assertFalse(onEdt(() -> app.renderPanel().isStale()));
        assertFalse(onEdt(() -> app.renderProgressShown()));
        Robot robot = new Robot();
        clickTab(robot, app, 1);
        JRadioButton mip = onEdt(() -> modeButton(app.raycasterPanel(), Mode.MIP));
        assertNotNull(mip);
        gate = new CountDownLatch(1);
        click(robot, mip);
        waitFor("the mode switch", () -> app.state().scene().mode() == Mode.MIP);
        waitFor("the busy state", () -> app.statusText().equals("Rendering mip…") && app.renderProgressShown()
                && app.renderPanel().isStale());
        // the frame has not arrived: the old picture stays, dimmed
        assertEquals(before, onEdt(() -> app.renderPanel().shownFrame()));
        int[] dimmed = capture(app);
        assertEquals(meanLevel(shownBefore) * 0.5, meanLevel(dimmed), 1.0, "the old picture at half brightness");
        screenshot(app, "busy-rendering.png");
        gate.countDown();
        Frame after = awaitCurrentFrame(app);
        assertEquals(Mode.MIP, after.scene().mode());
        waitFor("the busy state to clear", () -> !app.renderPanel().isStale() && !app.renderProgressShown()
                && app.statusText().startsWith("mip, "));
        Volume v = onEdt(() -> app.state().spacedVolume());
        assertArrayEquals(new RaycastRenderer(v).render(after.scene(), RenderOptions.full()), capture(app),
                "the new frame, undimmed");
    }

    @Test
    void theWheelGetsQuickFramesAndThenAFullOne() throws Exception {
        app = openSlowable(GuiTestSupport.HEAD_CT);
        Frame before = awaitCurrentFrame(app);
        List<Frame> seen = new ArrayList<>();
        gate = new CountDownLatch(1); // full frames wait: only quick frames can reach the view meanwhile
        Robot robot = new Robot();
        Component view = onEdt(() -> app.renderPanel().getComponent(0));
        Point p = onEdt(() -> {
            Point at = view.getLocationOnScreen();
            return new Point(at.x + view.getWidth() / 2, at.y + view.getHeight() / 2);
        });
        // a wheel event the window did not get (the scene's zoom stays) is sent again, twice at most
        double zoom = before.scene().view().zoom();
        for (int attempt = 0; attempt < 3 && onEdt(() -> app.state().scene().view().zoom()) == zoom; attempt++) {
            robot.mouseMove(p.x, p.y);
            robot.mouseWheel(-2);
            for (int i = 0; i < 20 && onEdt(() -> app.state().scene().view().zoom()) == zoom; i++) {
                Thread.sleep(25);
            }
        }
        waitFor("a quick frame of the zoomed view", () -> {
            Frame f = app.renderPanel().shownFrame();
            if (f != null && f != before && !seen.contains(f)) {
                seen.add(f);
            }
            return f != null && f.interactive() && f.scene().view().zoom() > before.scene().view().zoom();
        });
        gate.countDown();
        Frame full = awaitCurrentFrame(app);
        assertFalse(full.interactive());
        assertTrue(full.scene().view().zoom() > before.scene().view().zoom());
    }

    @Test
    void isosurfaceOpensShadedAtTheValleyAndTheSavedSceneRendersTheSameOnTheCommandLine(@TempDir Path dir)
            throws Exception {
        app = openSlowable(GuiTestSupport.HEAD_CT);
        awaitCurrentFrame(app);
        Robot robot = new Robot();
        clickTab(robot, app, 1);
        click(robot, onEdt(() -> modeButton(app.raycasterPanel(), Mode.ISOSURFACE)));
        waitFor("isosurface", () -> app.state().scene().mode() == Mode.ISOSURFACE);
        Frame f = awaitCurrentFrame(app);
        assertEquals(ShadingModel.PHONG, f.scene().shading().model(), "opens shaded");
        Volume v = onEdt(() -> app.state().volume());
        assertEquals(volvis.volume.HistogramValley.of(v), f.scene().iso().value(), 1e-9, "at the valley");
        screenshot(app, "isosurface-opened.png");
        int[] view = capture(app);
        Path scene = dir.resolve("iso.json");
        runOnEdt(() -> {
            try {
                app.saveScene(scene);
            } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        });
        Scene read = SceneIO.read(scene);
        assertEquals(ShadingModel.PHONG, read.shading().model());
        assertEquals(f.scene().iso().value(), read.iso().value());
        Path png = dir.resolve("iso.png");
        java.io.ByteArrayOutputStream sink = new java.io.ByteArrayOutputStream();
        java.io.PrintStream quiet = new java.io.PrintStream(sink, true, java.nio.charset.StandardCharsets.UTF_8);
        assertEquals(0, Main.run(new String[] {"render", scene.toString(), "-o", png.toString()}, quiet, quiet),
                sink.toString(java.nio.charset.StandardCharsets.UTF_8));
        BufferedImage cli = ImageIO.read(png.toFile());
        assertEquals(f.width(), cli.getWidth());
        int[] cliPixels = cli.getRGB(0, 0, cli.getWidth(), cli.getHeight(), null, 0, cli.getWidth());
        for (int i = 0; i < cliPixels.length; i++) {
            cliPixels[i] |= 0xFF000000;
        }
        assertArrayEquals(view, cliPixels, "the command line renders the picture the window shows");
    }

}
