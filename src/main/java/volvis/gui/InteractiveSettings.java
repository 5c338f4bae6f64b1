package volvis.gui;

import volvis.render.RenderOptions;
import volvis.scene.Scene;
import volvis.scene.View;

/**
 * The user's quality knobs for frames made while dragging (not part of the scene). Event thread only.
 *
 * <p>With adaptation on (the default), the block size of the next drag frame is chosen from the measured
 * time of the last frame, like a level-of-detail "desired update rate": the renderer stays a pure function
 * of (scene, options); only this GUI policy looks at the clock. A drag starts from the block size the last one
 * ended with; when the scene has changed since (anything but the rotation: the transfer function, shading, mode,
 * image size, zoom, a new volume), from the one the last full frame predicts. The user's block size is the
 * starting point before anything was measured and the block size used when adaptation is off.
 */
public final class InteractiveSettings {
    /** Default time budget of one drag frame. */
    public static final double DEFAULT_TARGET_MILLIS = 30;
    /** Coarsest block the adaptation picks: beyond 8×8 the picture is no longer worth looking at. */
    public static final int MAX_ADAPTIVE_BLOCK = 8;
    /** A finer block is taken only when it is predicted to fit this fraction of the target (no flicker). */
    static final double FINER_MARGIN = 0.8;
    /**
     * A frame of one ray per k×k block takes about 1/k^1.5 of the time at k = 1, not 1/k² (its ray count): the
     * rays lie k pixels apart and share fewer cache lines, and a ray pays the same set-up per brick for fewer
     * samples. Fitted on the perf scenes with Phong (64³ to 256³ volumes, 512², k = 2…8, step ×2: the time
     * × k^1.5 × multiplier / the full frame's is 0.94–1.44; docs/performance.md, "What the renderer does to be fast").
     */
    static final double BLOCK_EXPONENT = 1.5;
    /**
     * A full frame predicts a drag frame less well than a drag frame does (that ratio reached 1.44 on the 64³–256³
     * perf scenes and 1.8 on the 512³ phantom, whose rays are 1.7 voxels apart already at k = 1): its time counts
     * this much more, so that the first drag frame fits, and the next frames refine the block.
     */
    static final double FULL_FRAME_CAUTION = 1.5;

    private boolean enabled = true;
    private boolean adaptive = true;
    private double targetMillis = DEFAULT_TARGET_MILLIS;
    /**
     * 1: a drag frame keeps the scene's step, so it is a lower-resolution rendering of the same picture. A longer
     * step skips thin shells (an isosurface's crossing, Levoy's contour, a rib in composite), and with one ray per
     * block each miss became a dark block on the block grid; the block size alone buys the speed.
     */
    public static final double DEFAULT_STEP_MULTIPLIER = 1;

    private double stepMultiplier = DEFAULT_STEP_MULTIPLIER;
    private int blockSize = 3;
    private int adaptedBlockSize = -1; // -1: nothing measured yet
    private Scene lastMeasured; // the scene of the frame adaptedBlockSize comes from, rotation taken out

    public boolean enabled() {
        return enabled;
    }

    public void setEnabled(boolean enabled) {
        this.enabled = enabled;
    }

    public boolean adaptive() {
        return adaptive;
    }

    public void setAdaptive(boolean adaptive) {
        this.adaptive = adaptive;
    }

    public double targetMillis() {
        return targetMillis;
    }

    public void setTargetMillis(double ms) {
        this.targetMillis = Math.max(1, ms);
    }

    public double stepMultiplier() {
        return stepMultiplier;
    }

    public void setStepMultiplier(double m) {
        this.stepMultiplier = Math.max(1, m);
    }

    public int blockSize() {
        return blockSize;
    }

    public void setBlockSize(int k) {
        this.blockSize = Math.max(1, k);
    }

    /** The block size the next drag frame will use. */
    public int nextBlockSize() {
        return adaptive && adaptedBlockSize > 0 ? adaptedBlockSize : blockSize;
    }

    /** The options for a frame: interactive ones while dragging (if enabled), else full quality. */
    public RenderOptions options(boolean interactive) {
        return interactive && enabled ? RenderOptions.interactive(stepMultiplier, nextBlockSize()) : RenderOptions.full();
    }

    /**
     * Learns the block size for the next drag frame: from a drag frame, always; from a full frame, only when its
     * scene differs from the one last measured (apart from the rotation), so that a drag on a heavier scene
     * does not start with the block size of a lighter one.
     */
    public void frameDone(Frame f) {
        if (f.millis() <= 0 || f.width() <= 0 || f.height() <= 0) {
            return; // too fast to measure: keep what we have
        }
        Scene measured = unrotated(f.scene());
        if (!f.interactive() && measured.equals(lastMeasured)) {
            return; // the drag frames of this scene are the better measurement
        }
        RenderOptions o = f.options();
        double millisAtFullQuality = f.millis() * Math.pow(o.blockSize(), BLOCK_EXPONENT) * o.stepMultiplier()
                * (f.interactive() ? 1 : FULL_FRAME_CAUTION);
        adaptedBlockSize = chooseBlockSize(millisAtFullQuality, stepMultiplier,
                f.interactive() ? o.blockSize() : MAX_ADAPTIVE_BLOCK + 1, targetMillis);
        lastMeasured = measured;
    }

    /** The scene with the view's rotation taken out: what a drag leaves unchanged. */
    private static Scene unrotated(Scene s) {
        View v = s.view();
        return s.toBuilder().view(new View(0, 0, 0, v.zoom(), v.panX(), v.panY())).build();
    }

    /**
     * The adaptation rule: the smallest block k in [1, {@link #MAX_ADAPTIVE_BLOCK}] whose predicted time fits
     * the target, where a frame of block k and step multiplier m is predicted to take
     * {@code millisAtFullQuality} / (k^{@link #BLOCK_EXPONENT} · m). A block finer than {@code currentK} must fit
     * {@link #FINER_MARGIN} × target, so noise does not make it flip between two sizes (a full frame's
     * prediction, with no current block, must fit it for every k). When nothing fits, the coarsest block.
     */
    static int chooseBlockSize(double millisAtFullQuality, double multiplier, int currentK, double targetMillis) {
        for (int k = 1; k <= MAX_ADAPTIVE_BLOCK; k++) {
            double predicted = millisAtFullQuality / (Math.pow(k, BLOCK_EXPONENT) * multiplier);
            double budget = k < currentK ? FINER_MARGIN * targetMillis : targetMillis;
            if (predicted <= budget) {
                return k;
            }
        }
        return MAX_ADAPTIVE_BLOCK;
    }
}
