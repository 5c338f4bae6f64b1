package volvis.render;

import volvis.scene.GrayWindow;
import volvis.scene.Mapping;
import volvis.scene.TransferFunction;

/**
 * The {@code mapping} of slicer, MIP and LMIP: a value to a colour over the background. Gray is
 * clamp((value − low) / width, 0, 1) with the scene's {@code window}, by default value / (the volume's
 * maximum), 0 when that maximum is 0, and opaque; the transfer-function mapping
 * puts the TF colour with its uncorrected opacity over the background. Owns scratch: one per thread.
 */
final class ValueColoring {
    private final boolean gray;
    /** The value mapped to grey 0. */
    private final double low;
    /** 1 / the window's width (without a window, 1 / max: exactly the old value / max, to the bit). */
    private final double scale;
    private final TransferFunction tf;
    private final double bgR;
    private final double bgG;
    private final double bgB;
    private final double[] rgba = new double[4];

    ValueColoring(Frame frame) {
        this.gray = frame.scene.mapping() == Mapping.GRAY;
        GrayWindow window = frame.scene.window();
        if (window == null) {
            int max = frame.volume.max();
            this.low = 0;
            this.scale = max > 0 ? 1.0 / max : 0;
        } else {
            this.low = window.low();
            this.scale = 1 / window.width();
        }
        this.tf = frame.scene.effectiveTransferFunction(frame.volume);
        this.bgR = frame.backgroundR;
        this.bgG = frame.backgroundG;
        this.bgB = frame.backgroundB;
    }

    void color(double value, double[] rgb) {
        if (gray) {
            double g = Math.min(1, Math.max(0, (value - low) * scale));
            rgb[0] = g;
            rgb[1] = g;
            rgb[2] = g;
            return;
        }
        tf.evaluate(value, rgba);
        double a = rgba[3];
        rgb[0] = a * rgba[0] + (1 - a) * bgR;
        rgb[1] = a * rgba[1] + (1 - a) * bgG;
        rgb[2] = a * rgba[2] + (1 - a) * bgB;
    }
}
