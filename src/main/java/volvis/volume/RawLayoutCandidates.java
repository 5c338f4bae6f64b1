package volvis.volume;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Every layout a headerless file's size allows: for each plausible header size and each reading (uint8,
 * uint16 little- and big-endian), every X·Y·Z that fills the rest exactly, each side at least 2 and at most
 * 65535, the slice no more than {@link #MAX_SLICE_ASPECT} times wider than high (or the reverse) and the
 * stack at most {@link #MAX_STACK_ASPECT} times the slice's longer side. Dims that a short leading header
 * states (three uint16 as in TU Wien .dat, or three int32) are added whatever their aspect.
 */
final class RawLayoutCandidates {
    static final int MAX_SLICE_ASPECT = 16;
    static final int MAX_STACK_ASPECT = 16;
    static final int MAX_SIDE = 65535;
    /** Header sizes of common formats and writers (NIfTI-1 348/352, powers of two up to 4 KiB). */
    static final long[] COMMON_HEADERS = {0, 8, 16, 32, 64, 128, 256, 348, 352, 512, 1024, 2048, 4096};
    private static final long LONGEST_LEFTOVER_HEADER = 4096;

    private record Reading(VoxelType type, ByteOrder order) {
    }

    private static final List<Reading> READINGS = List.of(new Reading(VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN),
            new Reading(VoxelType.UINT16, ByteOrder.LITTLE_ENDIAN), new Reading(VoxelType.UINT16, ByteOrder.BIG_ENDIAN));

    private RawLayoutCandidates() {
    }

    /** The candidates for a file of {@code size} bytes that starts with {@code head} (its first 12 bytes or fewer). */
    static List<RawLayout> of(long size, byte[] head) {
        Set<RawLayout> out = new LinkedHashSet<>(stated(size, head));
        for (long header : headers(size)) {
            for (Reading r : READINGS) {
                long payload = size - header;
                if (payload > 0 && payload % r.type().bytesPerVoxel() == 0) {
                    enumerate(out, payload / r.type().bytesPerVoxel(), r, header, size);
                }
            }
        }
        return new ArrayList<>(out);
    }

    /**
     * The candidates whose dims the file's first bytes state ({@link #of} includes them), read in the byte
     * order the dims were read in.
     */
    static List<RawLayout> stated(long size, byte[] head) {
        Set<RawLayout> out = new LinkedHashSet<>();
        for (Reading r : READINGS) {
            if (r.order() != ByteOrder.LITTLE_ENDIAN) {
                continue;
            }
            for (long[] stated : statedDims(head)) {
                add(out, stated[0], stated[1], stated[2], r, stated[3], size);
            }
        }
        return new ArrayList<>(out);
    }

    /** 0, the common sizes, and what is left over before the largest cube of each type (at most 4 KiB). */
    private static Set<Long> headers(long size) {
        Set<Long> headers = new LinkedHashSet<>();
        for (long h : COMMON_HEADERS) {
            if (h < size) {
                headers.add(h);
            }
        }
        for (VoxelType t : VoxelType.values()) {
            long c = (long) Math.floor(Math.cbrt((double) size / t.bytesPerVoxel()));
            while (c > 0 && c * c * c * t.bytesPerVoxel() > size) {
                c--; // cbrt rounded up
            }
            long leftover = size - c * c * c * t.bytesPerVoxel();
            if (c >= 2 && leftover > 0 && leftover <= LONGEST_LEFTOVER_HEADER) {
                headers.add(leftover);
            }
        }
        return headers;
    }

    /** Dims a leading header may state: {x, y, z, header bytes}, as three uint16 (6 bytes) or three int32 (12). */
    private static List<long[]> statedDims(byte[] head) {
        List<long[]> out = new ArrayList<>();
        if (head.length >= 6) {
            int[] d = DatReader.headerDims(head);
            out.add(new long[] {d[0], d[1], d[2], 6});
        }
        if (head.length >= 12) {
            ByteBuffer b = ByteBuffer.wrap(head).order(ByteOrder.LITTLE_ENDIAN);
            out.add(new long[] {b.getInt(0), b.getInt(4), b.getInt(8), 12});
        }
        return out;
    }

    /** Every X·Y·Z = voxels within the aspect bounds. */
    private static void enumerate(Set<RawLayout> out, long voxels, Reading r, long header, long size) {
        List<Long> divisors = divisors(voxels);
        for (long x : divisors) {
            if (x < 2 || x > MAX_SIDE) {
                continue;
            }
            long slab = voxels / x;
            for (long y : divisors) {
                if (y < 2 || y > MAX_SIDE || slab % y != 0 || x > y * MAX_SLICE_ASPECT || y > x * MAX_SLICE_ASPECT) {
                    continue;
                }
                long z = slab / y;
                if (z <= (long) MAX_STACK_ASPECT * Math.max(x, y)) {
                    add(out, x, y, z, r, header, size);
                }
            }
        }
    }

    /** The divisors of n in increasing order (trial division: n is at most a few times 2^31). */
    static List<Long> divisors(long n) {
        List<Long> small = new ArrayList<>();
        List<Long> large = new ArrayList<>();
        for (long d = 1; d * d <= n; d++) {
            if (n % d == 0) {
                small.add(d);
                if (d != n / d) {
                    large.add(0, n / d);
                }
            }
        }
        small.addAll(large);
        return small;
    }

    private static void add(Set<RawLayout> out, long x, long y, long z, Reading r, long header, long size) {
        for (long side : new long[] {x, y, z}) {
            if (side < 2 || side > MAX_SIDE) {
                return;
            }
        }
        if (header + x * y * z * r.type().bytesPerVoxel() != size) {
            return;
        }
        try {
            out.add(new RawLayout(new int[] {(int) x, (int) y, (int) z}, r.type(), r.order(), header));
        } catch (IllegalArgumentException tooLarge) {
            // more voxels than the largest volume: not a candidate
        }
    }
}
