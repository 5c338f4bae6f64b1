package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.util.concurrent.CompletableFuture;
import javax.swing.JPanel;
import volvis.gui.gl.GLImageView;
import volvis.scene.Scene;
import volvis.volume.Volume;

/**
 * The render view: the ray-cast frame drawn through JOGL with the volume's bounding box projected by
 * the very camera that made the frame, plus the view presets. The scene's image size follows the
 * size of the view, so a saved scene renders the picture seen here.
 */
public final class RaycastRendererPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final ViewerState state;
    private final GLImageView view = new GLImageView();
    private final TrackballInteractor interactor;
    private boolean showBox = true; // toggled from the View menu
    private boolean showAxes = true; // toggled from the View menu
    private Frame shown;

    public RaycastRendererPanel(ViewerState state) {
        super(new BorderLayout());
        this.state = state;
        this.interactor = new TrackballInteractor(state);
        view.setPreferredSize(new Dimension(Scene.DEFAULT_SIDE, Scene.DEFAULT_SIDE));
        view.setMinimumSize(new Dimension(64, 64));
        view.addMouseListener(interactor);
        view.addMouseMotionListener(interactor);
        view.addMouseWheelListener(interactor);
        view.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                followViewSize();
            }
        });
        add(view, BorderLayout.CENTER);
    }


    public TrackballInteractor interactor() {
        return interactor;
    }

    /** The view's size in device pixels (the size frames are rendered at). */
    public Dimension renderSize() {
        double scale = view.getGraphicsConfiguration() == null ? 1
                : view.getGraphicsConfiguration().getDefaultTransform().getScaleX();
        return new Dimension(Math.max(1, (int) Math.round(view.getWidth() * scale)),
                Math.max(1, (int) Math.round(view.getHeight() * scale)));
    }

    /** Makes the scene's image size match the view (not an undoable edit). */
    public void followViewSize() {
        if (!state.hasVolume() || view.getWidth() <= 0) {
            return;
        }
        Dimension d = renderSize();
        Scene s = state.scene();
        if (s.width() != d.width || s.height() != d.height) {
            state.update(s.toBuilder().image(d.width, d.height).build(), false);
        }
    }

    /** Asks the window to give the view this size (e.g. a scene's image size); takes effect on pack(). */
    public void setViewSize(int width, int height) {
        view.setPreferredSize(new Dimension(width, height));
        // a container keeps the preferred size it computed while it is valid: without this pack() would
        // still lay the window out for the old size
        view.revalidate();
    }

    /** Shows or hides the axes triad in the bottom-left corner. */
    public void setShowAxes(boolean show) {
        showAxes = show;
        updateOverlay();
    }

    public void setShowBoundingBox(boolean show) {
        showBox = show;
        updateOverlay();
    }

    /** Shows a finished frame. */
    public void show(Frame frame) {
        shown = frame;
        view.setImage(frame.argb(), frame.width(), frame.height());
        updateOverlay();
    }

    /** Marks the picture shown as out of date (dimmed) while a newer frame is on its way. */
    public void setStale(boolean stale) {
        view.setDimmed(stale);
    }

    public boolean isStale() {
        return view.isDimmed();
    }

    /** The frame on screen, or null. */
    public Frame shownFrame() {
        return shown;
    }

    /** The pixels of the next display of the view (GL read-back); completes off the event thread. */
    public CompletableFuture<int[]> captureView() {
        return view.readBackNextFrame();
    }

    /** The axes triad's place: the view's bottom-left corner, following the view of the frame shown. */
    private void updateTriad() {
        if (shown == null || !showAxes) {
            view.setOverlay(null, 0, 0, 0, 0);
            return;
        }
        int side = AxesTriad.SIDE;
        view.setOverlay(AxesTriad.draw(shown.scene().view(), side), side, side, 4, shown.height() - side - 4);
    }

    private void updateOverlay() {
        updateTriad();
        if (shown == null || !state.hasVolume() || !showBox) {
            view.setLines(new float[0]);
            return;
        }
        Scene s = shown.scene();
        Volume v = state.spacedVolume();
        double[] ext = {v.extent(0), v.extent(1), v.extent(2)};
        view.setLines(new OrthoCamera(s.view(), ext, s.width(), s.height()).boxEdges(ext));
    }
}
