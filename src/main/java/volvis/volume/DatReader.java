package volvis.volume;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * TU Wien {@code .dat} volumes: three little-endian uint16 dimensions (X, Y, Z), then X·Y·Z
 * little-endian uint16 voxels (12-bit data in practice). The file must be exactly that long.
 */
final class DatReader {
    static final int HEADER_BYTES = 6;

    private DatReader() {
    }

    static Volume read(Path file) throws IOException {
        long size = Files.size(file);
        byte[] head = HeaderFields.readPrefix(file, HEADER_BYTES);
        if (head.length < HEADER_BYTES) {
            throw new VolumeFormatException(file, "too short for a .dat volume: " + head.length
                    + " bytes, expected a 6-byte header (three uint16 dims) and voxels");
        }
        int[] dims = headerDims(head);
        String[] axes = {"X", "Y", "Z"};
        for (int a = 0; a < 3; a++) {
            if (dims[a] == 0) {
                throw new VolumeFormatException(file, "header dim " + axes[a] + " is 0 (dims "
                        + HeaderFields.dimsText(dims) + "); expected three positive uint16 dims");
            }
        }
        long payload = 2 * HeaderFields.voxelCount(file, dims);
        long expected = HEADER_BYTES + payload;
        if (size != expected) {
            throw new VolumeFormatException(file, (size < expected ? "truncated" : "size mismatch") + ": header dims "
                    + HeaderFields.dimsText(dims) + " need " + expected + " bytes (6 + 2 per voxel), the file holds " + size
                    + (size > expected ? " (" + HeaderFields.bytes(size - expected) + " of trailing data)" : ""));
        }
        VoxelPayload data = VoxelPayload.stored(file, HEADER_BYTES, payload, ByteOrder.LITTLE_ENDIAN);
        return VoxelDecoder.decode(file.getFileName().toString(), dims, new double[] {1, 1, 1}, ElementType.UINT16, data);
    }

    /** The three dims of a header, as unsigned values. */
    static int[] headerDims(byte[] head) {
        ByteBuffer b = ByteBuffer.wrap(head).order(ByteOrder.LITTLE_ENDIAN);
        return new int[] {b.getShort(0) & 0xFFFF, b.getShort(2) & 0xFFFF, b.getShort(4) & 0xFFFF};
    }

    /** Whether the file's first six bytes give dims that explain its size exactly. */
    static boolean looksLikeDat(byte[] head, long size) {
        if (head.length < HEADER_BYTES) {
            return false;
        }
        int[] d = headerDims(head);
        return d[0] > 0 && d[1] > 0 && d[2] > 0 && HEADER_BYTES + 2L * d[0] * d[1] * d[2] == size;
    }
}
