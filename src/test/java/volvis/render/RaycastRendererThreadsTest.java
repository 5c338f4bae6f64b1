package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;

import java.util.List;
import java.util.Set;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Volume;

/**
 * A frame's tiles and threads, seen through the cancellation check the workers make before every tile row: the
 * options' thread count is the number of threads at work, progress counts the tiles done (a tile of 32 rows at a
 * time), and a cancellation or a failure stops every worker at its next row.
 */
class RaycastRendererThreadsTest {
    private static final Volume V = bytes(12, 10, 8, (i, j, k) -> (i * 7 + j * 3 + k * 11) % 200);
    /** 256 × 96 pixels: 8 × 3 tiles of 32 × 32. */
    private static final Scene SCENE = scene(Mode.MIP, 256, 96).build();
    private static final int ROWS = 96;

    private static void pause() {
        try {
            Thread.sleep(1);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Test
    void theRendererKeepsItsVolumeAndRefusesWhatTheLimitsRefuseForColoursToo() {
        RaycastRenderer r = new RaycastRenderer(V);
        assertSame(V, r.volume());
        Volume thin = bytes(5, 1, 5, (i, j, k) -> i);
        UnrenderableSceneException e = assertThrows(UnrenderableSceneException.class,
                () -> new RaycastRenderer(thin).renderColors(SCENE, exact()));
        assertEquals("volume", e.key());
        assertThrows(UnrenderableSceneException.class,
                () -> r.renderColors(SCENE.toBuilder().step(1e-300).build(), exact()));
    }

    @Test
    void progressCountsTheTilesDoneWhileTheFrameRuns() {
        RaycastRenderer r = new RaycastRenderer(V);
        RenderProgress progress = new RenderProgress();
        List<Double> seen = new CopyOnWriteArrayList<>();
        r.render(SCENE, exact(), () -> {
            seen.add(progress.fraction());
            return false;
        }, progress);
        assertEquals(ROWS * 8, seen.size(), "one check per row of every tile");
        for (int call = 0; call < seen.size(); call++) {
            // one worker: during tile t (32 rows), t tiles of the 24 are done
            assertEquals((call / 32) / 24.0, seen.get(call), 0, "check " + call);
        }
        assertEquals(1.0, progress.fraction(), 0, "finished");
    }

    @Test
    void theOptionsThreadCountIsTheNumberOfThreadsAtWork() {
        RaycastRenderer r = new RaycastRenderer(V);
        Scene small = scene(Mode.MIP, 96, 64).build(); // 3 × 2 tiles
        for (int threads : new int[] {1, 3}) {
            Set<Thread> working = ConcurrentHashMap.newKeySet();
            r.render(small, exact().withThreads(threads), () -> {
                working.add(Thread.currentThread());
                pause();
                return false;
            });
            assertTrue(working.size() <= threads, threads + " threads asked, " + working.size() + " worked");
            assertTrue(working.contains(Thread.currentThread()), "the caller works too");
            if (threads == 1) {
                assertEquals(1, working.size());
            }
        }
    }

    @Test
    void aCancellationStopsEveryWorkerAtItsNextRow() {
        RaycastRenderer r = new RaycastRenderer(V);
        for (int threads : new int[] {1, 3}) {
            AtomicInteger calls = new AtomicInteger();
            AtomicInteger after = new AtomicInteger();
            java.util.concurrent.atomic.AtomicBoolean cancelled = new java.util.concurrent.atomic.AtomicBoolean();
            BooleanSupplier once = () -> {
                if (cancelled.get()) {
                    after.incrementAndGet();
                    return false;
                }
                if (calls.incrementAndGet() == 20) {
                    cancelled.set(true);
                    return true;
                }
                pause();
                return false;
            };
            RenderProgress progress = new RenderProgress();
            assertThrows(CancellationException.class, () -> r.render(SCENE, exact().withThreads(threads), once, progress));
            // the workers took no tile after the cancellation (without the stop they would have taken all 24)
            assertTrue(progress.fraction() < 0.5, threads + " threads: " + progress.fraction() + " of the tiles taken");
            // a worker between its stop test and its check may check once more; 60 rows were left to do
            assertTrue(after.get() <= 2 * (threads - 1), threads + " threads: " + after.get() + " rows checked after the cancellation");
        }
    }

    @Test
    void aFailureOnTheCallingThreadStopsTheOthersAndIsRethrown() {
        RaycastRenderer r = new RaycastRenderer(V);
        Thread caller = Thread.currentThread();
        AtomicInteger after = new AtomicInteger();
        AtomicInteger failed = new AtomicInteger();
        IllegalStateException boom = new IllegalStateException("a failing check");
        BooleanSupplier failing = () -> {
            pause();
            if (failed.get() > 0) {
                after.incrementAndGet();
            } else if (Thread.currentThread() == caller) {
                failed.incrementAndGet();
                throw boom;
            }
            return false;
        };
        assertSame(boom, assertThrows(IllegalStateException.class, () -> r.render(SCENE, exact().withThreads(3), failing)));
        assertTrue(after.get() <= 4, after.get() + " rows checked after the failure");
    }

    @Test
    void anInterruptedCallerGetsACancellationAndKeepsItsInterrupt() {
        RaycastRenderer r = new RaycastRenderer(V);
        Thread caller = Thread.currentThread();
        AtomicInteger helperRows = new AtomicInteger();
        // the caller waits at its first row until a helper has a tile; helpers take 3 ms a row, so one is still at
        // work (a tile of 32 rows) when the caller, done with its own tiles, waits for them
        BooleanSupplier slowHelpers = () -> {
            if (Thread.currentThread() != caller) {
                helperRows.incrementAndGet();
                long end = System.nanoTime() + 3_000_000;
                while (System.nanoTime() < end) {
                    Thread.onSpinWait();
                }
            } else {
                long give = System.nanoTime() + 5_000_000_000L;
                while (helperRows.get() == 0 && System.nanoTime() < give) {
                    Thread.onSpinWait();
                }
            }
            return false;
        };
        Thread.currentThread().interrupt();
        try {
            assertThrows(CancellationException.class, () -> r.render(SCENE, exact().withThreads(3), slowHelpers));
            assertTrue(Thread.currentThread().isInterrupted());
        } finally {
            Thread.interrupted();
        }
        // the helpers were told to stop: at most the row each was on, not the rest of their tiles (3 ms a row)
        int atThrow = helperRows.get();
        try {
            Thread.sleep(150);
        } catch (InterruptedException e) {
            throw new AssertionError(e);
        }
        assertTrue(helperRows.get() - atThrow <= 2, (helperRows.get() - atThrow) + " helper rows after the cancellation");
        // without an interrupt the same frame renders
        assertEquals(256 * 96, r.render(SCENE, exact().withThreads(3), slowHelpers).length);
    }
}
