package volvis.volume;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * The one entry point for reading and writing volume files. The reader is chosen by content and
 * extension; every reader validates the whole header against the file size before allocating.
 */
public final class VolumeIO {
    private VolumeIO() {
    }

    /** Reads a volume, choosing the format from the file's content and extension. */
    public static Volume read(Path file) throws IOException {
        throw new VolumeFormatException(file, "no reader for this format yet");
    }

    /** Reads a headerless file with the given layout. */
    public static Volume readRaw(Path file, RawLayout layout) throws IOException {
        throw new VolumeFormatException(file, "no raw reader yet");
    }

    /** The format {@link #read} would use for this file. */
    public static VolumeFormat detectFormat(Path file) throws IOException {
        throw new VolumeFormatException(file, "unknown format");
    }

    /**
     * Writes an AVS field file as the course skeleton reads it: ASCII header, two form feeds, voxels
     * (x fastest; {@code short} little-endian). The spacing is kept in {@code min_ext}/{@code max_ext}.
     */
    public static void writeFld(Volume v, Path file) throws IOException {
        StringBuilder h = new StringBuilder();
        h.append("# AVS field file\n");
        h.append("# written by VolVis: ").append(v.name()).append('\n');
        h.append("ndim=3\n");
        h.append("dim1=").append(v.dimX()).append('\n');
        h.append("dim2=").append(v.dimY()).append('\n');
        h.append("dim3=").append(v.dimZ()).append('\n');
        h.append("nspace=3\n");
        h.append("veclen=1\n");
        h.append("data=").append(v.type() == VoxelType.UINT8 ? "byte" : "short").append('\n');
        h.append("field=uniform\n");
        h.append(String.format(Locale.ROOT, "min_ext=0 0 0%n"));
        h.append(String.format(Locale.ROOT, "max_ext=%s %s %s%n",
                fmt(v.extent(0)), fmt(v.extent(1)), fmt(v.extent(2))));
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            out.write(h.toString().replace(System.lineSeparator(), "\n").getBytes(StandardCharsets.US_ASCII));
            out.write(0x0C);
            out.write(0x0C);
            int n = v.voxelCount();
            if (v.type() == VoxelType.UINT8) {
                out.write(v.rawBytes(), 0, n);
            } else {
                byte[] buf = new byte[2 * Math.min(n, 1 << 15)];
                for (int start = 0; start < n; start += buf.length / 2) {
                    int count = Math.min(buf.length / 2, n - start);
                    for (int i = 0; i < count; i++) {
                        int s = v.value(start + i);
                        buf[2 * i] = (byte) s;
                        buf[2 * i + 1] = (byte) (s >>> 8);
                    }
                    out.write(buf, 0, 2 * count);
                }
            }
        }
    }

    private static String fmt(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }
}
