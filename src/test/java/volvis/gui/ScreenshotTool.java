package volvis.gui;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import volvis.scene.Mode;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.View;

/** Makes docs/images/screenshot.png: run under xvfb-run with a dataset path and the output file. */
public final class ScreenshotTool {
    private ScreenshotTool() {
    }

    public static void main(String[] args) throws Exception {
        VolVisApplication app = openOn(Path.of(args[0]), 600, 660);
        GuiTestSupport.runOnEdt(() -> {
            app.raycasterPanel().selectMode(Mode.COMPOSITE);
            app.state().update(app.state().scene().toBuilder().view(new View(20, 70, 0, 1, 0, 0))
                    .shading(Shading.of(ShadingModel.PHONG)).build(), false);
            app.tabs().setSelectedIndex(2);
        });
        GuiTestSupport.awaitCurrentFrame(app);
        captureAndQuit(app, Path.of(args[1]));
    }

    /** A window at the screen's corner with a view of width × height, on {@code dataset}. */
    static VolVisApplication openOn(Path dataset, int width, int height) throws Exception {
        VolVisApplication app = GuiTestSupport.onEdt(() -> {
            VolVisApplication a = new VolVisApplication();
            a.renderPanel().setViewSize(width, height);
            a.frame().pack();
            a.frame().setLocation(0, 0);
            a.frame().setVisible(true);
            return a;
        });
        GuiTestSupport.onEdt(() -> app.openVolume(dataset)).get(60, TimeUnit.SECONDS);
        return app;
    }

    /** Waits for the screen to settle, writes the window as a PNG to {@code out} and ends the JVM. */
    static void captureAndQuit(VolVisApplication app, Path out) throws Exception {
        Thread.sleep(1500);
        Rectangle r = GuiTestSupport.onEdt(() -> app.frame().getBounds());
        BufferedImage img = new Robot().createScreenCapture(r);
        ImageIO.write(img, "png", out.toFile());
        GuiTestSupport.close(app);
        System.exit(0);
    }
}
