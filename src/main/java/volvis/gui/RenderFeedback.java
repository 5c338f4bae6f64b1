package volvis.gui;

import javax.swing.JLabel;
import javax.swing.JProgressBar;
import javax.swing.Timer;
import volvis.scene.Scene;

/**
 * Shows that a frame is on its way, from the moment it is asked for until it is on screen: the status line says
 * what is being done ("Rendering isosurface…", "Computing gradients…"), a progress bar runs, and the picture still
 * shown is dimmed as out of date. Drag frames show nothing (they arrive within the drag's time budget). The
 * dimming waits {@link #DIM_AFTER_MILLIS}, so that a quick frame does not make the view flash. Event thread only.
 */
final class RenderFeedback {
    /** A frame quicker than this never dims the view. */
    static final int DIM_AFTER_MILLIS = 150;

    private final JLabel status;
    private final JProgressBar bar;
    private final RaycastRendererPanel view;
    private final Timer dimLater;
    private boolean working;

    RenderFeedback(JLabel status, JProgressBar bar, RaycastRendererPanel view) {
        this.status = status;
        this.bar = bar;
        this.view = view;
        this.dimLater = new Timer(DIM_AFTER_MILLIS, e -> view.setStale(working));
        dimLater.setRepeats(false);
        bar.setIndeterminate(true);
        bar.setVisible(false);
    }

    /** A full frame of {@code scene} has been asked for. */
    void rendering(Scene scene) {
        start("Rendering " + scene.mode().key() + "…");
    }

    /** The gradients the next frame needs are being computed. */
    void computingGradients() {
        start("Computing gradients…");
    }

    /** Whether a frame is on its way. */
    boolean working() {
        return working;
    }

    /** The current scene's full frame is on screen, or it failed: nothing is on its way any more. */
    void finished() {
        working = false;
        dimLater.stop();
        bar.setVisible(false);
        view.setStale(false);
    }

    private void start(String what) {
        working = true;
        status.setText(what);
        bar.setVisible(true);
        dimLater.restart();
    }
}
