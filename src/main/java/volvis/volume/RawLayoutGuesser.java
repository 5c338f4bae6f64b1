package volvis.volume;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.MappedByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Ranks the layouts a headerless file's size allows ({@link RawLayoutCandidates}) by how smooth the data is
 * under each. Read the right way, a voxel looks like its neighbours along the row, in the next row and in the
 * next slice; a wrong width shears the rows apart, a wrong slice size the slices, and reading 16-bit data as
 * bytes (or with the wrong byte order) puts a high and a low byte side by side within every row. So each
 * layout's roughness is the mean |difference| of neighbours along x, y and z, over the mean |difference| of
 * voxels taken at random from the same reading (the scale of its values). Dims that a short leading header states
 * (and that explain the size) come first whatever their score. Sampled: a bounded number of voxels
 * spread over the file, so a large file costs no more than a small one; all layouts are scored coarsely,
 * then the best few again with more samples, then the best of those with many more.
 */
public final class RawLayoutGuesser {
    /** Passes over the candidates: how many stay in (the best so far), and how many voxels each is sampled at. */
    private static final int[] KEPT = {Integer.MAX_VALUE, 128, 16};
    private static final int[] SAMPLES = {384, 8192, 65536};
    private static final int BASELINE_PAIRS = 16384;
    /** A header must explain the data clearly better than reading from byte 0 (a guess with one is rarer). */
    static final double HEADER_PRIOR = 1.10;
    private static final double GOLDEN = 0.6180339887498949;
    private static final double SILVER = 0.4142135623730951;

    private final Bytes bytes;
    private final Map<String, Double> baselines = new HashMap<>();
    private final Map<String, long[]> samplePoints = new HashMap<>();

    private RawLayoutGuesser(Bytes bytes) {
        this.bytes = bytes;
    }

    /** Every layout the file's size allows, the most plausible first. */
    static List<RankedLayout> rank(Path file) throws IOException {
        long size = Files.size(file);
        List<RawLayout> candidates = RawLayoutCandidates.of(size, HeaderFields.readPrefix(file, 12));
        if (candidates.isEmpty()) {
            return List.of();
        }
        List<RankedLayout> ranked;
        try (FileChannel channel = FileChannel.open(file, StandardOpenOption.READ)) {
            ranked = new RawLayoutGuesser(new Bytes(channel, size)).rank(candidates);
        }
        // dims that the file's first bytes state and that explain its size exactly are its own header: no chance match
        List<RawLayout> stated = RawLayoutCandidates.stated(size, HeaderFields.readPrefix(file, 12));
        List<RankedLayout> out = new ArrayList<>(ranked.size());
        ranked.stream().filter(r -> stated.contains(r.layout())).forEach(out::add);
        ranked.stream().filter(r -> !stated.contains(r.layout())).forEach(out::add);
        return List.copyOf(out);
    }

    /** Each pass re-scores the best of the previous one with more samples; the others keep their last score. */
    private List<RankedLayout> rank(List<RawLayout> candidates) {
        List<RankedLayout> ranked = new ArrayList<>(candidates.size());
        for (RawLayout l : candidates) {
            ranked.add(new RankedLayout(l, 0));
        }
        for (int pass = 0; pass < KEPT.length; pass++) {
            int kept = Math.min(KEPT[pass], ranked.size());
            List<RankedLayout> best = new ArrayList<>(kept);
            for (RankedLayout r : ranked.subList(0, kept)) {
                best.add(new RankedLayout(r.layout(), roughness(r.layout(), SAMPLES[pass])));
            }
            best.sort(ORDER);
            best.addAll(ranked.subList(kept, ranked.size()));
            ranked = best;
        }
        return List.copyOf(ranked);
    }

    /** Roughness first; on a tie (flat data) no header, then the more cube-like, then bytes before 16 bits. */
    private static final Comparator<RankedLayout> ORDER = Comparator.comparingDouble(RankedLayout::roughness)
            .thenComparingLong(r -> r.layout().headerBytes())
            .thenComparingDouble(r -> aspect(r.layout().dims()))
            .thenComparing(r -> r.layout().type())
            .thenComparing(r -> r.layout().byteOrder() == ByteOrder.BIG_ENDIAN);

    private static double aspect(int[] d) {
        return (double) Math.max(d[0], Math.max(d[1], d[2])) / Math.min(d[0], Math.min(d[1], d[2]));
    }

