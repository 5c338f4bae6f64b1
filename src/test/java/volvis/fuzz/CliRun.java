package volvis.fuzz;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Set;
import volvis.cli.Main;

/**
 * The outcome of one in-process {@link Main#run} on its own thread, with a time limit.
 *
 * @param status   the exit status (meaningless when {@code thrown} is set or {@code timedOut})
 * @param thrown   what escaped {@code Main.run}, or null
 * @param timedOut whether it was still running at the time limit
 */
record CliRun(int status, String out, String err, Throwable thrown, boolean timedOut, long millis) {

    static CliRun of(CliCase c, Duration limit) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        int[] status = {-1};
        Throwable[] thrown = {null};
        String[] args = c.args().toArray(String[]::new);
        Set<Thread> before = Thread.getAllStackTraces().keySet();
        Thread worker = new Thread(() -> {
            try {
                status[0] = Main.run(args, o, e);
            } catch (Throwable t) {
                thrown[0] = t;
            }
        }, "fuzz-case");
        worker.setDaemon(true);
        long start = System.nanoTime();
        worker.start();
        boolean finished = join(worker, limit);
        long millis = (System.nanoTime() - start) / 1_000_000;
        if (!finished) {
            c.onTimeout().run();
            Stopper.stopCaseThreads(before);
            join(worker, Duration.ofSeconds(2));
        }
        // join() orders the worker's writes before these reads; a hung worker's partial output is read as it is
        return new CliRun(status[0], out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8),
                thrown[0], !finished, millis);
    }

    private static boolean join(Thread t, Duration limit) {
        try {
            t.join(limit.toMillis());
        } catch (InterruptedException ex) {
            Thread.currentThread().interrupt();
        }
        return !t.isAlive();
    }

    /** Stops the threads a hung case left running, so that they do not slow every later case. */
    static final class Stopper {
        private Stopper() {
        }

        /** The case's own thread and the renderer's workers it started; never the JVM's or the pools' threads. */
        @SuppressWarnings({"deprecation", "removal"})
        static void stopCaseThreads(Set<Thread> before) {
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                boolean ours = t.getName().equals("fuzz-case") || t.getName().equals("volvis-render");
                if (ours && !before.contains(t) && t != Thread.currentThread() && t.isAlive()) {
                    t.interrupt();
                    try {
                        t.stop(); // Java 17 still honours it; newer JDKs throw, and the thread keeps running
                    } catch (UnsupportedOperationException | SecurityException ignored) {
                        // best effort only
                    }
                }
            }
        }
    }
}
