package volvis.cli;

import java.io.PrintStream;
import java.util.Locale;
import volvis.render.RenderProgress;

/**
 * A long frame's progress on stderr: once a frame has run {@link #FIRST_REPORT_MS} and looks like it
 * will take more than {@link #LONG_FRAME_MS} in all, a line every {@link #INTERVAL_MS} with the share
 * done and an estimate of the time left (from the rate so far), and one line when it is done. Short
 * frames print nothing.
 */
final class ProgressLine implements AutoCloseable {
    static final long FIRST_REPORT_MS = 2_000;
    static final long LONG_FRAME_MS = 5_000;
    static final long INTERVAL_MS = 5_000;

    private final RenderProgress progress;
    private final PrintStream err;
    private final long start = System.nanoTime();
    private final Thread thread;
    private volatile boolean finished;
    private boolean printed;

    ProgressLine(RenderProgress progress, PrintStream err) {
        this.progress = progress;
        this.err = err;
        this.thread = new Thread(this::watch, "volvis-progress");
        thread.setDaemon(true);
        thread.start();
    }

    private void watch() {
        long next = FIRST_REPORT_MS;
        while (!finished) {
            try {
                Thread.sleep(100);
            } catch (InterruptedException e) {
                return;
            }
            long elapsed = elapsedMs();
            if (elapsed < next || finished) {
                continue;
            }
            double done = progress.fraction();
            if (done == 0 || elapsed / done > LONG_FRAME_MS) {
                report(elapsed, done);
                next = elapsed + INTERVAL_MS;
            }
        }
    }

    private synchronized void report(long elapsed, double done) {
        if (finished) {
            return;
        }
        String left = done == 0 ? "no tile finished yet" : "about " + duration((long) (elapsed * (1 - done) / done)) + " left";
        err.println(String.format(Locale.ROOT, "volvis render: %.0f%% of the frame after %s, %s (Ctrl+C stops it)",
                100 * done, duration(elapsed), left));
        printed = true;
    }

    private long elapsedMs() {
        return (System.nanoTime() - start) / 1_000_000;
    }

    /** "4 s", "2 min 05 s", "1 h 03 min". */
    static String duration(long ms) {
        long s = Math.round(ms / 1000.0);
        if (s < 60) {
            return s + " s";
        }
        if (s < 3600) {
            return String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60);
        }
        return String.format(Locale.ROOT, "%d h %02d min", s / 3600, (s % 3600) / 60);
    }

    @Override
    public void close() {
        synchronized (this) {
            finished = true;
            if (printed && progress.fraction() >= 1) {
                err.println("volvis render: frame done in " + duration(elapsedMs()));
            }
        }
        thread.interrupt();
    }
}
