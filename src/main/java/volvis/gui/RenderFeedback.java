package volvis.gui;

import javax.swing.JLabel;
import javax.swing.JProgressBar;
import javax.swing.Timer;
import volvis.scene.Scene;

/**
 * Shows that a frame is on its way, from the moment it is asked for until it is on screen: the status line says
 * what is being done ("Rendering isosurface…", "Computing gradients…"), a progress bar runs, and the picture still
 * shown is dimmed as out of date. Drag frames show nothing (they arrive within the drag's time budget). The
 * dimming waits {@link #DIM_AFTER_MILLIS}, so that a quick frame does not make the view flash.
 *
 * <p>The news of the user's last action ("Loaded NAME … spacing …", "Saved …", "Exported …", "Not loaded …") is a
 * note: said while a frame is on its way it shows beside the busy text ("Loaded …; rendering mip…"), and once
 * the frame is on screen it stays instead of the frame's summary ("mip, 512×512, 40 ms"), until the user asks
 * for a different picture (anything but the image size, which follows the window). Event thread only.
 */
final class RenderFeedback {
    /** A frame quicker than this never dims the view. */
    static final int DIM_AFTER_MILLIS = 150;

    private final JLabel status;
    private final JProgressBar bar;
    private final RaycastRendererPanel view;
    private final Timer dimLater;
    private boolean working;
    /** What the status line says while working ("Rendering mip…"), or null. */
    private String busyText;
    /** The last action's news, or null; {@link #noteScene} is the scene it was said for, image size left out. */
    private String note;
    private Scene noteScene;
    /** The text this class last put in the status line. */
    private String shownText;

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
        start("Rendering " + scene.mode().key() + "…", scene);
    }

    /** The gradients the next frame of {@code scene} needs are being computed. */
    void computingGradients(Scene scene) {
        start("Computing gradients…", scene);
    }

    /**
     * Says the news of an action about {@code scene} (the scene shown after it, or null): at once, beside the busy
     * text while a frame is on its way, and again when the frame of that scene is on screen.
     */
    void say(String message, Scene scene) {
        note = message;
        noteScene = comparable(scene);
        show();
    }

    /** The current scene's full frame is on screen: the status line gives the last action's news, or else {@code summary}. */
    void frameShown(String summary) {
        finished();
        shownText = note != null ? note : summary;
        status.setText(shownText);
    }

    /** A drag frame asked for {@code scene} (no busy state: it comes within the drag's budget). */
    void dragging(Scene scene) {
        forgetNoteUnless(scene);
        finished();
    }

    /** Whether a frame is on its way. */
    boolean working() {
        return working;
    }

    /** The current scene's full frame is on screen, or it failed: nothing is on its way any more. */
    void finished() {
        boolean ours = working && status.getText().equals(shownText);
        working = false;
        busyText = null;
        if (ours) {
            show(); // no stale "Rendering…" where nobody writes the frame's summary (a load or an export is running)
        }
        dimLater.stop();
        bar.setVisible(false);
        view.setStale(false);
    }

    private void start(String what, Scene scene) {
        forgetNoteUnless(scene);
        working = true;
        busyText = what;
        show();
        bar.setVisible(true);
        dimLater.restart();
    }

    private void show() {
        if (busyText == null) {
            shownText = note == null ? " " : note;
        } else {
            shownText = note == null ? busyText
                    : note + "; " + Character.toLowerCase(busyText.charAt(0)) + busyText.substring(1);
        }
        status.setText(shownText);
    }

    /** A picture other than the one the note was said for is asked for: the note is old news. */
    private void forgetNoteUnless(Scene scene) {
        if (note != null && (scene == null || !comparable(scene).equals(noteScene))) {
            note = null;
            noteScene = null;
        }
    }

    private static Scene comparable(Scene s) {
        return s == null ? null : s.toBuilder().image(1, 1).build();
    }
}