    /**
     * The mean |difference| to the next voxel along x, along y and along z (each mean over the sampled voxels
     * that have that neighbour), summed, over the reading's random-pair difference. Every layout of one reading
     * is sampled at the same voxels, so their scores differ by the layout, not by where they were sampled.
     */
    double roughness(RawLayout l, int samples) {
        int[] d = l.dims();
        long bpv = l.type().bytesPerVoxel();
        long row = d[0] * bpv;
        long slice = row * d[1];
        long lastWithNextSlice = (long) d[0] * d[1] * (d[2] - 1);
        double[] sum = new double[3];
        long[] count = new long[3];
        for (long index : samplePoints(l, samples)) {
            if (index >= lastWithNextSlice) {
                break; // sorted: the rest lie in the last slice
            }
            long at = l.headerBytes() + index * bpv;
            int here = value(l, at);
            if (index % d[0] != d[0] - 1) {
                sum[0] += Math.abs(value(l, at + bpv) - here);
                count[0]++;
            }
            if ((index / d[0]) % d[1] != d[1] - 1) {
                sum[1] += Math.abs(value(l, at + row) - here);
                count[1]++;
            }
            sum[2] += Math.abs(value(l, at + slice) - here);
            count[2]++;
        }
        double mean = 0;
        for (int axis = 0; axis < 3; axis++) {
            mean += count[axis] == 0 ? 0 : sum[axis] / count[axis];
        }
        double roughness = mean / 3 / baseline(l);
        return l.headerBytes() > 0 ? roughness * HEADER_PRIOR : roughness;
    }

    /** Voxel indices spread evenly over the reading's payload, sorted so the file is read front to back. */
    private long[] samplePoints(RawLayout l, int samples) {
        long voxels = l.payloadBytes() / l.type().bytesPerVoxel();
        String key = voxels + " " + l.headerBytes() + " " + samples;
        return samplePoints.computeIfAbsent(key, k -> {
            int n = (int) Math.min(samples, voxels);
            long[] points = new long[n];
            for (int s = 0; s < n; s++) {
                points[s] = n == voxels ? s : (long) (fraction((s + 0.5) * GOLDEN) * voxels);
            }
            java.util.Arrays.sort(points);
            return points;
        });
    }

    /** Mean |difference| of voxel pairs spread over the whole payload of this reading (type, order, header). */
    private double baseline(RawLayout l) {
        String key = l.type() + " " + l.byteOrder() + " " + l.headerBytes();
        Double cached = baselines.get(key);
        if (cached != null) {
            return cached;
        }
        long bpv = l.type().bytesPerVoxel();
        long voxels = l.payloadBytes() / bpv;
        double sum = 0;
        for (int p = 0; p < BASELINE_PAIRS; p++) {
            long a = (long) (fraction((p + 0.5) * GOLDEN) * voxels);
            long b = (long) (fraction((p + 0.5) * SILVER + 0.5) * voxels);
            sum += Math.abs(value(l, l.headerBytes() + a * bpv) - value(l, l.headerBytes() + b * bpv));
        }
        // flat data: every layout is equally smooth, so all get 0 and the tie-break decides
        double baseline = Math.max(sum / BASELINE_PAIRS, 1e-9);
        baselines.put(key, baseline);
        return baseline;
    }

    private int value(RawLayout l, long at) {
        if (l.type() == VoxelType.UINT8) {
            return bytes.get(at);
        }
        int first = bytes.get(at);
        int second = bytes.get(at + 1);
        return l.byteOrder() == ByteOrder.LITTLE_ENDIAN ? first | second << 8 : first << 8 | second;
    }

    private static double fraction(double x) {
        return x - Math.floor(x);
    }

    /** The file's bytes, mapped in windows of 1 GiB so files beyond 2 GiB are read too. */
    private static final class Bytes {
        private static final int WINDOW_BITS = 30;
        private final MappedByteBuffer[] windows;

        Bytes(FileChannel channel, long size) throws IOException {
            windows = new MappedByteBuffer[(int) ((size + (1L << WINDOW_BITS) - 1) >>> WINDOW_BITS)];
            for (int w = 0; w < windows.length; w++) {
                long start = (long) w << WINDOW_BITS;
                windows[w] = channel.map(FileChannel.MapMode.READ_ONLY, start, Math.min(size - start, 1L << WINDOW_BITS));
            }
        }

        int get(long at) {
            return windows[(int) (at >>> WINDOW_BITS)].get((int) (at & ((1L << WINDOW_BITS) - 1))) & 0xFF;
        }
    }
}
