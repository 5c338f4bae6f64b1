package volvis.gui;

import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.swing.SwingUtilities;

/**
 * Measures the first drag of a fresh application: launches the real window, loads a dataset, waits for its full
 * frame and two seconds more, drags with java.awt.Robot and prints the milliseconds from the first drag event to the
 * first interactive frame on screen. Run once per fresh JVM (scripts/first-drag-timing.sh runs it ten times).
 */
public final class FirstDragTiming {
    private FirstDragTiming() {
    }

    public static void main(String[] args) throws Exception {
        VolVisApplication app = GuiTestSupport.onEdt(() -> {
            VolVisApplication a = new VolVisApplication();
            a.renderPanel().setViewSize(512, 512);
            a.frame().pack();
            a.frame().setLocation(0, 0);
            a.frame().setVisible(true);
            return a;
        });
        GuiTestSupport.onEdt(() -> app.openVolume(Path.of(args[0]))).get(120, TimeUnit.SECONDS);
        GuiTestSupport.awaitCurrentFrame(app);
        Thread.sleep(2000);
        long[] firstDrag = {0};
        GuiTestSupport.runOnEdt(() -> app.state().addListener((st, change, interactive) -> {
            if (interactive && firstDrag[0] == 0) {
                firstDrag[0] = System.nanoTime();
            }
        }));
        java.awt.Component view = GuiTestSupport.onEdt(() -> app.renderPanel().getComponent(0));
        Point c = GuiTestSupport.onEdt(() -> {
            Point at = view.getLocationOnScreen();
            return new Point(at.x + view.getWidth() / 2, at.y + view.getHeight() / 2);
        });
        Robot robot = new Robot();
        robot.mouseMove(c.x, c.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        long deadline = System.currentTimeMillis() + 30_000;
        long shownAt = 0;
        for (int step = 1; shownAt == 0 && System.currentTimeMillis() < deadline; step++) {
            if (step <= 40) {
                robot.mouseMove(c.x + 3 * step, c.y + step);
            }
            long[] seen = {0};
            SwingUtilities.invokeAndWait(() -> {
                Frame f = app.renderPanel().shownFrame();
                if (f != null && f.interactive()) {
                    seen[0] = System.nanoTime();
                }
            });
            shownAt = seen[0];
            Thread.sleep(5);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        System.out.printf(java.util.Locale.ROOT, "first-drag-ms %.1f%n", (shownAt - firstDrag[0]) / 1e6);
        GuiTestSupport.close(app);
        System.exit(0);
    }
}
