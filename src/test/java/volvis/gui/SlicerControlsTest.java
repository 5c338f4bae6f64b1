package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.awaitCurrentFrame;
import static volvis.gui.GuiTestSupport.capture;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.plaf.basic.BasicSliderUI;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.cli.Main;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.SceneIO;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.View;
import volvis.volume.Volume;

/**
 * The slicer browsed as a Fiji user would, in the real window with mouse and keyboard events from a Robot:
 * axis z, the slice slider dragged, window level and width typed, the scene saved and rendered by the
 * command line.
 */
class SlicerControlsTest {
    private VolVisApplication app;
    private Robot robot;

    @BeforeEach
    void start() throws Exception {
        app = GuiTestSupport.openOn(GuiTestSupport.HEAD_CT);
        robot = new Robot();
        robot.setAutoDelay(15);
        runOnEdt(() -> {
            app.renderPanel().setShowBoundingBox(false);
            app.renderPanel().setShowAxes(false); // the view is compared with a headless render
            app.frame().setSize(1100, 1000);
            app.frame().validate();
            app.tabs().setSelectedComponent(app.raycasterPanel());
        });
        awaitCurrentFrame(app);
    }

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    private SlicerControls controls() {
        return app.raycasterPanel().slicerControls();
    }

    /** Scrolls {@code c} into view and returns its centre on the screen. */
    private Point onScreen(JComponent c, int x, int y) throws Exception {
        runOnEdt(() -> c.scrollRectToVisible(new Rectangle(0, 0, c.getWidth(), c.getHeight())));
        robot.waitForIdle();
        return onEdt(() -> {
            Point p = c.getLocationOnScreen();
            return new Point(p.x + x, p.y + y);
        });
    }

    private void click(JComponent c) throws Exception {
        Point p = onScreen(c, onEdt(c::getWidth) / 2, onEdt(c::getHeight) / 2);
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /** Types into a spinner's field, replacing its text; the number is committed when the focus leaves. */
    private void type(JSpinner field, String text) throws Exception {
        JComponent editor = ((JSpinner.DefaultEditor) onEdt(field::getEditor)).getTextField();
        click(editor);
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_A);
        robot.keyRelease(KeyEvent.VK_A);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        for (char ch : text.toCharArray()) {
            int code = KeyEvent.getExtendedKeyCodeForChar(ch);
            robot.keyPress(code);
            robot.keyRelease(code);
        }
        robot.waitForIdle();
    }

    /** The x (in the slider) whose value is {@code value}: the first x the slider's UI maps to it or beyond. */
    private static int xFor(JSlider slider, int value) throws Exception {
        return onEdt(() -> {
            BasicSliderUI ui = (BasicSliderUI) slider.getUI();
            for (int x = 0; x < slider.getWidth(); x++) {
                if (ui.valueForXPosition(x) >= value) {
                    return x;
                }
            }
            return slider.getWidth() - 1;
        });
    }

    /** The view shows exactly the headless render of the model's scene; returns those pixels. */
    private int[] assertViewIsHeadlessRender(String what) throws Exception {
        Frame f = awaitCurrentFrame(app);
        int[] seen = capture(app);
        Volume v = onEdt(() -> app.state().spacedVolume());
        assertArrayEquals(new RaycastRenderer(v).render(f.scene(), RenderOptions.full()), seen, what);
        assertTrue(Arrays.stream(seen).distinct().count() > 10, what + ": the image shows the data");
        return seen;
    }

