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
 * One zlib stream, or one gzip file of one or more members (told apart by the gzip magic), that must
 * fill a span of a file exactly: each stream ends, every gzip member's CRC-32 and length trailer match
 * what it inflated, and nothing else follows. The JDK's GZIPInputStream stops without a word at bytes
 * after a member that do not start another one, so garbage (or the start of another file) after the
 * data would otherwise read as if it were not there.
 */
final class DeflateSpan extends InputStream {
    private static final int FHCRC = 2;
    private static final int FEXTRA = 4;
    private static final int FNAME = 8;
    private static final int FCOMMENT = 16;
    private static final int RESERVED_FLAGS = 0xE0;
    /** The longest file name or comment a gzip header may carry here (they are a few dozen bytes). */
    private static final int MAX_HEADER_TEXT = 1 << 16;

    private final Path file;
    private final FileChannel channel;
    private final long end;
    private final boolean gzip;
    private final Inflater inflater;
    private final CRC32 crc = new CRC32();
    private final byte[] input = new byte[1 << 16];
    /** input[position..length) is read from the span but not yet used by the header parser or the inflater. */
    private int position;
    private int length;
    private long memberBytes;
    private boolean ended;

    /** Inflates bytes {@code channel.position()..end} of {@code file}; the caller closes the channel. */
    DeflateSpan(Path file, FileChannel channel, long end) throws IOException {
        this.file = file;
        this.channel = channel;
        this.end = end;
        this.gzip = available(2) && (input[position] & 0xFF) == 0x1F && (input[position + 1] & 0xFF) == 0x8B;
        this.inflater = new Inflater(gzip);
        if (gzip) {
            skipGzipHeader();
        }
        feedInflater();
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
            while (!ended) {
                if (inflater.finished()) {
                    endOfStream();
                    continue;
                }
                if (inflater.needsInput()) {
                    if (!available(1)) {
                        throw corrupt("the data ends before the stream does");
                    }
                    feedInflater();
                }
                int got = inflater.inflate(b, off, len);
                if (got > 0) {
                    if (gzip) {
                        crc.update(b, off, got);
                    }
                    memberBytes += got;
                    return got;
                }
                if (inflater.needsDictionary()) {
                    throw corrupt("it needs a preset dictionary");
                }
            }
        } catch (DataFormatException e) {
            throw corrupt(String.valueOf(e.getMessage()));
        }
        return -1;
    }

    @Override
    public void close() {
        inflater.end();
    }

    /** A stream ended: its gzip trailer, then another gzip member or the end of the span. */
    private void endOfStream() throws IOException {
        position = length - inflater.getRemaining(); // the bytes the inflater did not use are the trailer and beyond
        if (gzip) {
            if (!available(8)) {
                throw corrupt("the gzip trailer is cut off");
            }
            long storedCrc = littleEndian(position);
            long storedSize = littleEndian(position + 4);
            position += 8;
            if (storedCrc != crc.getValue() || storedSize != (memberBytes & 0xFFFFFFFFL)) {
                throw corrupt("its CRC-32 or length does not match the inflated data");
            }
            if (available(2) && (input[position] & 0xFF) == 0x1F && (input[position + 1] & 0xFF) == 0x8B) {
                crc.reset();
                memberBytes = 0;
                inflater.reset();
                skipGzipHeader();
                feedInflater();
                return;
            }
        }
        long after = (length - position) + Math.max(0, end - channel.position());
        if (after > 0) {
            throw new VolumeFormatException(file, HeaderFields.bytes(after) + " after the end of the compressed data"
                    + " (trailing data, or a wrong size in the header?)");
        }
        ended = true;
    }

    private void skipGzipHeader() throws IOException {
        skip(2); // the magic
        int method = nextByte("header");
        int flags = nextByte("header");
        if (method != 8) {
            throw corrupt("gzip compression method " + method + ", expected 8 (deflate)");
        }
        if ((flags & RESERVED_FLAGS) != 0) {
            throw corrupt(String.format("reserved gzip header flags 0x%02X are set", flags & RESERVED_FLAGS));
        }
        skip(6); // mtime, extra flags, OS
        if ((flags & FEXTRA) != 0) {
            int extra = nextByte("header") | nextByte("header") << 8;
            skip(extra);
        }
        for (int flag : new int[] {FNAME, FCOMMENT}) {
            if ((flags & flag) != 0) {
                int n = 0;
                while (nextByte("header") != 0) {
                    if (++n > MAX_HEADER_TEXT) {
                        throw corrupt("the gzip header's " + (flag == FNAME ? "file name" : "comment") + " is longer than "
                                + MAX_HEADER_TEXT + " bytes");
                    }
                }
            }
        }
        if ((flags & FHCRC) != 0) {
            skip(2);
        }
    }

    private void skip(int n) throws IOException {
        for (int i = 0; i < n; i++) {
            nextByte("header");
        }
    }

    private int nextByte(String part) throws IOException {
        if (!available(1)) {
            throw corrupt("the gzip " + part + " is cut off");
        }
        return input[position++] & 0xFF;
    }

    /** Hands every buffered byte to the inflater. */
    private void feedInflater() {
        inflater.setInput(input, position, length - position);
        position = length;
    }

    /**
     * Whether at least {@code n} (≤ 8) bytes are buffered, reading more of the span when fewer are: the
     * unused bytes move to the front of the buffer first.
     */
    private boolean available(int n) throws IOException {
        if (length - position >= n) {
            return true;
        }
        System.arraycopy(input, position, input, 0, length - position);
        length -= position;
        position = 0;
        while (length < n) {
            long left = end - channel.position();
            if (left <= 0) {
                return false;
            }
            ByteBuffer buffer = ByteBuffer.wrap(input, length, (int) Math.min(input.length - length, left));
            int got = channel.read(buffer);
            if (got < 0) {
                return false;
            }
            length += got;
        }
        return true;
    }

    private long littleEndian(int at) {
        return (input[at] & 0xFFL) | (input[at + 1] & 0xFFL) << 8 | (input[at + 2] & 0xFFL) << 16
                | (input[at + 3] & 0xFFL) << 24;
    }

    private VolumeFormatException corrupt(String problem) {
        return new VolumeFormatException(file, "compressed data is corrupt or truncated (" + (gzip ? "gzip" : "zlib")
                + "): " + problem);
    }
}
