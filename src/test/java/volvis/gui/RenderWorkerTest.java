package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import volvis.render.RenderOptions;
import volvis.scene.Scene;

/**
 * Which frame in flight a new request cancels (no display needed): a quick frame lives on when the full frame of a
 * release or of the wheel's rest is asked for behind it; any other frame gives way to the newer request.
 */
class RenderWorkerTest {
    private static final Scene FIRST = Scene.builder(Path.of("v.fld")).image(8, 8).build();
    private static final Scene SECOND = Scene.builder(Path.of("v.fld")).image(9, 9).build();
    private static final RenderOptions QUICK = RenderOptions.interactive(1, 4);

    private final List<Frame> frames = new CopyOnWriteArrayList<>();
    private final CountDownLatch started = new CountDownLatch(1);
    private final CountDownLatch release = new CountDownLatch(1);

    /** The first frame waits for {@link #release}, then gives up if the worker says so, as the ray caster does. */
    private RenderWorker worker() {
        return new RenderWorker((renderer, scene, options, cancelled) -> {
            if (scene == FIRST) {
                started.countDown();
                try {
                    release.await(10, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                if (cancelled.getAsBoolean()) {
                    throw new CancellationException();
                }
            }
            return new int[scene.width() * scene.height()];
        }, frames::add, m -> { });
    }

    private List<Scene> shownAfter(RenderWorker w, int count) throws Exception {
        long end = System.currentTimeMillis() + 10_000;
        while (frames.size() < count || w.isBusy()) {
            assertTrue(System.currentTimeMillis() < end, "frames: " + frames);
            Thread.sleep(10);
        }
        javax.swing.SwingUtilities.invokeAndWait(() -> { }); // frames reach onFrame on the event thread
        return frames.stream().map(Frame::scene).toList();
    }

    private List<Scene> run(RenderOptions firstOptions, boolean firstInteractive, RenderOptions secondOptions,
                            boolean secondInteractive, int expectedFrames) throws Exception {
        try (RenderWorker w = worker()) {
            w.request(null, FIRST, firstOptions, firstInteractive);
            assertTrue(started.await(10, TimeUnit.SECONDS));
            w.request(null, SECOND, secondOptions, secondInteractive);
            release.countDown();
            return shownAfter(w, expectedFrames);
        }
    }

    @Test
    void aQuickFrameInFlightIsShownBeforeTheFullFrameBehindIt() throws Exception {
        assertEquals(List.of(FIRST, SECOND), run(QUICK, true, RenderOptions.full(), false, 2));
    }

    @Test
    void aNewerQuickFrameReplacesTheQuickFrameInFlight() throws Exception {
        assertEquals(List.of(SECOND), run(QUICK, true, QUICK, true, 1));
    }

    @Test
    void aFullFrameInFlightGivesWayToAnyNewerRequest() throws Exception {
        assertEquals(List.of(SECOND), run(RenderOptions.full(), false, RenderOptions.full(), false, 1));
    }

    @Test
    void aDragFrameAtFullQualityIsNoQuickFrame() throws Exception {
        // interactive frames switched off: a drag asks for full frames, which the release may cancel
        assertEquals(List.of(SECOND), run(RenderOptions.full(), true, RenderOptions.full(), false, 1));
    }
}
