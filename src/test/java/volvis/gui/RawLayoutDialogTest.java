package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.Component;
import java.awt.Container;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.RankedLayout;
import volvis.volume.Volume;
import volvis.volume.VoxelType;

/**
 * The raw layout dialog in the real application, driven by the mouse and keyboard (java.awt.Robot): a
 * headerless copy of the head CT (64×64×93 uint16, nothing in its name) opens with that layout chosen; a
 * wrong depth is flagged as it is typed and OK keeps the dialog open with it; the corrected layout and a
 * typed spacing (the last value never confirmed with Enter) load the volume with that spacing in the scene.
 */
class RawLayoutDialogTest {
    private static final Path SHOTS = Path.of("target", "screenshots");
    private VolVisApplication app;

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    @Test
    void theBestGuessIsChosenASizeMismatchKeepsTheDialogAndTheSpacingReachesTheScene(@TempDir Path dir) throws Exception {
        app = GuiTestSupport.openOn(GuiTestSupport.HEAD_CT);
        Path source = Path.of("..", "shared", "datasets", "real", "ct_vtk_headsq_64x64x93_uint16.raw");
        byte[] bytes = Files.readAllBytes(source);
        Path raw = Files.write(dir.resolve("scan.raw"), bytes); // no dims in the name, no sidecar beside it
        AtomicReference<CompletableFuture<VolumeLoader.Loaded>> opened = new AtomicReference<>();
        SwingUtilities.invokeLater(() -> opened.set(app.openVolume(raw))); // the modal dialog blocks openVolume
        waitFor("the layout dialog", () -> GuiTestSupport.visibleDialog() != null
                && "raw layout".equals(GuiTestSupport.visibleDialog().getName()));
        JDialog dialog = onEdt(GuiTestSupport::visibleDialog);
        Robot robot = new Robot();
        robot.setAutoDelay(15);
        robot.waitForIdle();

        // the best guess is chosen and fills the fields
        assertEquals(0, onEdt(() -> find(dialog, JList.class, "candidates").getSelectedIndex()));
        RankedLayout best = onEdt(() -> (RankedLayout) find(dialog, JList.class, "candidates").getSelectedValue());
        assertArrayEquals(new int[] {64, 64, 93}, best.layout().dims());
        assertEquals("64 64 93", onEdt(() -> text(dialog, "width") + " " + text(dialog, "height") + " " + text(dialog, "depth")));
        assertEquals(VoxelType.UINT16, onEdt(() -> find(dialog, JComboBox.class, "type").getSelectedItem()));
        assertEquals("little-endian", onEdt(() -> find(dialog, JComboBox.class, "byte order").getSelectedItem()));
        assertTrue(sizeCheck(dialog).contains("Matches the file size: 761,856 bytes"), sizeCheck(dialog));

        // the 8-bit reading the old dialog offered: 186 slices; flagged while typing
        typeInto(robot, dialog, "depth", "186");
        waitFor("the size check to flag the mismatch", () -> sizeCheck(dialog).contains("needs 1,523,712 bytes"));
        assertTrue(sizeCheck(dialog).contains("the file has 761,856 (761,856 too many)"), sizeCheck(dialog));
        assertEquals(-1, onEdt(() -> find(dialog, JList.class, "candidates").getSelectedIndex()), "no candidate is that");
        click(robot, dialog, "OK");
        waitFor("the refusal", () -> sizeCheck(dialog).contains("Not read:"));
        assertTrue(onEdt(dialog::isVisible), "a mismatch keeps the dialog open");
        assertEquals("186", onEdt(() -> text(dialog, "depth")), "what was typed stays");
        save(robot, dialog, "raw-dialog-mismatch.png");

        // corrected, and the spacing typed; the last field is left by clicking OK, without Enter or Tab
        typeInto(robot, dialog, "depth", "93");
        waitFor("the size check to match again", () -> sizeCheck(dialog).contains("Matches"));
        assertEquals(0, onEdt(() -> find(dialog, JList.class, "candidates").getSelectedIndex()), "the best guess again");
        typeInto(robot, dialog, "spacing x", "3.2");
        typeInto(robot, dialog, "spacing y", "3.2");
        typeInto(robot, dialog, "spacing z", "1.5");
        robot.waitForIdle();
        save(robot, dialog, "raw-dialog.png");
        click(robot, dialog, "OK");

        waitFor("openVolume to return", () -> opened.get() != null);
        VolumeLoader.Loaded loaded = opened.get().get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        Volume v = loaded.volume();
        assertArrayEquals(new int[] {64, 64, 93}, v.dims());
        assertEquals(VoxelType.UINT16, v.type());
        ByteBuffer le = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        assertEquals(Short.toUnsignedInt(le.getShort(2 * (64 * 64 * 50 + 64 * 30 + 20))), v.value(20, 30, 50));
        assertArrayEquals(new double[] {3.2, 3.2, 1.5}, onEdt(() -> app.state().scene().spacing()), 0,
                "the saved scene keeps the spacing");
        Volume spaced = onEdt(() -> app.state().spacedVolume());
        assertArrayEquals(new double[] {3.2, 3.2, 1.5}, new double[] {spaced.spacing(0), spaced.spacing(1), spaced.spacing(2)}, 0);
        GuiTestSupport.awaitCurrentFrame(app);
    }

