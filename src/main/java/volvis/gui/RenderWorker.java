package volvis.gui;

import java.util.concurrent.CancellationException;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.Scene;

/**
 * The single background render thread. Each request replaces the one waiting and cancels the frame
 * in flight, so the newest scene is always the next one drawn; only a quick (interactive, coarser) frame is
 * let finish when a full frame is asked for behind it, so that the full frame that follows a drag's release or
 * the wheel's rest never throws away the quick frame the user was about to see (on a slow machine or a large
 * volume it would otherwise show nothing until the full frame). Results and errors reach their consumers on
 * the Swing event thread.
 */
public final class RenderWorker implements AutoCloseable {
    private record Request(RaycastRenderer renderer, Scene scene, RenderOptions options, boolean interactive) {
    }

    private final FrameRenderer frames;
    private final Consumer<Frame> onFrame;
    private final Consumer<String> onError;
    private final Thread thread;
    private Request pending;
    /** The request being rendered, or null. */
    private Request current;
    private boolean busy;
    private boolean closed;

    public RenderWorker(FrameRenderer frames, Consumer<Frame> onFrame, Consumer<String> onError) {
        this.frames = frames;
        this.onFrame = onFrame;
        this.onError = onError;
        this.thread = new Thread(this::loop, "volvis-render");
        thread.setDaemon(true);
        thread.start();
    }

    /** Asks for a frame; cancels what is being rendered (but a quick frame when this one is a full frame). */
    public synchronized void request(RaycastRenderer renderer, Scene scene, RenderOptions options,
                                     boolean interactive) {
        pending = new Request(renderer, scene, options, interactive);
        notifyAll();
    }

    /** Whether a frame is being rendered or waiting. */
    public synchronized boolean isBusy() {
        return busy || pending != null;
    }

    /** Whether a request waits behind the frame in flight (a finished frame is then already out of date). */
    public synchronized boolean hasWaitingRequest() {
        return pending != null;
    }

    /** Whether the frame in flight is to be given up: a newer request waits, and it is not a quick frame a full one waits behind. */
    private synchronized boolean newerRequestWaiting() {
        if (closed) {
            return true;
        }
        return pending != null && !(isQuick(current) && !pending.interactive());
    }

    private static boolean isQuick(Request r) {
        return r != null && r.interactive() && !r.options().equals(RenderOptions.full());
    }

    private synchronized Request take() throws InterruptedException {
        busy = false;
        current = null;
        notifyAll();
        while (pending == null && !closed) {
            wait();
        }
        if (closed) {
            return null;
        }
        Request r = pending;
        pending = null;
        current = r;
        busy = true;
        return r;
    }

    private void loop() {
        try {
            Request r;
            while ((r = take()) != null) {
                render(r);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void render(Request r) {
        long start = System.nanoTime();
        try {
            int[] argb = frames.render(r.renderer(), r.scene(), r.options(), this::newerRequestWaiting);
            long ms = (System.nanoTime() - start) / 1_000_000;
            Frame f = new Frame(argb, r.scene(), r.options(), r.interactive(), ms);
            SwingUtilities.invokeLater(() -> onFrame.accept(f));
        } catch (CancellationException e) {
            // a newer request replaced this frame
        } catch (RuntimeException | OutOfMemoryError e) {
            String msg = e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
            SwingUtilities.invokeLater(() -> onError.accept(msg));
        }
    }

    @Override
    public synchronized void close() {
        closed = true;
        notifyAll();
    }
}
