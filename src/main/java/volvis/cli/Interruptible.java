package volvis.cli;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * Turns Ctrl+C (the JVM's shutdown on SIGINT or SIGTERM) during a long command into a cancelled render:
 * the shutdown waits until the command has stopped its threads and left nothing half-written, at most
 * {@link #GRACE_SECONDS}. Removed again when the command ends.
 */
final class Interruptible implements AutoCloseable {
    static final int GRACE_SECONDS = 10;

    private final CountDownLatch stopped = new CountDownLatch(1);
    private final Thread hook = new Thread(this::onShutdown, "volvis-interrupt");
    private volatile boolean requested;

    Interruptible() {
        try {
            Runtime.getRuntime().addShutdownHook(hook);
        } catch (IllegalStateException e) { // the JVM is shutting down already
            requested = true;
        }
    }

    /** Whether the user asked the command to stop. */
    boolean requested() {
        return requested;
    }

    private void onShutdown() {
        requested = true;
        try {
            stopped.await(GRACE_SECONDS, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        stopped.countDown();
        if (!requested) {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException e) {
                // shutting down: the hook has already been started and returns at once
            }
        }
    }
}
