package volvis.gui;

import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import volvis.volume.RawLayout;
import volvis.volume.VoxelType;

/**
 * Layouts for headerless files: read from a name like {@code head_128x128x112_uint16.raw}, or guessed
 * from the file size alone (near-cubic dims that fill the file exactly) for the dialog's first choice.
 */
public final class RawLayoutGuess {
    private static final Pattern DIMS = Pattern.compile("(\\d+)x(\\d+)x(\\d+)");

    private RawLayoutGuess() {
    }

    /** The layout a file name states (dims, and the type where named; uint8 else), if it states dims. */
    public static Optional<RawLayout> fromName(String fileName) {
        Matcher m = DIMS.matcher(fileName);
        if (!m.find()) {
            return Optional.empty();
        }
        try {
            int[] dims = {Integer.parseInt(m.group(1)), Integer.parseInt(m.group(2)), Integer.parseInt(m.group(3))};
            String lower = fileName.toLowerCase();
            VoxelType type = lower.contains("uint16") || lower.contains("16bit") || lower.contains("short")
                    ? VoxelType.UINT16 : VoxelType.UINT8;
            return Optional.of(new RawLayout(dims, type, ByteOrder.LITTLE_ENDIAN, 0));
        } catch (IllegalArgumentException e) {
            return Optional.empty();
        }
    }

    /** Layouts that fill {@code fileSize} bytes exactly, the most cube-like first (at most 8). */
    public static List<RawLayout> fromSize(long fileSize) {
        List<RawLayout> out = new ArrayList<>();
        for (VoxelType type : VoxelType.values()) {
            if (fileSize % type.bytesPerVoxel() != 0) {
                continue;
            }
            long n = fileSize / type.bytesPerVoxel();
            RawLayout best = mostCubic(n, type);
            if (best != null) {
                out.add(best);
            }
        }
        out.sort((a, b) -> Double.compare(flatness(a.dims()), flatness(b.dims())));
        return out;
    }

    private static RawLayout mostCubic(long n, VoxelType type) {
        int[] best = null;
        double bestScore = Double.MAX_VALUE;
        for (long x = 2; x * x * x <= n * 64 && x <= 4096; x++) {
            if (n % x != 0) {
                continue;
            }
            long rest = n / x;
            for (long y = 2; y <= 4096 && y <= rest; y++) {
                if (rest % y != 0) {
                    continue;
                }
                long z = rest / y;
                if (z < 2 || z > 4096) {
                    continue;
                }
                int[] d = {(int) x, (int) y, (int) z};
                double score = flatness(d);
                if (score < bestScore) {
                    bestScore = score;
                    best = d;
                }
            }
        }
        return best == null ? null : new RawLayout(best, type, ByteOrder.LITTLE_ENDIAN, 0);
    }

    /** 0 for a cube, larger the flatter; square slices (x = y) are preferred. */
    private static double flatness(int[] d) {
        double mean = Math.cbrt((double) d[0] * d[1] * d[2]);
        double s = 0;
        for (int v : d) {
            s += Math.abs(Math.log(v / mean));
        }
        return s + (d[0] == d[1] ? 0 : 0.5);
    }
}
