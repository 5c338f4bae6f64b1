package volvis.volume;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.zip.CRC32;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;

/**
 * One zlib or gzip stream (told apart by the gzip magic) that must fill a span of a file exactly: the
 * stream ends, its gzip CRC-32 and length trailer match what was inflated, and no byte follows it in
 * the span. The JDK's GZIPInputStream ignores bytes after the first member, so a file with garbage
 * (or a second volume) after its data would otherwise read without a word.
 */
final class DeflateSpan extends InputStream {
    private static final int FHCRC = 2;
    private static final int FEXTRA = 4;
    private static final int FNAME = 8;
    private static final int FCOMMENT = 16;

    private final Path file;
    private final FileChannel channel;
    private final long end;
    private final boolean gzip;
    private final Inflater inflater;
    private final CRC32 crc = new CRC32();
    private final byte[] input = new byte[1 << 16];
    private int inputLength;
    private long inflated;
    private boolean verified;

    /** Inflates bytes {@code channel.position()..end} of {@code file}; the caller closes the channel. */
    DeflateSpan(Path file, FileChannel channel, long end) throws IOException {
        this.file = file;
        this.channel = channel;
        this.end = end;
        int b0 = rawByte();
        int b1 = rawByte();
        this.gzip = b0 == 0x1F && b1 == 0x8B;
        this.inflater = new Inflater(gzip);
        if (gzip) {
            skipGzipHeader();
        } else {
            inflater.setInput(new byte[] {(byte) b0, (byte) b1});
        }
    }

    @Override
    public int read() throws IOException {
        byte[] one = new byte[1];
        return read(one, 0, 1) < 0 ? -1 : one[0] & 0xFF;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) {
            return 0;
        }
        try {
            while (!inflater.finished()) {
                if (inflater.needsInput()) {
                    refill();
                }
                int got = inflater.inflate(b, off, len);
                if (got > 0) {
                    if (gzip) {
                        crc.update(b, off, got);
                    }
                    inflated += got;
                    return got;
                }
                if (inflater.needsDictionary()) {
                    throw corrupt("it needs a preset dictionary");
                }
            }
        } catch (DataFormatException e) {
            throw corrupt(String.valueOf(e.getMessage()));
        }
        verifyEnd();
        return -1;
    }

    @Override
    public void close() {
        inflater.end();
    }

    private void refill() throws IOException {
        int n = readRaw(input, 0, input.length);
        if (n < 0) {
            throw corrupt("the data ends before the stream does");
        }
        inputLength = n;
        inflater.setInput(input, 0, n);
    }

    /** After the last block: the gzip trailer, then the end of the span. */
    private void verifyEnd() throws IOException {
        if (verified) {
            return;
        }
        verified = true;
        int left = inflater.getRemaining();
        int from = inputLength - left;
        if (gzip) {
            byte[] trailer = new byte[8];
            int have = Math.min(left, 8);
            System.arraycopy(input, from, trailer, 0, have);
            for (int i = have; i < 8; i++) {
                int c = rawByte();
                if (c < 0) {
                    throw corrupt("the gzip trailer is cut off (truncated)");
                }
                trailer[i] = (byte) c;
            }
            left -= have;
            long storedCrc = littleEndian(trailer, 0);
            long storedSize = littleEndian(trailer, 4);
            if (storedCrc != crc.getValue() || storedSize != (inflated & 0xFFFFFFFFL)) {
                throw corrupt("its CRC-32 or length does not match the inflated data");
            }
        }
        long after = left + Math.max(0, end - channel.position());
        if (after > 0) {
            throw new VolumeFormatException(file, HeaderFields.bytes(after) + " after the end of the compressed stream"
                    + " (trailing data: a second stream, or a wrong size in the header?)");
        }
    }

    private void skipGzipHeader() throws IOException {
        int method = rawByte();
        int flags = rawByte();
        if (method != 8) {
            throw corrupt("gzip compression method " + method + ", expected 8 (deflate)");
        }
        for (int i = 0; i < 6; i++) { // mtime, extra flags, OS
            requireRawByte();
        }
        if ((flags & FEXTRA) != 0) {
            int length = requireRawByte() | requireRawByte() << 8;
            for (int i = 0; i < length; i++) {
                requireRawByte();
            }
        }
        for (int flag : new int[] {FNAME, FCOMMENT}) {
            if ((flags & flag) != 0) {
                while (requireRawByte() != 0) {
                    // a zero-terminated name or comment
                }
            }
        }
        if ((flags & FHCRC) != 0) {
            requireRawByte();
            requireRawByte();
        }
    }

    private int requireRawByte() throws IOException {
        int c = rawByte();
        if (c < 0) {
            throw corrupt("the gzip header is cut off (truncated)");
        }
        return c;
    }

    /** One byte of the span, or -1 at its end. */
    private int rawByte() throws IOException {
        byte[] one = new byte[1];
        return readRaw(one, 0, 1) < 0 ? -1 : one[0] & 0xFF;
    }

    private int readRaw(byte[] b, int off, int len) throws IOException {
        long left = end - channel.position();
        if (left <= 0) {
            return -1;
        }
        ByteBuffer buffer = ByteBuffer.wrap(b, off, (int) Math.min(len, left));
        int n = 0;
        while (buffer.hasRemaining()) {
            int got = channel.read(buffer);
            if (got < 0) {
                break;
            }
            n += got;
        }
        return n == 0 ? -1 : n;
    }

    private static long littleEndian(byte[] b, int at) {
        return (b[at] & 0xFFL) | (b[at + 1] & 0xFFL) << 8 | (b[at + 2] & 0xFFL) << 16 | (b[at + 3] & 0xFFL) << 24;
    }

    private VolumeFormatException corrupt(String problem) {
        return new VolumeFormatException(file, "compressed data is corrupt or truncated (" + (gzip ? "gzip" : "zlib")
                + "): " + problem);
    }
}
