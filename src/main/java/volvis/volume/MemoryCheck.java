package volvis.volume;

import java.nio.file.Path;
import java.util.Locale;

/**
 * Refuses an allocation the Java heap cannot hold before it is made, so that a volume (or an image) too
 * large for the heap is reported as such, naming what needs the memory and what the JVM has, rather
 * than as an OutOfMemoryError halfway through. What was loaded before stays loaded.
 */
public final class MemoryCheck {
    private MemoryCheck() {
    }

    /** The bytes the heap can still give: its maximum less what live and not yet collected objects hold. */
    private static long availableHeap() {
        Runtime rt = Runtime.getRuntime();
        return rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
    }

    /**
     * Whether {@code bytes} more fit the heap, with a margin for the buffers that go with them. Collects
     * garbage once before saying no, since unreachable objects count as used until then.
     */
    public static boolean fits(long bytes) {
        long needed = withMargin(bytes);
        if (needed <= availableHeap()) {
            return true;
        }
        System.gc();
        return needed <= availableHeap();
    }

    /** "need 2048 MiB, the heap has 1900 MiB free of at most 2048 MiB; give Java more memory (…)". */
    public static String shortfall(long bytes) {
        long max = Runtime.getRuntime().maxMemory();
        long suggestGiB = Math.max(2, (max + withMargin(bytes)) / (1L << 30) + 1);
        return String.format(Locale.ROOT, "need %s, the heap has %s free of at most %s; give Java more memory,"
                + " e.g. JAVA_OPTS=-Xmx%dg", mib(bytes), mib(Math.max(availableHeap(), 0)), mib(max), suggestGiB);
    }

    /** Throws when the voxels of {@code file} ({@code bytes}, described by {@code what}) would not fit the heap. */
    public static void requireHeap(Path file, long bytes, String what) throws VolumeFormatException {
        if (!fits(bytes)) {
            throw new VolumeFormatException(file, "too large for this Java heap: " + what + " " + shortfall(bytes));
        }
    }

    private static long withMargin(long bytes) {
        return bytes + (bytes >> 4) + (16L << 20);
    }

    private static String mib(long bytes) {
        return String.format(Locale.ROOT, "%.0f MiB", bytes / 1048576.0);
    }
}