    @Test
    void browsingSlicesWithTheSliderAndWindowingThemReachesTheViewAndTheSavedScene(@TempDir Path dir)
            throws Exception {
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.SLICER));
        awaitCurrentFrame(app);
        assertTrue(onEdt(() -> controls().positionSlider().isShowing()), "the slice controls show for the slicer");

        // axis z from the combo box, by mouse and keyboard
        click(onEdt(() -> controls().axisChoice()));
        for (int i = 0; i < 3; i++) { // view → x → y → z
            robot.keyPress(KeyEvent.VK_DOWN);
            robot.keyRelease(KeyEvent.VK_DOWN);
        }
        robot.keyPress(KeyEvent.VK_ENTER);
        robot.keyRelease(KeyEvent.VK_ENTER);
        robot.waitForIdle();
        waitFor("axis z", () -> app.state().scene().slice().axis() == SliceAxis.Z);
        Scene s = onEdt(() -> app.state().scene());
        Volume v = onEdt(() -> app.state().spacedVolume());
        assertEquals(new Slice(SliceAxis.Z, v.extent(2) / 2), s.slice(), "a new axis starts at the middle");
        assertEquals(0, s.view().azimuth());
        assertEquals(0, s.view().elevation(), "the view turns to look along -z");
        int[] middle = assertViewIsHeadlessRender("axis z, middle slice");

        // drag the slider's thumb to a quarter of the range
        JSlider slider = onEdt(() -> controls().positionSlider());
        int from = onEdt(slider::getValue);
        int target = SlicerControls.SLIDER_STEPS / 4;
        Point start = onScreen(slider, xFor(slider, from),
                onEdt(slider::getHeight) / 2);
        Point end = onScreen(slider, xFor(slider, target),
                onEdt(slider::getHeight) / 2);
        robot.mouseMove(start.x, start.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int k = 1; k <= 10; k++) {
            robot.mouseMove(start.x + (end.x - start.x) * k / 10, start.y);
        }
        robot.waitForIdle();
        assertTrue(onEdt(slider::getValueIsAdjusting), "still dragging");
        waitFor("frames while dragging", () -> app.state().scene().slice().position() < v.extent(2) / 2);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        waitFor("the slider's value", () -> !slider.getValueIsAdjusting());
        double position = onEdt(() -> app.state().scene().slice().position());
        int reached = onEdt(slider::getValue);
        assertEquals(v.extent(2) * reached / SlicerControls.SLIDER_STEPS, position, 1e-9, "the slider's value is the position");
        assertTrue(Math.abs(reached - target) <= SlicerControls.SLIDER_STEPS / 50, "the thumb followed the mouse: " + reached);
        assertEquals(position, onEdt(() -> ((Number) controls().positionField().getValue()).doubleValue()), 1e-9,
                "the field shows the position");
        int[] lower = assertViewIsHeadlessRender("axis z after the drag");
        assertFalse(Arrays.equals(middle, lower), "another slice is shown");
        // the right slice: a scene file written by hand with that plane renders the same pixels
        Scene byHand = SceneIO.read("{\"volume\": \"" + GuiTestSupport.HEAD_CT.toAbsolutePath() + "\", \"image\": ["
                + s.width() + ", " + s.height() + "], \"mode\": \"slicer\", \"slice\": {\"axis\": \"z\", \"position\": "
                + position + "}}", dir, "by-hand.json");
        assertArrayEquals(new RaycastRenderer(v).render(byHand, RenderOptions.full()), lower, "the slice at z = " + position);

        // window: level and width typed, each committed by leaving its field
        assertNull(onEdt(() -> app.state().scene().window()));
        assertFalse(onEdt(() -> controls().resetWindowButton().isEnabled()), "nothing to reset yet");
        type(onEdt(() -> controls().levelField()), "1100");
        type(onEdt(() -> controls().widthField()), "400"); // clicking here moved the focus out of level
        click(onEdt(() -> controls().axisChoice()));
        robot.keyPress(KeyEvent.VK_ESCAPE);
        robot.keyRelease(KeyEvent.VK_ESCAPE);
        waitFor("the typed window", () -> new GrayWindow(1100, 400).equals(app.state().scene().window()));
        int[] windowed = assertViewIsHeadlessRender("windowed slice");
        assertFalse(Arrays.equals(lower, windowed), "the window changes the picture");
        long saturated = Arrays.stream(windowed).filter(p -> p == 0xFFFFFFFF).count();
        assertTrue(saturated > 0, "values above level + width/2 are white");
        Path screenshot = Path.of("target", "screenshots", "slicer-controls-test.png");
        Files.createDirectories(screenshot.getParent());
        Rectangle bounds = onEdt(() -> app.frame().getBounds());
        BufferedImage shot = robot.createScreenCapture(bounds);
        ImageIO.write(shot, "png", screenshot.toFile());

        // saved and rendered by `volvis render`: the same pixels
        Path file = dir.resolve("slice.json");
        runOnEdt(() -> {
            try {
                app.saveScene(file);
            } catch (java.io.IOException e) {
                throw new IllegalStateException(e);
            }
        });
        String json = Files.readString(file);
        assertTrue(json.contains("\"slice\": {\"axis\": \"z\"") && json.contains("\"window\": {\"level\": 1100, \"width\": 400}"),
                json);
        Path png = dir.resolve("slice.png");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int status = Main.run(new String[] {"render", file.toString(), "-o", png.toString()}, new PrintStream(out),
                new PrintStream(out));
        assertEquals(0, status, out.toString());
        BufferedImage rendered = ImageIO.read(png.toFile());
        int[] cli = rendered.getRGB(0, 0, rendered.getWidth(), rendered.getHeight(), null, 0, rendered.getWidth());
        assertArrayEquals(windowed, cli, "volvis render shows what the window showed");

        // reset: back to the default window
        click(onEdt(() -> controls().resetWindowButton()));
        waitFor("the default window", () -> app.state().scene().window() == null);
        assertArrayEquals(lower, assertViewIsHeadlessRender("window reset"), "the reset window is the default picture");
    }

    @Test
    void theControlsShowForTheModesThatReadThem() throws Exception {
        for (Mode m : Mode.values()) {
            runOnEdt(() -> app.raycasterPanel().selectMode(m));
            awaitCurrentFrame(app);
            boolean slice = onEdt(() -> controls().positionSlider().isShowing());
            boolean window = onEdt(() -> controls().levelSlider().isShowing());
            assertEquals(m == Mode.SLICER, slice, m.key() + ": slice controls");
            assertEquals(m == Mode.SLICER || m == Mode.MIP || m == Mode.LMIP, window, m.key() + ": window controls");
        }
        // the x and y axes turn the view face on too and range over the volume's extent
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.SLICER));
        Volume v = onEdt(() -> app.state().spacedVolume());
        runOnEdt(() -> controls().selectAxis(SliceAxis.X));
        assertEquals(new View(90, 0, 0, 1, 0, 0), onEdt(() -> app.state().scene().view()));
        runOnEdt(() -> controls().positionSlider().setValue(SlicerControls.SLIDER_STEPS));
        assertEquals(v.extent(0), onEdt(() -> app.state().scene().slice().position()), 1e-9, "the slider ends at the far face");
        runOnEdt(() -> controls().positionSlider().setValue(SlicerControls.SLIDER_STEPS * 2 / 5));
        assertViewIsHeadlessRender("axis x at two fifths");
        runOnEdt(() -> controls().selectAxis(SliceAxis.Y));
        assertEquals(new View(0, 90, 0, 1, 0, 0), onEdt(() -> app.state().scene().view()));
        runOnEdt(() -> controls().selectAxis(SliceAxis.VIEW));
        runOnEdt(() -> controls().positionSlider().setValue(0));
        double d = Math.sqrt(v.extent(0) * v.extent(0) + v.extent(1) * v.extent(1) + v.extent(2) * v.extent(2));
        assertEquals(-d / 2, onEdt(() -> app.state().scene().slice().position()), 1e-9, "the view plane runs over -D/2..D/2");
    }
}
