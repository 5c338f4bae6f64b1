package volvis.gui;

import java.awt.Rectangle;
import java.nio.file.Path;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;

/** Makes docs/images/slicer.png: run under xvfb-run with a dataset path and the output file. */
public final class SlicerScreenshotTool {
    private SlicerScreenshotTool() {
    }

    public static void main(String[] args) throws Exception {
        VolVisApplication app = ScreenshotTool.openOn(Path.of(args[0]), 520, 520);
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
        ScreenshotTool.captureAndQuit(app, Path.of(args[1]));
    }
}
