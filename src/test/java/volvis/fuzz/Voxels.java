package volvis.fuzz;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPOutputStream;

/** Small, valid voxel data and volume files for the mutants to start from. */
final class Voxels {
    private Voxels() {
    }

    /** x·y·z uint16 voxels, little-endian, in 0..3999: a blob, so renders and value ranges are not trivial. */
    static byte[] uint16(int x, int y, int z) {
        byte[] b = new byte[2 * x * y * z];
        int i = 0;
        for (int k = 0; k < z; k++) {
            for (int j = 0; j < y; j++) {
                for (int n = 0; n < x; n++) {
                    double dx = n - x / 2.0;
                    double dy = j - y / 2.0;
                    double dz = k - z / 2.0;
                    int v = (int) Math.max(0, 3999 - 60 * (dx * dx + dy * dy + dz * dz) / 4);
                    b[i++] = (byte) v;
                    b[i++] = (byte) (v >>> 8);
                }
            }
        }
        return b;
    }

    /** The same voxels big-endian. */
    static byte[] swapped(byte[] littleEndian) {
        byte[] b = littleEndian.clone();
        for (int i = 0; i + 1 < b.length; i += 2) {
            byte t = b[i];
            b[i] = b[i + 1];
            b[i + 1] = t;
        }
        return b;
    }

    static byte[] gzip(byte[] data) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (GZIPOutputStream z = new GZIPOutputStream(bytes)) {
            z.write(data);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return bytes.toByteArray();
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    /** A valid AVS field file of x·y·z uint16 voxels with unit spacing. */
    static Path writeFld(Path file, int x, int y, int z) {
        String header = "# AVS field file\nndim=3\ndim1=" + x + "\ndim2=" + y + "\ndim3=" + z
                + "\nnspace=3\nveclen=1\ndata=short\nfield=uniform\n";
        write(file, concat(header.getBytes(StandardCharsets.US_ASCII), new byte[] {0x0C, 0x0C}, uint16(x, y, z)));
        return file;
    }

    static void write(Path file, byte[] bytes) {
        try {
            Files.write(file, bytes);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static void write(Path file, String text) {
        write(file, text.getBytes(StandardCharsets.UTF_8));
    }
}
