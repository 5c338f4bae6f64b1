package volvis.render;

import java.util.function.IntSupplier;

/**
 * How far one frame has come, for a caller that shows progress on a long render. It reads the tile
 * counter the workers take their tiles from, so the ray loop does no bookkeeping for it: tiles taken
 * less those the workers may still be on count as done. Any thread may read the fraction.
 */
public final class RenderProgress {
    private volatile IntSupplier tilesTaken = () -> 0;
    private volatile int tiles;
    private volatile int workers;
    private volatile boolean finished;

    void start(IntSupplier tilesTaken, int tiles, int workers) {
        this.finished = false;
        this.workers = workers;
        this.tiles = tiles;
        this.tilesTaken = tilesTaken;
    }

    void finish() {
        finished = true;
    }

    /** The fraction of the frame done (by whole tiles, a lower bound while it runs), 0 before it starts. */
    public double fraction() {
        if (finished) {
            return 1;
        }
        int n = tiles;
        if (n == 0) {
            return 0;
        }
        int done = Math.min(tilesTaken.getAsInt(), n) - workers;
        return Math.max(0, done) / (double) n;
    }
}
