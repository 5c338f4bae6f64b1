package volvis.render;

import java.util.concurrent.atomic.AtomicLong;

/**
 * How far one frame has come, for a caller that shows progress on a long render: the renderer sets the
 * ray count when the frame starts and adds each finished row of a tile (a few dozen rays, so that even a
 * one-tile frame of long rays moves); any thread may read the fraction.
 */
public final class RenderProgress {
    private volatile long rays;
    private final AtomicLong done = new AtomicLong();

    void start(long rayCount) {
        done.set(0);
        rays = rayCount;
    }

    void raysDone(int count) {
        done.addAndGet(count);
    }

    /** The fraction of the frame's rays traced, 0 before the frame's rays start. */
    public double fraction() {
        long n = rays;
        return n == 0 ? 0 : Math.min(1, done.get() / (double) n);
    }
}
