package volvis.gui;

import volvis.render.RenderOptions;

/** The user's quality knobs for frames made while dragging (not part of the scene). Event thread only. */
public final class InteractiveSettings {
    private boolean enabled = true;
    private double stepMultiplier = 2;
    private int blockSize = 3; // with step ×2: under 40 ms on 256³ at 512×512 (docs/performance.md)

    public boolean enabled() {
        return enabled;
    }

    public void setEnabled(boolean enabled) {
        this.enabled = enabled;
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

    /** The options for a frame: interactive ones while dragging (if enabled), else full quality. */
    public RenderOptions options(boolean interactive) {
        return interactive && enabled ? RenderOptions.interactive(stepMultiplier, blockSize) : RenderOptions.full();
    }
}
