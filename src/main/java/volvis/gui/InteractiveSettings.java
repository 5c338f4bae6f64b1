package volvis.gui;

import volvis.render.RenderOptions;

/**
 * The user's quality knobs for frames made while dragging (not part of the scene). Event thread only.
 *
 * <p>With adaptation on (the default), the block size of the next drag frame is chosen from the measured
 * time of the last frame, like a level-of-detail "desired update rate": the renderer stays a pure function
 * of (scene, options); only this GUI policy looks at the clock. The user's block size is the starting
 * point before anything was measured and the block size used when adaptation is off.
 */
public final class InteractiveSettings {
    /** Default time budget of one drag frame. */
    public static final double DEFAULT_TARGET_MILLIS = 30;
    /** Coarsest block the adaptation picks: beyond 8×8 the picture is no longer worth looking at. */
    public static final int MAX_ADAPTIVE_BLOCK = 8;
    /** A finer block is taken only when it is predicted to fit this fraction of the target (no flicker). */
    static final double FINER_MARGIN = 0.8;

    private boolean enabled = true;
    private boolean adaptive = true;
    private double targetMillis = DEFAULT_TARGET_MILLIS;
    private double stepMultiplier = 2;
    private int blockSize = 3;
    private int adaptedBlockSize = -1; // -1: nothing measured yet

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
     * Learns from a finished drag frame the block size for the next one. Full frames are not used: their
     * cost per ray does not predict a block frame's (measured once: a 256³ phantom's full frame predicted 19 ms
     * for k = 3 at step ×2, which took 74 ms), so a new drag starts from the block size the last one ended with.
     */
    public void frameDone(Frame f) {
        if (!f.interactive() || f.millis() <= 0 || f.width() <= 0 || f.height() <= 0) {
            return; // a full frame, or too fast to measure: keep what we have
        }
        RenderOptions o = f.options();
        double millisPerSampledRay = f.millis() * o.stepMultiplier() / rays(f.width(), f.height(), o.blockSize());
        adaptedBlockSize = chooseBlockSize(millisPerSampledRay, f.width(), f.height(), stepMultiplier,
                o.blockSize(), targetMillis);
    }

    /**
     * The adaptation rule: the smallest block k in [1, {@link #MAX_ADAPTIVE_BLOCK}] whose predicted time
     * fits the target, where a frame is predicted to cost {@code millisPerSampledRay} × rays(k) / multiplier
     * (time grows with the number of rays and with the samples per ray, i.e. 1 / step multiplier). A block
     * finer than {@code currentK} must fit {@link #FINER_MARGIN} × target, so noise does not make it flip
     * between two sizes. When nothing fits, the coarsest block.
     */
    static int chooseBlockSize(double millisPerSampledRay, int width, int height, double multiplier,
                               int currentK, double targetMillis) {
        for (int k = 1; k <= MAX_ADAPTIVE_BLOCK; k++) {
            double predicted = millisPerSampledRay * rays(width, height, k) / multiplier;
            double budget = k < currentK ? FINER_MARGIN * targetMillis : targetMillis;
            if (predicted <= budget) {
                return k;
            }
        }
        return MAX_ADAPTIVE_BLOCK;
    }

    /** Rays of a frame with one ray per k×k block (partial blocks at the right and bottom included). */
    static long rays(int width, int height, int k) {
        return (long) ((width + k - 1) / k) * ((height + k - 1) / k);
    }
}
