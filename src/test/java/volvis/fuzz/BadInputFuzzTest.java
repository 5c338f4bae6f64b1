package volvis.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 16: feeds the command line mutant volumes, scenes and command lines (in-process, one thread per case
 * with a time limit) and checks its promise on bad input for each (see {@link CliPromise}). All failures
 * of a run are reported together.
 *
 * <p>System properties: {@code fuzz.cases} (random cases, default 300), {@code fuzz.seed} (default 16),
 * {@code fuzz.timeout} (seconds per case, default 10), {@code fuzz.only} (comma-separated case ids such as
 * {@code F012,R0042}, to rerun those alone), {@code fuzz.maxHeapMb} (the bound on the heap a case leaves reachable, default 512).
 */
class BadInputFuzzTest {
    static final int CASES = Integer.getInteger("fuzz.cases", 300);
    static final long SEED = Long.getLong("fuzz.seed", 16L);
    static final Duration TIMEOUT = Duration.ofSeconds(Long.getLong("fuzz.timeout", 10L));
    static final long MAX_HEAP_MB = Long.getLong("fuzz.maxHeapMb", 512L);
    static final Set<String> ONLY = Arrays.stream(System.getProperty("fuzz.only", "").split(","))
            .map(String::trim).filter(s -> !s.isEmpty()).collect(Collectors.toSet());

    /** Per family: cases, exit 0, exit 2, other (1, exception, hang), skipped. */
    private final Map<String, int[]> counts = new TreeMap<>();
    private final List<String> failures = new ArrayList<>();
    private long peakHeap;
    private String peakHeapCase = "";

    @Test
    void theCommandLineKeepsItsPromiseOnBadInput(@TempDir Path tmp) throws Exception {
        long start = System.nanoTime();
        Map<String, CaseMaker> cases = cases();
        for (Map.Entry<String, CaseMaker> e : cases.entrySet()) {
            if (ONLY.isEmpty() || ONLY.contains(e.getKey())) {
                runOne(e.getKey(), e.getValue(), Files.createDirectories(tmp.resolve(e.getKey())));
            }
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        System.out.println(summary(seconds));
        assertTrue(failures.isEmpty(), failures.size() + " of the fuzz cases (seed " + SEED + ") broke the promise:\n\n"
                + String.join("\n\n", failures));
        assertTrue(peakHeap < MAX_HEAP_MB << 20, "reachable heap reached " + (peakHeap >> 20) + " MB after " + peakHeapCase);
    }

    /** The fixed cases (F...) and the random ones (R...), in run order. */
    static Map<String, CaseMaker> cases() {
        Map<String, CaseMaker> cases = new LinkedHashMap<>();
        List<CaseMaker> fixed = OddCases.all();
        for (int i = 0; i < fixed.size(); i++) {
            cases.put(String.format("F%03d", i), fixed.get(i));
        }
        for (int i = 0; i < CASES; i++) {
            long caseSeed = mix(SEED * 0x9E3779B97F4A7C15L + i); // each case reproducible on its own
            cases.put(String.format("R%04d", i), (dir, tag) -> {
                Random r = new Random(caseSeed);
                return r.nextBoolean() ? new VolumeMutants(r, dir, tag).next() : new SceneMutants(r, dir, tag).next();
            });
        }
        return cases;
    }

    /** A 64-bit finaliser (MurmurHash3's), so that neighbouring case seeds give unrelated first draws. */
    static long mix(long z) {
        z = (z ^ (z >>> 33)) * 0xff51afd7ed558ccdL;
        z = (z ^ (z >>> 33)) * 0xc4ceb9fe1a85ec53L;
        return z ^ (z >>> 33);
    }

    private void runOne(String id, CaseMaker maker, Path dir) {
        CliCase c;
        try {
            c = maker.make(dir, id);
        } catch (Exception | Error e) {
            failures.add(id + ": the harness could not build the case: " + e);
            return;
        }
        if (c == null) {
            counts.computeIfAbsent("(skipped here)", k -> new int[5])[4]++;
            return;
        }
        CliRun run = CliRun.of(c, TIMEOUT);
        int[] n = counts.computeIfAbsent(c.family(), k -> new int[5]);
        n[0]++;
        n[run.timedOut() || run.thrown() != null ? 3 : run.status() == 0 ? 1 : run.status() == 2 ? 2 : 3]++;
        List<String> broken = CliPromise.violations(c, run);
        if (!broken.isEmpty()) {
            failures.add(report(id, c, run, broken));
        }
        long used = retainedHeap();
        if (used > peakHeap) {
            peakHeap = used;
            peakHeapCase = id + " (" + c.description() + ")";
        }
    }

    /**
     * The heap a case left in use: what is still reachable once garbage is collected (collected only when the
     * heap holds more than 256 MB, so most cases cost no collection). A case that keeps memory after it
     * ended, or a reader that held on to a huge allocation, shows here.
     */
    private static long retainedHeap() {
        Runtime rt = Runtime.getRuntime();
        long used = rt.totalMemory() - rt.freeMemory();
        if (used > 256L << 20) {
            System.gc();
            used = rt.totalMemory() - rt.freeMemory();
        }
        return used;
    }

    private static String report(String id, CliCase c, CliRun run, List<String> broken) {
        String err = run.err().length() > 300 ? run.err().substring(0, 300) + "...(" + run.err().length() + " chars)" : run.err();
        return id + " [" + c.family() + "] " + c.description() + "\n  " + c.commandLine()
                + "\n  exit " + (run.timedOut() ? "none (timed out)" : run.thrown() != null ? "none (threw)" : run.status())
                + ": " + String.join("; ", broken)
                + "\n  stderr: " + err.strip().replace("\n", "\n          ");
    }

    private String summary(double seconds) {
        StringBuilder s = new StringBuilder(String.format("fuzz: seed %d, %d random cases, %.1f s, peak heap %d MB (after %s)%n",
                SEED, CASES, seconds, peakHeap >> 20, peakHeapCase));
        s.append(String.format("%-16s %6s %6s %6s %6s %6s%n", "family", "cases", "exit0", "exit2", "other", "skip"));
        counts.forEach((family, n) -> s.append(String.format("%-16s %6d %6d %6d %6d %6d%n", family, n[0], n[1], n[2], n[3], n[4])));
        s.append(failures.size()).append(" failing cases");
        return s.toString();
    }
}
