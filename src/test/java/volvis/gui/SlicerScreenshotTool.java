package volvis.gui;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;

/** Makes docs/images/slicer.png: run under xvfb-run with a dataset path and the output file. */
public final class SlicerScreenshotTool {
    private SlicerScreenshotTool() {
    }

    public static void main(String[] args) throws Exception {
        VolVisApplication app = GuiTestSupport.onEdt(() -> {
            VolVisApplication a = new VolVisApplication();
            a.renderPanel().setViewSize(520, 520);
            a.frame().pack();
            a.frame().setLocation(0, 0);
            a.frame().setVisible(true);
            return a;
        });
        GuiTestSupport.onEdt(() -> app.openVolume(Path.of(args[0]))).get(60, TimeUnit.SECONDS);
        GuiTestSupport.runOnEdt(() -> {
            app.raycasterPanel().selectMode(Mode.SLICER);
            app.raycasterPanel().slicerControls().selectAxis(SliceAxis.Z);
            app.state().update(app.state().scene().toBuilder().slice(new Slice(SliceAxis.Z, 30))
                    .window(new GrayWindow(1100, 1400)).build(), false);
            app.tabs().setSelectedComponent(app.raycasterPanel());
        });
        GuiTestSupport.awaitCurrentFrame(app);
        GuiTestSupport.runOnEdt(() -> app.raycasterPanel().slicerControls().scrollRectToVisible(
                new Rectangle(0, 0, 10, app.raycasterPanel().slicerControls().getHeight())));
        Thread.sleep(1500);
        Rectangle r = GuiTestSupport.onEdt(() -> app.frame().getBounds());
        BufferedImage img = new Robot().createScreenCapture(r);
        ImageIO.write(img, "png", Path.of(args[1]).toFile());
        GuiTestSupport.close(app);
        System.exit(0);
    }
}
