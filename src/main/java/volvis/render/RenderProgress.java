package volvis.render;

import java.util.concurrent.atomic.AtomicInteger;

/**
 * How far one frame has come, for a caller that shows progress on a long render: the renderer sets the
 * tile count when the frame starts and counts each finished tile; any thread may read the fraction.
 */
public final class RenderProgress {
    private volatile int tiles;
    private final AtomicInteger done = new AtomicInteger();

    void start(int tileCount) {
        done.set(0);
        tiles = tileCount;
    }

    void tileDone() {
        done.incrementAndGet();
    }

    /** The fraction of the frame's tiles finished, 0 before the frame's rays start. */
    public double fraction() {
        int n = tiles;
        return n == 0 ? 0 : Math.min(1, done.get() / (double) n);
    }
}
