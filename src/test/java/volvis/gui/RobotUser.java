package volvis.gui;

import java.awt.AWTException;
import java.awt.Component;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JSpinner;

/** Real mouse and key events through java.awt.Robot, for the window tests. */
final class RobotUser {
    private final Robot robot;

    RobotUser() throws AWTException {
        robot = new Robot();
        robot.setAutoDelay(15);
        robot.setAutoWaitForIdle(true);
    }

    /** The centre of {@code c} on the screen. */
    static Point centre(Component c) throws Exception {
        return GuiTestSupport.onEdt(() -> {
            Point p = c.getLocationOnScreen();
            return new Point(p.x + c.getWidth() / 2, p.y + c.getHeight() / 2);
        });
    }

    void moveTo(Point p) {
        robot.mouseMove(p.x, p.y);
    }

    /** Clicks the centre of {@code c}, scrolled into view first (the tabs scroll in a small window). */
    void click(Component c) throws Exception {
        GuiTestSupport.runOnEdt(() -> {
            if (c instanceof javax.swing.JComponent jc) {
                jc.scrollRectToVisible(new Rectangle(0, 0, jc.getWidth(), jc.getHeight()));
            }
        });
        robot.waitForIdle();
        click(centre(c));
    }

    /**
     * Clicks into {@code field} until it owns the focus (a loaded machine may deliver the focus late; keys typed
     * before it arrives would go to the field before), at most for the test timeout.
     */
    void clickUntilFocused(Component field) throws Exception {
        long end = System.currentTimeMillis() + GuiTestSupport.TIMEOUT_MS;
        int attempt = 0;
        do {
            if (attempt++ > 0) {
                // without a window manager a window may not become the focused one from a click alone
                GuiTestSupport.runOnEdt(() -> {
                    java.awt.Window w = javax.swing.SwingUtilities.getWindowAncestor(field);
                    if (w != null) {
                        w.toFront();
                    }
                    field.requestFocusInWindow();
                });
            }
            click(field);
            for (int i = 0; i < 20 && !GuiTestSupport.onEdt(field::isFocusOwner); i++) {
                Thread.sleep(25);
            }
        } while (!GuiTestSupport.onEdt(field::isFocusOwner) && System.currentTimeMillis() < end);
        if (!GuiTestSupport.onEdt(field::isFocusOwner)) {
            throw new AssertionError("the field never took the focus: " + field.getName());
        }
    }

    void click(Point p) {
        robot.mouseMove(p.x, p.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /** Clicks into a spinner's text, selects all of it and types {@code text}; no Enter, no Tab. */
    void typeInto(JSpinner spinner, String text) throws Exception {
        javax.swing.JFormattedTextField field = GuiTestSupport.onEdt(
                () -> ((JSpinner.DefaultEditor) spinner.getEditor()).getTextField());
        // keys a loaded X server dropped (the field then shows something else) are typed again, twice at most
        for (int attempt = 0; attempt < 3; attempt++) {
            clickUntilFocused(field);
            robot.keyPress(KeyEvent.VK_CONTROL);
            robot.keyPress(KeyEvent.VK_A);
            robot.keyRelease(KeyEvent.VK_A);
            robot.keyRelease(KeyEvent.VK_CONTROL);
            type(text);
            for (int i = 0; i < 40 && !text.equals(GuiTestSupport.onEdt(field::getText)); i++) {
                Thread.sleep(25);
            }
            if (text.equals(GuiTestSupport.onEdt(field::getText))) {
                return;
            }
        }
    }

    void type(String text) {
        for (char ch : text.toCharArray()) {
            int code = ch == '.' ? KeyEvent.VK_PERIOD : ch == '-' ? KeyEvent.VK_MINUS : KeyEvent.getExtendedKeyCodeForChar(ch);
            robot.keyPress(code);
            robot.keyRelease(code);
        }
        robot.waitForIdle();
    }

    void key(int modifier, int code) {
        if (modifier != 0) {
            robot.keyPress(modifier);
        }
        robot.keyPress(code);
        robot.keyRelease(code);
        if (modifier != 0) {
            robot.keyRelease(modifier);
        }
        robot.waitForIdle();
    }

    /** Saves what the screen shows inside {@code bounds} (for the lead and the docs). */
    void screenshot(Rectangle bounds, Path file) throws Exception {
        robot.waitForIdle();
        Thread.sleep(300);
        BufferedImage img = robot.createScreenCapture(bounds);
        java.nio.file.Files.createDirectories(file.getParent());
        ImageIO.write(img, "png", file.toFile());
    }
}
