package volvis.gui;

import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import javax.swing.SwingUtilities;
import org.apache.commons.math3.geometry.euclidean.threed.Rotation;
import org.apache.commons.math3.geometry.euclidean.threed.RotationConvention;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import volvis.scene.Scene;
import volvis.scene.View;
import volvis.volume.Volume;

/**
 * Mouse control of the view: left drag turns the volume about the screen axes (composed as
 * rotations of the camera basis and converted back to azimuth, elevation and roll), the wheel zooms,
 * right or middle drag pans. Frames during a drag or a turn of the wheel are interactive; the release, or the
 * wheel coming to rest, asks for a full one.
 */
public final class TrackballInteractor extends MouseAdapter {
    /** Degrees of turn per pixel dragged. */
    private static final double DEGREES_PER_PIXEL = 0.4;
    private static final double ZOOM_PER_NOTCH = 1.1;
    /** The wheel has no release: the full frame follows once it has rested this long. */
    static final int WHEEL_REST_MILLIS = 200;

    /**
     * The view presets, named by where the viewer stands in the data's own axes (SCENE.md's camera: W, from the
     * volume towards the viewer, is (sin a·cos e, sin e, cos a·cos e); at azimuth 0, elevation 0 the viewer stands on
     * +z and looks along −z, x right, y up).
     */
    public enum Preset {
        FROM_PLUS_Z(0, 0, 2, false), FROM_MINUS_Z(180, 0, 2, true), FROM_MINUS_X(-90, 0, 0, true),
        FROM_PLUS_X(90, 0, 0, false), FROM_PLUS_Y(0, 90, 1, false), FROM_MINUS_Y(0, -90, 1, true);

        final double azimuth;
        final double elevation;
        /** The data axis the viewer stands on, and on which side of the volume. */
        final int axis;
        final boolean negative;

        Preset(double azimuth, double elevation, int axis, boolean negative) {
            this.azimuth = azimuth;
            this.elevation = elevation;
            this.axis = axis;
            this.negative = negative;
        }

        public View view() {
            return new View(azimuth, elevation, 0, 1, 0, 0);
        }

        /**
         * The menu label: "From +z (look along −z)", and where the file gives the patient orientation the side of
         * the patient the viewer stands on ("From +z (look along −z): superior").
         */
        public String label(volvis.volume.AnatomicalOrientation orientation) {
            String name = "xyz".substring(axis, axis + 1);
            String text = "From " + (negative ? "−" : "+") + name + " (look along " + (negative ? "+" : "−") + name + ")";
            if (orientation == null) {
                return text;
            }
            volvis.volume.AnatomicalOrientation.Direction side = orientation.along(axis);
            return text + ": " + (negative ? side.opposite() : side).word();
        }
    }

    private final ViewerState state;
    private int lastX;
    private int lastY;
    private boolean dragging;
    private final javax.swing.Timer wheelRest;

    public TrackballInteractor(ViewerState state) {
        this.state = state;
        this.wheelRest = new javax.swing.Timer(WHEEL_REST_MILLIS, e -> state.refine());
        wheelRest.setRepeats(false);
    }

    /** The view after dragging by (dx, dy) pixels from {@code view}. */
    public static View rotated(View view, double dx, double dy) {
        if (dx == 0 && dy == 0) {
            return view; // no drift from the angle round trip
        }
        OrthoCamera cam = new OrthoCamera(view, new double[] {1, 1, 1}, 1, 1);
        Vector3D u = cam.u();
        Vector3D v = cam.v();
        Vector3D w = cam.w();
        // turning the volume right moves the camera left (W towards -U, about V);
        // dragging down lifts the camera (W towards +V, about U)
        Rotation aboutV = new Rotation(v, Math.toRadians(-dx * DEGREES_PER_PIXEL), RotationConvention.VECTOR_OPERATOR);
        Vector3D u1 = aboutV.applyTo(u);
        Rotation aboutU = new Rotation(u1, Math.toRadians(-dy * DEGREES_PER_PIXEL), RotationConvention.VECTOR_OPERATOR);
        Rotation turn = aboutU.compose(aboutV, RotationConvention.VECTOR_OPERATOR);
        return OrthoCamera.viewFromBasis(turn.applyTo(u), turn.applyTo(w), view);
    }

    /** The view after panning by (dx, dy) pixels: the content follows the mouse. */
    public static View panned(View view, double pixelSize, double dx, double dy) {
        return new View(view.azimuth(), view.elevation(), view.roll(), view.zoom(),
                view.panX() - dx * pixelSize, view.panY() + dy * pixelSize);
    }

    public void applyPreset(Preset p) {
        if (state.hasVolume()) {
            state.update(state.scene().toBuilder().view(p.view()).build(), false);
        }
    }

    public void reset() {
        applyPreset(Preset.FROM_PLUS_Z);
    }

    @Override
    public void mousePressed(MouseEvent e) {
        lastX = e.getX();
        lastY = e.getY();
        dragging = true;
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (!dragging || !state.hasVolume()) {
            return;
        }
        int dx = e.getX() - lastX;
        int dy = e.getY() - lastY;
        lastX = e.getX();
        lastY = e.getY();
        Scene s = state.scene();
        View next;
        if (SwingUtilities.isLeftMouseButton(e) && !e.isShiftDown()) {
            next = rotated(s.view(), dx, dy);
        } else {
            next = panned(s.view(), pixelSize(s), dx, dy);
        }
        state.update(s.toBuilder().view(next).build(), true);
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        if (dragging) {
            dragging = false;
            state.refine();
        }
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        if (!state.hasVolume()) {
            return;
        }
        Scene s = state.scene();
        View v = s.view();
        double zoom = v.zoom() * Math.pow(ZOOM_PER_NOTCH, -e.getPreciseWheelRotation());
        zoom = Math.max(0.05, Math.min(100, zoom));
        // zoom frames are interactive like drag frames; the full frame comes when the wheel rests
        state.update(s.toBuilder().view(new View(v.azimuth(), v.elevation(), v.roll(), zoom, v.panX(), v.panY()))
                .build(), true);
        wheelRest.restart();
    }

    private double pixelSize(Scene s) {
        Volume vol = state.spacedVolume();
        double[] ext = {vol.extent(0), vol.extent(1), vol.extent(2)};
        return new OrthoCamera(s.view(), ext, s.width(), s.height()).pixelSize();
    }
}
