package volvis.bench;

import java.util.SplittableRandom;
import volvis.volume.BSplineSampler;
import volvis.volume.CatmullRomSampler;
import volvis.volume.Filter;
import volvis.volume.NearestSampler;
import volvis.volume.Sampler;
import volvis.volume.TrilinearSampler;
import volvis.volume.Volume;

/**
 * Nanoseconds per filter sample on one thread, measured the way JMH would: positions prepared in
 * advance along random rays (step 0.5 voxel, so neighbouring samples share cache lines as in a
 * renderer), warm-up runs, then the median of timed runs; every result feeds a sum that is
 * published to a volatile field so the JIT cannot drop the work. Each filter has its own loop so
 * its call site stays monomorphic.
 */
public final class SamplerThroughput {
    /** The bench's untimed and timed runs per filter (the report quotes them). */
    public static final int WARMUPS = 5;
    public static final int RUNS = 9;

    private static volatile double sink;

    private SamplerThroughput() {
    }

    /** The median ns per sample of {@code filter} over {@code volume}, from {@code runs} timed runs. */
    public static double nanosPerSample(Volume volume, Filter filter, int samples, int warmups, int runs) {
        double[] positions = rayPositions(volume, samples, 20240607L);
        Sampler sampler = Sampler.of(filter, volume);
        double[] times = new double[runs];
        for (int i = 0; i < warmups + runs; i++) {
            long start = System.nanoTime();
            double sum = run(sampler, positions);
            long elapsed = System.nanoTime() - start;
            sink += sum;
            if (i >= warmups) {
                times[i - warmups] = (double) elapsed / samples;
            }
        }
        java.util.Arrays.sort(times);
        return times[runs / 2];
    }

    private static double run(Sampler sampler, double[] p) {
        if (sampler instanceof NearestSampler s) {
            return loopNearest(s, p);
        } else if (sampler instanceof TrilinearSampler s) {
            return loopTrilinear(s, p);
        } else if (sampler instanceof CatmullRomSampler s) {
            return loopCatmullRom(s, p);
        }
        return loopBSpline((BSplineSampler) sampler, p);
    }

    private static double loopNearest(NearestSampler s, double[] p) {
        double sum = 0;
        for (int i = 0; i < p.length; i += 3) {
            sum += s.sample(p[i], p[i + 1], p[i + 2]);
        }
        return sum;
    }

    private static double loopTrilinear(TrilinearSampler s, double[] p) {
        double sum = 0;
        for (int i = 0; i < p.length; i += 3) {
            sum += s.sample(p[i], p[i + 1], p[i + 2]);
        }
        return sum;
    }

    private static double loopCatmullRom(CatmullRomSampler s, double[] p) {
        double sum = 0;
        for (int i = 0; i < p.length; i += 3) {
            sum += s.sample(p[i], p[i + 1], p[i + 2]);
        }
        return sum;
    }

    private static double loopBSpline(BSplineSampler s, double[] p) {
        double sum = 0;
        for (int i = 0; i < p.length; i += 3) {
            sum += s.sample(p[i], p[i + 1], p[i + 2]);
        }
        return sum;
    }

    /** Voxel coordinates along random straight rays through the grid, 0.5 voxel apart. */
    static double[] rayPositions(Volume v, int samples, long seed) {
        SplittableRandom random = new SplittableRandom(seed);
        double[] max = {v.dimX() - 1, v.dimY() - 1, v.dimZ() - 1};
        double[] out = new double[3 * samples];
        int n = 0;
        double[] p = new double[3];
        double[] d = new double[3];
        while (n < samples) {
            double len = 0;
            for (int a = 0; a < 3; a++) {
                p[a] = random.nextDouble() * max[a];
                d[a] = random.nextGaussian();
                len += d[a] * d[a];
            }
            len = Math.sqrt(len);
            boolean inside = true;
            while (inside && n < samples) {
                for (int a = 0; a < 3; a++) {
                    out[3 * n + a] = p[a];
                    p[a] += 0.5 * d[a] / len;
                    inside &= p[a] >= 0 && p[a] <= max[a];
                }
                n++;
            }
        }
        return out;
    }
}
