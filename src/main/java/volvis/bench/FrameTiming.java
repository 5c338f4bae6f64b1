package volvis.bench;

import java.util.Arrays;
import java.util.function.Supplier;

/**
 * Wall-clock times of repeated frames after a warm-up: median, min and max in milliseconds.
 * The number of timed repeats adapts to the frame's cost (at least {@code minRepeats}, at most
 * {@code maxRepeats}, stopping once {@code budgetMillis} of timed frames have run) and is recorded.
 */
public record FrameTiming(double medianMs, double minMs, double maxMs, int repeats) {

    /** A frame with its timing; {@code frame} is the last image rendered (all are identical by contract). */
    public record Timed<T>(T frame, FrameTiming timing) {
    }

    public static <T> Timed<T> measure(Supplier<T> render, int warmups, int minRepeats, int maxRepeats,
                                       double budgetMillis) {
        T frame = null;
        for (int i = 0; i < warmups; i++) {
            frame = render.get();
        }
        double[] times = new double[maxRepeats];
        int n = 0;
        double spent = 0;
        while (n < maxRepeats && (n < minRepeats || spent < budgetMillis)) {
            long start = System.nanoTime();
            frame = render.get();
            times[n] = (System.nanoTime() - start) / 1e6;
            spent += times[n];
            n++;
        }
        double[] t = Arrays.copyOf(times, n);
        Arrays.sort(t);
        double median = n % 2 == 1 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
        return new Timed<>(frame, new FrameTiming(median, t[0], t[n - 1], n));
    }
}
