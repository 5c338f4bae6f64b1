package volvis.volume;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Where a volume's sample bytes lie: a span of a file, or a zlib/gzip stream in a file. The bytes are
 * streamed in element-aligned chunks, so no second copy of the whole payload is ever held; a stream can
 * be walked more than once (two-pass rescaling). Readers check the span against the file size before.
 */
final class VoxelPayload {
    /** Deflate expands at most about 1032:1; a claim beyond that cannot be true and is refused before allocating. */
    static final long MAX_DEFLATE_RATIO = 1032;
    private static final int CHUNK_BYTES = 1 << 20;

    @FunctionalInterface
    interface ChunkConsumer {
        void accept(ByteBuffer chunk) throws IOException;
    }

    private final Path file;
    private final long offset;
    private final long compressedEnd;
    private final long skipAfterInflate;
    private final long length;
    private final ByteOrder order;
    private final boolean compressed;

    private VoxelPayload(Path file, long offset, long compressedEnd, long skipAfterInflate, long length, ByteOrder order,
                         boolean compressed) {
        this.file = file;
        this.offset = offset;
        this.compressedEnd = compressedEnd;
        this.skipAfterInflate = skipAfterInflate;
        this.length = length;
        this.order = order;
        this.compressed = compressed;
    }

    /** {@code length} bytes stored as they are at {@code offset}. */
    static VoxelPayload stored(Path file, long offset, long length, ByteOrder order) throws IOException {
        checkSpan(file, offset, length);
        return new VoxelPayload(file, offset, offset + length, 0, length, order, false);
    }

    /**
     * The last guard before a reader allocates: the span must lie inside the file, whatever arithmetic the
     * reader did on header fields to find it.
     */
    private static void checkSpan(Path file, long offset, long length) throws IOException {
        long size = Files.size(file);
        if (offset < 0 || length < 0 || offset > size || length > size - offset) {
            throw new VolumeFormatException(file, "the header puts the data at bytes " + offset + " to " + offset
                    + " + " + length + ", outside the file's " + size + " bytes");
        }
    }

    /**
     * A zlib or gzip stream (told apart by its magic) in bytes {@code offset..end} of the file; after
     * inflating, {@code skip} bytes are dropped and then exactly {@code length} bytes must follow.
     */
    static VoxelPayload deflated(Path file, long offset, long end, long skip, long length, ByteOrder order,
                                 String what) throws IOException {
        if (offset >= 0 && end >= offset) {
            checkSpan(file, offset, end - offset);
        }
        long compressedBytes = end - offset;
        if (compressedBytes <= 0) {
            throw new VolumeFormatException(file, "no compressed data after the header (" + what + ")");
        }
        long needed = Math.addExact(skip, length);
        if (needed / MAX_DEFLATE_RATIO > compressedBytes + 64) {
            throw new VolumeFormatException(file, what + " need " + needed + " bytes, but " + compressedBytes
                    + " compressed bytes cannot inflate to that much (deflate expands at most " + MAX_DEFLATE_RATIO + ":1)");
        }
        return new VoxelPayload(file, offset, end, skip, length, order, true);
    }

    Path file() {
        return file;
    }

    long length() {
        return length;
    }

    /** Streams the payload in chunks of at most 1 MiB (a multiple of 8 bytes: whole elements), in its byte order. */
    void forEachChunk(ChunkConsumer consumer) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ).position(offset);
             InputStream in = compressed ? new DeflateSpan(file, ch, compressedEnd) : Channels.newInputStream(ch)) {
            if (compressed) {
                skipFully(in, skipAfterInflate);
            }
            byte[] buf = new byte[(int) Math.min(CHUNK_BYTES, Math.max(length, 1))];
            ByteBuffer bb = ByteBuffer.wrap(buf).order(order);
            long done = 0;
            while (done < length) {
                int want = (int) Math.min(buf.length, length - done);
                int got = in.readNBytes(buf, 0, want);
                if (got < want) {
                    throw truncated(done + got);
                }
                bb.clear().limit(want);
                consumer.accept(bb);
                done += want;
            }
            if (compressed && in.read() != -1) {
                throw new VolumeFormatException(file, "compressed data inflates to more than the "
                        + (skipAfterInflate + length) + " bytes the header describes (trailing data)");
            }
        }
    }

    private void skipFully(InputStream in, long n) throws IOException {
        long left = n;
        byte[] scratch = new byte[8192];
        while (left > 0) {
            int got = in.read(scratch, 0, (int) Math.min(scratch.length, left));
            if (got < 0) {
                throw new VolumeFormatException(file, "inflated data ends after " + (n - left) + " of the " + n
                        + " bytes to skip (byte skip)");
            }
            left -= got;
        }
    }

    private VolumeFormatException truncated(long got) {
        return new VolumeFormatException(file, "truncated: " + (compressed ? "inflated data" : "data") + " ends after "
                + got + " of " + length + " bytes");
    }
}
