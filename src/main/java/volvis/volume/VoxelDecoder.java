package volvis.volume;

import java.io.IOException;
import java.nio.ByteBuffer;

/**
 * Turns a payload of any {@link ElementType} into a {@link Volume}. 8- and 16-bit unsigned samples are
 * kept as they are. Other types are mapped onto 8 bits (8-bit sources) or 16 bits, in this order of
 * preference: unchanged when all values are integers that fit; shifted by the minimum when the integer
 * range fits; otherwise scaled linearly so that min → 0 and max → the type's maximum. The mapping is
 * recorded ({@link Volume#withMapping}) so that {@code original = stored * scale + offset}. NaN and
 * infinite samples are left out of the range and stored as 0.
 */
final class VoxelDecoder {
    private VoxelDecoder() {
    }

    static Volume decode(String name, int[] dims, double[] spacing, ElementType type, VoxelPayload payload)
            throws IOException {
        int n = Volume.voxelCount(dims);
        if (payload.length() != (long) n * type.bytes()) {
            throw new IllegalArgumentException("payload of " + payload.length() + " bytes does not match " + n + " voxels");
        }
        MemoryCheck.requireHeap(payload.file(), (long) n * type.target().bytesPerVoxel(), "its " + n + " voxels");
        int[] pos = {0};
        if (type == ElementType.UINT8) {
            byte[] out = new byte[n];
            payload.forEachChunk(bb -> {
                int count = bb.remaining();
                bb.get(out, pos[0], count);
                pos[0] += count;
            });
            return Volume.ofBytes(name, dims, spacing, out);
        }
        if (type == ElementType.UINT16) {
            short[] out = new short[n];
            payload.forEachChunk(bb -> {
                int count = bb.remaining() / 2;
                bb.asShortBuffer().get(out, pos[0], count);
                pos[0] += count;
            });
            return Volume.ofShorts(name, dims, spacing, out);
        }
        return convert(name, dims, spacing, type, payload, n);
    }

    private static Volume convert(String name, int[] dims, double[] spacing, ElementType type, VoxelPayload payload,
                                  int n) throws IOException {
        double[] scratch = new double[(1 << 20) / type.bytes()];
        double[] range = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
        boolean[] integral = {true};
        payload.forEachChunk(bb -> {
            int count = decode(type, bb, scratch);
            for (int i = 0; i < count; i++) {
                double v = scratch[i];
                if (Double.isFinite(v)) {
                    range[0] = Math.min(range[0], v);
                    range[1] = Math.max(range[1], v);
                    integral[0] &= v == Math.rint(v);
                }
            }
        });
        VoxelType target = type.target();
        double span = range[1] - range[0];
        if (range[0] <= range[1] && (!Double.isFinite(span) || (span > 0 && span / target.maxValue() < Double.MIN_NORMAL))) {
            throw new VolumeFormatException(payload.file(), "its " + type.label() + " values span " + UserText.number(range[0])
                    + " .. " + UserText.number(range[1]) + ", a range too " + (Double.isFinite(span) ? "narrow" : "wide") + " to map onto "
                    + target.key() + " (original = stored * scale + offset)");
        }
        ValueMapping mapping = chooseMapping(range[0], range[1], integral[0], target.maxValue());
        double inverseScale = 1 / mapping.scale();
        double offset = mapping.offset();
        int max = target.maxValue();
        byte[] bytes = target == VoxelType.UINT8 ? new byte[n] : null;
        short[] shorts = target == VoxelType.UINT16 ? new short[n] : null;
        int[] pos = {0};
        payload.forEachChunk(bb -> {
            int count = decode(type, bb, scratch);
            int p = pos[0];
            for (int i = 0; i < count; i++) {
                double v = scratch[i];
                int s = Double.isFinite(v) ? (int) Math.round((v - offset) * inverseScale) : 0;
                s = s < 0 ? 0 : Math.min(s, max);
                if (bytes != null) {
                    bytes[p + i] = (byte) s;
                } else {
                    shorts[p + i] = (short) s;
                }
            }
            pos[0] = p + count;
        });
        Volume v = bytes != null ? Volume.ofBytes(name, dims, spacing, bytes) : Volume.ofShorts(name, dims, spacing, shorts);
        return v.withMapping(mapping);
    }

    /** The mapping for values in [min, max] (min > max: no finite value at all). */
    static ValueMapping chooseMapping(double min, double max, boolean integral, int targetMax) {
        if (min > max) {
            return ValueMapping.IDENTITY;
        }
        if (integral && min >= 0 && max <= targetMax) {
            return ValueMapping.IDENTITY;
        }
        if ((integral && max - min <= targetMax) || max == min) {
            return new ValueMapping(1, min);
        }
        return new ValueMapping((max - min) / targetMax, min);
    }

    private static int decode(ElementType type, ByteBuffer bb, double[] out) {
        int count = bb.remaining() / type.bytes();
        type.decode(bb, out, count);
        return count;
    }
}
