package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/** {@code volvis info} on real and synthetic volumes. */
class InfoCommandTest {
    private static final Path REAL = Path.of("..", "shared", "datasets", "real");
    private static final String HEADSQ = "ct_vtk_headsq_64x64x93_uint16";

    @TempDir
    Path dir;

    private static Path realDataset(String file) {
        Assumptions.assumeTrue(Files.isDirectory(REAL), "shared datasets not present at " + REAL);
        return REAL.resolve(file);
    }

    private static JsonObject infoJson(String... args) {
        CliResult r = CliResult.run(args);
        assertEquals(Main.OK, r.status(), r.toString());
        assertEquals(1, r.out().strip().lines().count(), "exactly one JSON line\n" + r);
        return JsonParser.parseString(r.out()).getAsJsonObject();
    }

    private static int[] ints(JsonArray a) {
        int[] v = new int[a.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = a.get(i).getAsInt();
        }
        return v;
    }

    private static void assertSpacing(double[] expected, JsonArray actual) {
        assertEquals(3, actual.size());
        for (int i = 0; i < 3; i++) {
            assertEquals(expected[i], actual.get(i).getAsDouble(), 1e-9, "spacing " + i);
        }
    }

    /** The value range computed here straight from the sidecar's raw file (little-endian uint16). */
    private static int[] rangeOfRawUint16(Path raw) throws Exception {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(raw)).order(ByteOrder.LITTLE_ENDIAN);
        int min = Integer.MAX_VALUE;
        int max = Integer.MIN_VALUE;
        while (b.remaining() >= 2) {
            int v = Short.toUnsignedInt(b.getShort());
            min = Math.min(min, v);
            max = Math.max(max, v);
        }
        return new int[] {min, max};
    }

    @Test
    void jsonOfARealFieldFileMatchesItsSidecar() throws Exception {
        Path fld = realDataset(HEADSQ + ".fld");
        JsonObject sidecar = JsonParser.parseString(Files.readString(REAL.resolve(HEADSQ + ".json"))).getAsJsonObject();
        int[] range = rangeOfRawUint16(REAL.resolve(HEADSQ + ".raw"));
        assertEquals(range[0], ints(sidecar.getAsJsonArray("value_range"))[0]);
        assertEquals(range[1], ints(sidecar.getAsJsonArray("value_range"))[1]);

        JsonObject info = infoJson("info", fld.toString(), "--json");
        assertEquals(Set.of("file", "format", "dims", "type", "spacing", "min", "max"), info.keySet());
        assertEquals(fld.toString(), info.get("file").getAsString(), "the path as the user gave it");
        assertEquals("fld", info.get("format").getAsString());
        assertEquals(java.util.Arrays.toString(ints(sidecar.getAsJsonArray("dims"))),
                java.util.Arrays.toString(ints(info.getAsJsonArray("dims"))));
        assertEquals(sidecar.get("type").getAsString(), info.get("type").getAsString());
        // The .fld carries no min_ext/max_ext, so its spacing is the default 1, 1, 1 (the sidecar's is physical).
        assertSpacing(new double[] {1, 1, 1}, info.getAsJsonArray("spacing"));
        assertEquals(range[0], info.get("min").getAsInt());
        assertEquals(range[1], info.get("max").getAsInt());
    }

    @Test
    void rawWithDimsGivenReadsTheSameVoxels() throws Exception {
        Path raw = realDataset(HEADSQ + ".raw");
        // copied under a name without dims, so only the options can describe it
        Path plain = Files.copy(raw, dir.resolve("headsq.bin"));
        int[] range = rangeOfRawUint16(raw);
        JsonObject info = infoJson("info", plain.toString(), "--json", "--dims", "64,64,93", "--type", "uint16",
                "--endian", "little");
        assertEquals("raw", info.get("format").getAsString());
        assertEquals("[64, 64, 93]", java.util.Arrays.toString(ints(info.getAsJsonArray("dims"))));
        assertEquals("uint16", info.get("type").getAsString());
        assertEquals(range[0], info.get("min").getAsInt());
        assertEquals(range[1], info.get("max").getAsInt());
    }

    @Test
    void rawWithAnOffsetAndBigEndianSkipsTheHeader() throws Exception {
        // 3x2x2 uint16 big-endian values 1000 + 300*i behind a 5-byte header
        int n = 12;
        ByteBuffer b = ByteBuffer.allocate(5 + 2 * n).order(ByteOrder.BIG_ENDIAN);
        b.put(new byte[] {9, 9, 9, 9, 9});
        for (int i = 0; i < n; i++) {
            b.putShort((short) (1000 + 300 * i));
        }
        Path file = Files.write(dir.resolve("block.bin"), b.array());
        JsonObject info = infoJson("info", file.toString(), "--json", "--dims", "3,2,2", "--type", "uint16",
                "--endian", "big", "--offset", "5");
        assertEquals(1000, info.get("min").getAsInt());
        assertEquals(1000 + 300 * (n - 1), info.get("max").getAsInt());
    }

    @Test
    void jsonKeepsTheSpacingAFieldFileRecords() throws Exception {
        int[] dims = {4, 3, 2};
        double[] spacing = {0.5, 2, 1.25};
        short[] data = new short[24];
        for (int i = 0; i < data.length; i++) {
            data[i] = (short) (40000 + 1000 * i);  // above 32767: must be read as unsigned
        }
        Path file = dir.resolve("synthetic.fld");
        VolumeIO.writeFld(Volume.ofShorts("synthetic", dims, spacing, data), file);

        JsonObject info = infoJson("info", file.toString(), "--json");
        assertEquals("[4, 3, 2]", java.util.Arrays.toString(ints(info.getAsJsonArray("dims"))));
        assertEquals("uint16", info.get("type").getAsString());
        assertSpacing(spacing, info.getAsJsonArray("spacing"));
        assertEquals(40000, info.get("min").getAsInt());
        assertEquals(40000 + 1000 * 23, info.get("max").getAsInt());
    }

    @Test
    void textSummaryNamesDimsTypeAndRange() throws Exception {
        byte[] data = new byte[5 * 6 * 7];
        for (int i = 0; i < data.length; i++) {
            data[i] = (byte) (10 + i % 200);
        }
        Path file = dir.resolve("bytes.fld");
        VolumeIO.writeFld(Volume.ofBytes("bytes", new int[] {5, 6, 7}, new double[] {1, 1, 1}, data), file);
        CliResult r = CliResult.run("info", file.toString());
        assertEquals(Main.OK, r.status(), r.toString());
        assertTrue(r.out().contains("5 x 6 x 7"), r.toString());
        assertTrue(r.out().contains("uint8"), r.toString());
        assertTrue(r.out().contains("10 .. 209"), r.toString());
    }

    @Test
    void contradictingChannelCountIsExplainedAndSingleChannelReadsIt() {
        Path teddy = Path.of("..", "shared", "datasets", "volvis", "original", "Teddybear.mhd");
        Assumptions.assumeTrue(Files.isRegularFile(teddy), "shared datasets not present");
        CliResult refused = CliResult.run("info", teddy.toString());
        assertEquals(Main.BAD_INPUT, refused.status(), refused.toString());
        assertTrue(refused.err().contains("ElementNumberOfChannels = 4") && refused.err().contains("--single-channel"),
                refused.toString());
        assertTrue(!refused.hasStackTrace(), refused.toString());

        JsonObject o = infoJson("info", teddy.toString(), "--single-channel", "--json");
        assertEquals("uint8", o.get("type").getAsString());
        assertEquals(128, o.getAsJsonArray("dims").get(0).getAsInt());
        assertEquals(62, o.getAsJsonArray("dims").get(2).getAsInt());
        assertSpacing(new double[] {2.8, 2.8, 5}, o.getAsJsonArray("spacing"));
    }
}