    @Test
    void cancelLoadsNothingAndKeepsWhatWasShown(@TempDir Path dir) throws Exception {
        app = GuiTestSupport.openOn(GuiTestSupport.HEAD_CT);
        Volume before = onEdt(() -> app.state().volume());
        Path raw = Files.write(dir.resolve("noise.raw"), new byte[4096]);
        AtomicReference<CompletableFuture<VolumeLoader.Loaded>> opened = new AtomicReference<>();
        SwingUtilities.invokeLater(() -> opened.set(app.openVolume(raw)));
        waitFor("the layout dialog", () -> GuiTestSupport.visibleDialog() != null
                && "raw layout".equals(GuiTestSupport.visibleDialog().getName()));
        JDialog dialog = onEdt(GuiTestSupport::visibleDialog);
        Robot robot = new Robot();
        robot.setAutoDelay(15);
        robot.waitForIdle();
        typeInto(robot, dialog, "spacing x", "abc");
        waitFor("the spacing to be flagged", () -> sizeCheck(dialog).contains("spacing x: 'abc' is not a decimal number"));
        robot.keyPress(KeyEvent.VK_ESCAPE);
        robot.keyRelease(KeyEvent.VK_ESCAPE);
        waitFor("openVolume to return", () -> opened.get() != null);
        assertTrue(opened.get().isCompletedExceptionally());
        assertEquals(before, onEdt(() -> app.state().volume()));
    }

    /** The size check's text; callable on the event thread too (in a wait's condition). */
    private static String sizeCheck(JDialog dialog) {
        if (SwingUtilities.isEventDispatchThread()) {
            return find(dialog, JLabel.class, "size check").getText();
        }
        try {
            return onEdt(() -> find(dialog, JLabel.class, "size check").getText());
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private static String text(Container c, String name) {
        return find(c, JTextField.class, name).getText();
    }

    private static <T extends Component> T find(Container c, Class<T> type, String name) {
        for (Component child : c.getComponents()) {
            if (type.isInstance(child) && name.equals(child.getName())) {
                return type.cast(child);
            }
            if (child instanceof Container inner) {
                T found = find(inner, type, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    private static AbstractButton button(Container c, String label) {
        for (Component child : c.getComponents()) {
            if (child instanceof AbstractButton b && label.equals(b.getText())) {
                return b;
            }
            if (child instanceof Container inner) {
                AbstractButton found = button(inner, label);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    private static void clickAt(Robot robot, Component target) throws Exception {
        Point p = onEdt(() -> {
            Point at = target.getLocationOnScreen();
            return new Point(at.x + target.getWidth() / 2, at.y + target.getHeight() / 2);
        });
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    private static void click(Robot robot, JDialog dialog, String label) throws Exception {
        clickAt(robot, onEdt(() -> button(dialog, label)));
    }

    /** Clicks into the field, selects what it holds and types {@code text} key by key. */
    private static void typeInto(Robot robot, JDialog dialog, String field, String text) throws Exception {
        JTextField f = onEdt(() -> find(dialog, JTextField.class, field));
        // a window just shown may not take the first click as focus yet: click again, a few times at most
        // a window just shown may not take the first click as focus yet (nor, on a loaded machine without a window
        // manager, become the focused window): click again, and bring the dialog to the front between clicks
        for (int attempt = 0; attempt < 10 && !onEdt(f::isFocusOwner); attempt++) {
            if (attempt > 1) {
                runOnEdt(dialog::toFront);
            }
            clickAt(robot, f);
            Thread.sleep(200);
        }
        waitFor("the focus in " + field, f::isFocusOwner);
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_A);
        robot.keyRelease(KeyEvent.VK_A);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        for (char ch : text.toCharArray()) {
            int key = ch == '.' ? KeyEvent.VK_PERIOD : KeyEvent.getExtendedKeyCodeForChar(ch);
            robot.keyPress(key);
            robot.keyRelease(key);
        }
        robot.waitForIdle();
        waitFor(field + " to read " + text, () -> text.equals(f.getText()));
    }

    private static void save(Robot robot, JDialog dialog, String name) throws Exception {
        Rectangle r = onEdt(dialog::getBounds);
        BufferedImage img = robot.createScreenCapture(r);
        Files.createDirectories(SHOTS);
        ImageIO.write(img, "png", SHOTS.resolve(name).toFile());
    }
}
