package volvis.gui;

import java.nio.file.Path;
import java.util.List;
import volvis.scene.Color3;
import volvis.scene.ControlPoint;
import volvis.scene.IsoSettings;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.TransferFunction;
import volvis.volume.HistogramValley;
import volvis.volume.Volume;

/**
 * The scene a newly opened volume starts with: the user's mode, view and shading, fitted to the new data; the iso
 * value and Levoy's contour at the histogram's first clear valley above the background (air to skin on a CT).
 */
public final class SceneDefaults {
    private SceneDefaults() {
    }

    /**
     * A scene for {@code v} read from {@code file}, keeping the volume-independent settings of {@code previous}.
     * Its spacing is unset, so the volume's own (from its header, or a raw file's sidecar) is used, as on the
     * command line.
     */
    public static Scene forVolume(Volume v, Path file, Scene previous, int width, int height) {
        IsoSettings iso = previous == null ? IsoSettings.DEFAULT : previous.iso();
        Scene.Builder b = previous == null ? Scene.builder(file).mode(Mode.COMPOSITE)
                : previous.toBuilder().volume(file).step(null).spacing(null);
        double lo = v.min();
        double hi = Math.max(v.max(), lo + 1);
        // the surface a user looks for first: where the background gives way to the first tissue
        double surface = HistogramValley.of(v);
        b.image(width, height)
                .iso(new IsoSettings(surface, iso.color(), iso.refine()))
                .transferFunction(startTransferFunction(lo, hi))
                .levoy(new LevoySettings(surface, 2.0, 0.6, new Color3(0.9, 0.8, 0.7)))
                .kniss(new KnissSettings(lo + 0.4 * (hi - lo), 0.1 * (hi - lo), 0, gradientBound(v, lo, hi), 0.6,
                        new Color3(0.9, 0.8, 0.7)));
        return b.build();
    }

    /** A start that shows something in composite mode: transparent below a third of the range. */
    public static TransferFunction startTransferFunction(double lo, double hi) {
        double r = hi - lo;
        return new TransferFunction(List.of(
                new ControlPoint(lo, Color3.BLACK, 0),
                new ControlPoint(lo + 0.3 * r, new Color3(0.6, 0.3, 0.2), 0),
                new ControlPoint(lo + 0.5 * r, new Color3(0.9, 0.7, 0.5), 0.15),
                new ControlPoint(hi, Color3.WHITE, 0.8)));
    }

    /** An upper bound of any gradient magnitude (without computing the gradients). */
    static double gradientBound(Volume v, double lo, double hi) {
        double h = Math.min(v.spacing(0), Math.min(v.spacing(1), v.spacing(2)));
        return (hi - lo) * Math.sqrt(3) / h;
    }
}
