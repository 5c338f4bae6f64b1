package volvis.cli;

import java.io.PrintStream;
import java.util.Locale;
import java.util.function.DoubleSupplier;

/**
 * A long frame's progress on stderr: once a frame has run {@code firstReportMs} (2 s) and looks like it
 * will take more than {@code longFrameMs} (5 s) in all, a line every {@code intervalMs} (5 s) with the
 * share done and an estimate of the time left (from the rate so far), and one line when it is done.
 * Short frames print nothing.
 */
final class ProgressLine implements AutoCloseable {
    /** When to speak, in milliseconds. */
    record Timing(long firstReportMs, long longFrameMs, long intervalMs) {
        static final Timing DEFAULT = new Timing(2_000, 5_000, 5_000);
    }

    private final DoubleSupplier progress;
    private final Timing timing;
    private final PrintStream err;
    private final long start = System.nanoTime();
    private final Thread thread;
    private volatile boolean finished;
    private boolean printed;

    /** Watches {@code progress}, the fraction of the frame done (0..1). */
    ProgressLine(DoubleSupplier progress, PrintStream err, Timing timing) {
        this.progress = progress;
        this.timing = timing;
        this.err = err;
        this.thread = new Thread(this::watch, "volvis-progress");
        thread.setDaemon(true);
        thread.start();
    }

    private void watch() {
        long next = timing.firstReportMs();
        while (!finished) {
            try {
                Thread.sleep(Math.max(10, Math.min(100, timing.intervalMs() / 4)));
            } catch (InterruptedException e) {
                return;
            }
            long elapsed = elapsedMs();
            if (elapsed < next || finished) {
                continue;
            }
            double done = progress.getAsDouble();
            if (done == 0 || elapsed / done > timing.longFrameMs()) {
                report(elapsed, done);
                next = elapsed + timing.intervalMs();
            }
        }
    }

    private synchronized void report(long elapsed, double done) {
        if (finished) {
            return;
        }
        String left = done == 0 ? "no ray finished yet" : "about " + duration((long) (elapsed * (1 - done) / done)) + " left";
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
            if (printed && progress.getAsDouble() >= 1) {
                err.println("volvis render: frame done in " + duration(elapsedMs()));
            }
        }
        thread.interrupt();
    }
}
