package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The guesser ranks the true layout first on a headerless copy of every real volume in
 * {@code ../shared/datasets/real}, named so that the name gives nothing and with no sidecar beside it. The
 * truth is each volume's sidecar (dims, type, byte order); the copy is its {@code .raw} bytes, or the voxels
 * of whatever file holds it, written out here. 16-bit volumes are also tried byte-swapped.
 */
public class RawLayoutGuesserRealDataTest {
    static final Path REAL = Path.of("..", "shared", "datasets", "real");

    @TempDir
    Path dir;

    /** Every volume in the folder, by the name its files share (NAME.raw, NAME.fld, NAME.json, …). */
    public static List<String> volumes() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(REAL), "shared datasets not present at " + REAL);
        TreeSet<String> names = new TreeSet<>();
        try (Stream<Path> files = Files.list(REAL)) {
            files.map(f -> f.getFileName().toString())
                    .filter(n -> !n.endsWith(".json") && !n.endsWith(".md") && n.contains("."))
                    .forEach(n -> names.add(n.substring(0, n.lastIndexOf('.'))));
        }
        return List.copyOf(names);
    }

    /** The truth: the sidecar's dims and type, read in the byte order {@code order}, from byte 0. */
    public static RawLayout truth(String name, ByteOrder order) throws IOException {
        JsonObject json = JsonParser.parseString(Files.readString(REAL.resolve(name + ".json"))).getAsJsonObject();
        JsonArray d = json.getAsJsonArray("dims");
        VoxelType type = VoxelType.fromKey(json.get("type").getAsString());
        return new RawLayout(new int[] {d.get(0).getAsInt(), d.get(1).getAsInt(), d.get(2).getAsInt()}, type,
                type == VoxelType.UINT8 ? ByteOrder.LITTLE_ENDIAN : order, 0);
    }

    /** The volume's voxels, headerless, x fastest, 16-bit ones in {@code order}. */
    public static byte[] headerless(String name, ByteOrder order) throws IOException {
        Path raw = REAL.resolve(name + ".raw");
        byte[] bytes;
        if (Files.exists(raw)) {
            bytes = Files.readAllBytes(raw); // little-endian, as the folder's README says
        } else {
            bytes = voxelsOf(VolumeIO.read(anyFileOf(name)));
        }
        if (order == ByteOrder.BIG_ENDIAN && truth(name, order).type() == VoxelType.UINT16) {
            for (int i = 0; i + 1 < bytes.length; i += 2) {
                byte t = bytes[i];
                bytes[i] = bytes[i + 1];
                bytes[i + 1] = t;
            }
        }
        return bytes;
    }

    private static Path anyFileOf(String name) throws IOException {
        try (Stream<Path> files = Files.list(REAL)) {
            return files.filter(f -> f.getFileName().toString().startsWith(name + ".")
                    && !f.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".json")).findFirst().orElseThrow();
        }
    }

    private static byte[] voxelsOf(Volume v) {
        ByteBuffer b = ByteBuffer.allocate(v.voxelCount() * v.type().bytesPerVoxel()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < v.voxelCount(); i++) {
            if (v.type() == VoxelType.UINT8) {
                b.put((byte) v.value(i));
            } else {
                b.putShort((short) v.value(i));
            }
        }
        return b.array();
    }

    @Test
    void theFolderHoldsBothEightAndSixteenBitVolumes() throws IOException {
        List<String> names = volumes();
        assertTrue(names.size() >= 9, names.toString());
        assertTrue(names.stream().anyMatch(n -> n.endsWith("uint8")) && names.stream().anyMatch(n -> n.endsWith("uint16")));
    }

    @ParameterizedTest
    @MethodSource("volumes")
    void theTrueLayoutOfEveryRealVolumeIsRankedFirst(String name) throws IOException {
        Path copy = Files.write(dir.resolve("volume.raw"), headerless(name, ByteOrder.LITTLE_ENDIAN));
        assertTrue(VolumeIO.layoutFromName(copy).isEmpty() && !VolumeIO.rawLayoutKnown(copy), "nothing but the data tells");
        List<RankedLayout> ranked = VolumeIO.guessRawLayouts(copy);
        assertEquals(truth(name, ByteOrder.LITTLE_ENDIAN), ranked.get(0).layout(), name + ": " + ranked.subList(0, 4));
        assertTrue(ranked.get(1).roughness() > ranked.get(0).roughness(), "a clear first: " + ranked.subList(0, 2));
    }

    @ParameterizedTest
    @MethodSource("volumes")
    void sixteenBitVolumesStoredBigEndianAreReadBigEndian(String name) throws IOException {
        Assumptions.assumeTrue(truth(name, ByteOrder.BIG_ENDIAN).type() == VoxelType.UINT16, "8-bit: no byte order");
        Path copy = Files.write(dir.resolve("swapped.raw"), headerless(name, ByteOrder.BIG_ENDIAN));
        List<RankedLayout> ranked = VolumeIO.guessRawLayouts(copy);
        assertEquals(truth(name, ByteOrder.BIG_ENDIAN), ranked.get(0).layout(), name + ": " + ranked.subList(0, 4));
    }
}
