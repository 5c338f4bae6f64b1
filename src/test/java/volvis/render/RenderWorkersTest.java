package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/**
 * The renderer's threads: one frame's work on the calling thread and on exactly the asked number of pooled helpers
 * at once (a barrier of all of them trips only then), daemon helpers, a pool resized to the new count with the old
 * one let go, and failures and interrupts reported, not lost.
 */
class RenderWorkersTest {
    private static final long WAIT_S = 5;

    /** Work that waits until {@code parties} threads run it at once; records the threads that ran it. */
    private static Runnable together(int parties, Set<Thread> ran) {
        CyclicBarrier barrier = new CyclicBarrier(parties);
        return () -> {
            ran.add(Thread.currentThread());
            try {
                barrier.await(WAIT_S, TimeUnit.SECONDS);
            } catch (Exception e) {
                throw new IllegalStateException("not all " + parties + " ran at once", e);
            }
        };
    }

    @Test
    void theCallerAndExactlyTheAskedHelpersRunAtOnceWhateverTheCountBefore() throws InterruptedException {
        RenderWorkers workers = new RenderWorkers();
        Thread caller = Thread.currentThread();
        Set<Thread> first = ConcurrentHashMap.newKeySet();
        workers.runEverywhere(together(3, first), 2, () -> { }, () -> { });
        assertEquals(3, first.size());
        assertTrue(first.contains(caller));
        for (Thread t : first) {
            if (t != caller) {
                assertTrue(t.isDaemon(), "helpers never keep the JVM alive");
                assertEquals("volvis-render", t.getName());
            }
        }
        for (int helpers : new int[] {4, 4, 1, 3}) {
            Set<Thread> ran = ConcurrentHashMap.newKeySet();
            workers.runEverywhere(together(helpers + 1, ran), helpers, () -> { }, () -> { });
            assertEquals(helpers + 1, ran.size(), helpers + " helpers");
        }
        // the first pool was let go when the count changed: its threads end (they would idle for 10 s otherwise)
        for (Thread t : first) {
            if (t != caller) {
                t.join(3000);
                assertFalse(t.isAlive(), "a helper of the replaced pool");
            }
        }
        Set<Thread> alone = ConcurrentHashMap.newKeySet();
        workers.runEverywhere(together(1, alone), 0, () -> { }, () -> { });
        assertEquals(Set.of(caller), alone, "no helpers: the caller alone");
    }

    @Test
    void theCallersFailureStopsTheOthersAndIsRethrown() {
        RenderWorkers workers = new RenderWorkers();
        Thread caller = Thread.currentThread();
        AtomicInteger stops = new AtomicInteger();
        IllegalStateException boom = new IllegalStateException("caller");
        RuntimeException thrown = assertThrows(RuntimeException.class, () -> workers.runEverywhere(() -> {
            if (Thread.currentThread() == caller) {
                throw boom;
            }
        }, 2, stops::incrementAndGet, () -> { }));
        assertSame(boom, thrown);
        assertTrue(stops.get() >= 1, "the others were told to stop");
    }

    @Test
    void aHelpersFailureIsRethrownAsItselfAndTheCallersComesFirst() {
        RenderWorkers workers = new RenderWorkers();
        Thread caller = Thread.currentThread();
        AtomicInteger stops = new AtomicInteger();
        IllegalArgumentException helper = new IllegalArgumentException("helper");
        RuntimeException thrown = assertThrows(RuntimeException.class, () -> workers.runEverywhere(() -> {
            if (Thread.currentThread() != caller) {
                throw helper;
            }
        }, 2, stops::incrementAndGet, () -> { }));
        assertSame(helper, thrown, "the cause, not an ExecutionException");
        assertTrue(stops.get() >= 1);
        IllegalStateException first = new IllegalStateException("caller");
        RuntimeException both = assertThrows(RuntimeException.class, () -> workers.runEverywhere(() -> {
            throw Thread.currentThread() == caller ? first : new IllegalArgumentException("helper");
        }, 2, () -> { }, () -> { }));
        assertSame(first, both);
        AssertionError error = new AssertionError("an error in a helper");
        assertSame(error, assertThrows(AssertionError.class, () -> workers.runEverywhere(() -> {
            if (Thread.currentThread() != caller) {
                throw error;
            }
        }, 1, () -> { }, () -> { })));
    }

    @Test
    void anInterruptWhileWaitingIsReportedAndKept() {
        RenderWorkers workers = new RenderWorkers();
        AtomicInteger interrupted = new AtomicInteger();
        Thread caller = Thread.currentThread();
        Runnable slowHelpers = () -> {
            if (Thread.currentThread() != caller) {
                try {
                    Thread.sleep(300); // still running when the interrupted caller starts to wait
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        Thread.currentThread().interrupt();
        try {
            workers.runEverywhere(slowHelpers, 2, () -> { }, interrupted::incrementAndGet);
            assertTrue(Thread.currentThread().isInterrupted(), "the interrupt flag is kept");
        } finally {
            Thread.interrupted();
        }
        assertTrue(interrupted.get() >= 1, "the caller was told");
        workers.runEverywhere(() -> { }, 2, () -> { }, () -> {
            throw new AssertionError("no interrupt, no report");
        });
    }
}
