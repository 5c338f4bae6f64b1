package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.volume.RawLayout;
import volvis.volume.RawLayoutGuesserRealDataTest;
import volvis.volume.VoxelType;

/**
 * {@code volvis info} and {@code volvis render} on headerless files that nothing describes: info lists the
 * likeliest layouts, the true one first, and says how to pick one; the suggested options read the file.
 */
class RawLayoutGuessCommandTest {
    private static final Pattern SUGGESTION = Pattern.compile("e\\.g\\. (--dims \\S+ --type \\S+(?: --endian \\S+)?(?: --offset \\S+)?)");

    @TempDir
    Path dir;

    static List<String> volumes() throws Exception {
        return RawLayoutGuesserRealDataTest.volumes();
    }

    /** The line info prints for a layout, spelled out here from the documented form. */
    private static String line(RawLayout l) {
        int[] d = l.dims();
        String order = l.type() == VoxelType.UINT8 ? "" : l.byteOrder() == ByteOrder.BIG_ENDIAN ? " big-endian" : " little-endian";
        return d[0] + "x" + d[1] + "x" + d[2] + " " + l.type().key() + order + " offset " + l.headerBytes();
    }

    private static List<String> suggestion(CliResult r) {
        Matcher m = SUGGESTION.matcher(r.err());
        assertTrue(m.find(), "a suggested option set on stderr\n" + r);
        return Arrays.asList(m.group(1).split(" "));
    }

    @ParameterizedTest
    @MethodSource("volumes")
    void infoRanksTheTrueLayoutFirstAndItsSuggestionReadsTheVolume(String name) throws Exception {
        Path copy = Files.write(dir.resolve("scan.raw"), RawLayoutGuesserRealDataTest.headerless(name, ByteOrder.LITTLE_ENDIAN));
        RawLayout truth = RawLayoutGuesserRealDataTest.truth(name, ByteOrder.LITTLE_ENDIAN);
        CliResult r = CliResult.run("info", copy.toString());
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        List<String> lines = r.out().lines().toList();
        assertTrue(lines.get(0).startsWith(line(truth) + "  roughness "), name + "\n" + r);
        assertTrue(lines.size() >= 2 && lines.size() <= InfoCommand.LISTED, r.toString());
        assertTrue(r.err().contains("--dims X,Y,Z --type uint8|uint16") && r.err().contains(copy.toString()), r.toString());
        assertEquals(1, r.err().lines().count(), "one message\n" + r);
        assertFalse(r.hasStackTrace(), r.toString());

        List<String> again = new ArrayList<>(List.of("info", copy.toString(), "--json"));
        again.addAll(suggestion(r));
        CliResult read = CliResult.run(again.toArray(String[]::new));
        assertEquals(Main.OK, read.status(), read.toString());
        JsonObject info = JsonParser.parseString(read.out()).getAsJsonObject();
        JsonArray dims = info.getAsJsonArray("dims");
        assertEquals(Arrays.toString(truth.dims()), "[" + dims.get(0) + ", " + dims.get(1) + ", " + dims.get(2) + "]");
        assertEquals(truth.type().key(), info.get("type").getAsString());
    }

    @Test
    void jsonListsTheCandidatesAsOneObject() throws Exception {
        String name = "ct_vtk_headsq_64x64x93_uint16";
        Path copy = Files.write(dir.resolve("head.raw"), RawLayoutGuesserRealDataTest.headerless(name, ByteOrder.BIG_ENDIAN));
        CliResult r = CliResult.run("info", copy.toString(), "--json");
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertEquals(1, r.out().strip().lines().count(), r.toString());
        JsonObject o = JsonParser.parseString(r.out()).getAsJsonObject();
        JsonObject best = o.getAsJsonArray("candidates").get(0).getAsJsonObject();
        assertEquals("[64,64,93]", best.get("dims").toString());
        assertEquals("uint16", best.get("type").getAsString());
        assertEquals("big", best.get("endian").getAsString());
        assertEquals(0, best.get("offset").getAsLong());
        assertTrue(o.get("layouts").getAsInt() >= o.getAsJsonArray("candidates").size());
        assertTrue(suggestion(r).containsAll(List.of("--endian", "big")), r.toString());
    }

    @Test
    void aNameOrASidecarThatGivesTheLayoutIsReadAsBefore() throws Exception {
        Path named = Files.write(dir.resolve("v_4x3x2_uint8.raw"), new byte[24]);
        assertEquals(Main.OK, CliResult.run("info", named.toString()).status());
        Path plain = Files.write(dir.resolve("v.raw"), new byte[24]);
        Files.writeString(dir.resolve("v.json"), "{\"dims\": [4, 3, 2], \"type\": \"uint8\"}");
        assertEquals(Main.OK, CliResult.run("info", plain.toString()).status());
    }

    @Test
    void aFileThatNoLayoutFitsSaysSo() throws Exception {
        Path tiny = Files.write(dir.resolve("tiny.raw"), new byte[7]);
        CliResult r = CliResult.run("info", tiny.toString());
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertEquals("", r.out());
        assertTrue(r.err().contains("no layout of at least 2x2x2 voxels fits its 7 bytes"), r.toString());
    }

    @Test
    void renderTakesTheSameOptionsForTheScenesVolume() throws Exception {
        String name = "sci_watermolecule_density_40x60x20_uint16";
        Files.write(dir.resolve("water.raw"), RawLayoutGuesserRealDataTest.headerless(name, ByteOrder.LITTLE_ENDIAN));
        Path scene = Files.writeString(dir.resolve("scene.json"), "{\"volume\": \"water.raw\", \"mode\": \"mip\", \"image\": [16, 16]}");
        Path png = dir.resolve("water.png");
        CliResult refused = CliResult.run("render", scene.toString(), "-o", png.toString());
        assertEquals(Main.BAD_INPUT, refused.status(), refused.toString());
        assertTrue(refused.err().contains("'volvis info " + dir.resolve("water.raw") + "' lists"), refused.toString());
        List<String> picked = suggestion(refused);
        assertEquals(List.of("--dims", "40,60,20", "--type", "uint16", "--endian", "little"), picked);
        assertFalse(Files.exists(png));

        List<String> args = new ArrayList<>(List.of("render", scene.toString(), "-o", png.toString()));
        args.addAll(picked);
        CliResult rendered = CliResult.run(args.toArray(String[]::new));
        assertEquals(Main.OK, rendered.status(), rendered.toString());
        assertTrue(Files.size(png) > 0);

        CliResult badEndian = CliResult.run("render", scene.toString(), "-o", png.toString(), "--dims", "40,60,20",
                "--endian", "middle");
        assertEquals(Main.BAD_INPUT, badEndian.status());
        assertTrue(badEndian.err().contains("--endian must be little or big, got 'middle'"), badEndian.toString());
        CliResult noDims = CliResult.run("render", scene.toString(), "-o", png.toString(), "--type", "uint16");
        assertEquals(Main.BAD_INPUT, noDims.status());
        assertTrue(noDims.err().contains("need --dims"), noDims.toString());
        CliResult wrongSize = CliResult.run("render", scene.toString(), "-o", png.toString(), "--dims", "40,60,20");
        assertEquals(Main.BAD_INPUT, wrongSize.status());
        assertTrue(wrongSize.err().contains("size mismatch"), wrongSize.toString());
    }
}
