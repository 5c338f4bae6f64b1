package volvis.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The inputs most likely to exhaust memory or time, each in a real {@code java} process (the default heap, as
 * {@code ./volvis} runs it): exit status 0 or 2 within the time limit ({@code fuzz.subprocessTimeout}
 * seconds, default 30) and a peak resident set below 1.5 GB.
 */
class SubprocessMemoryTest {
    static final long TIMEOUT_S = Long.getLong("fuzz.subprocessTimeout", 30L);
    static final long MAX_RSS_KB = 1536L * 1024;

    @Test
    void hostileInputsStayWithinMemoryAndTime(@TempDir Path tmp) throws Exception {
        Map<String, List<String>> cases = new LinkedHashMap<>();
        SceneMutants m = new SceneMutants(new Random(1), tmp, "base");
        JsonObject base = m.smallScene();
        Path png = tmp.resolve("out.png");

        cases.put("render /dev/zero as the scene", List.of("render", "/dev/zero", "-o", png.toString()));

        Path bigScene = compositeScene(base, 420_000, 0.004, tmp.resolve("big_scene.json"));
        cases.put("render a " + (Files.size(bigScene) >> 20) + " MB scene (420000 transfer-function points)",
                List.of("render", bigScene.toString(), "-o", png.toString()));
        Path largestScene = compositeScene(base, 60_000, 1, tmp.resolve("largest_scene.json"));
        cases.put("render a " + (Files.size(largestScene) >> 10) + " KB scene (60000 transfer-function points, under the limit)",
                List.of("render", largestScene.toString(), "-o", png.toString()));

        JsonObject tiny = base.deepCopy();
        tiny.addProperty("step", 1e-300);
        Path tinyScene = tmp.resolve("tiny_step.json");
        Files.writeString(tinyScene, JsonTree.text(tiny, null));
        cases.put("render a scene with step 1e-300", List.of("render", tinyScene.toString(), "-o", png.toString()));

        Path fld = tmp.resolve("claims_1024cubed.fld");
        Files.write(fld, Voxels.concat(("# AVS field file\nndim=3\ndim1=1024\ndim2=1024\ndim3=1024\nnspace=3\nveclen=1\n"
                + "data=short\nfield=uniform\n\f\f").getBytes(StandardCharsets.US_ASCII), Voxels.uint16(12, 10, 8)));
        cases.put("info on an .fld claiming 1024^3 uint16 over 1920 bytes", List.of("info", fld.toString()));

        Path nrrd = tmp.resolve("claims_1024cubed.nrrd");
        Files.write(nrrd, Voxels.concat(("NRRD0004\ntype: ushort\ndimension: 3\nsizes: 1024 1024 1024\nendian: little\n"
                + "encoding: gzip\n\n").getBytes(StandardCharsets.US_ASCII), Voxels.gzip(new byte[64 << 20])));
        cases.put("info on a gzip .nrrd claiming 1024^3 uint16 holding 64 MB of zeros", List.of("info", nrrd.toString()));

        List<String> failures = new ArrayList<>();
        for (Map.Entry<String, List<String>> c : cases.entrySet()) {
            PeakRss r = PeakRss.run(c.getValue(), tmp, TIMEOUT_S);
            String line = String.format("%s: exit %d, peak RSS %d MB, %d ms", c.getKey(), r.status(), r.peakKb() >> 10, r.millis());
            System.out.println("fuzz subprocess: " + line + "\n  stderr: " + r.err().strip().replace("\n", "\n          "));
            boolean ok = (r.status() == 0 || r.status() == 2) && r.peakKb() < MAX_RSS_KB;
            if (!ok) {
                String err = r.err().length() > 300 ? r.err().substring(0, 300) + "..." : r.err();
                failures.add(line + (r.status() == -1 ? " (killed after " + TIMEOUT_S + " s)" : "") + "\n  stderr: " + err.strip());
            }
        }
        assertTrue(failures.isEmpty(), "subprocess cases broke the promise (exit 0/2, peak RSS < 1.5 GB):\n"
                + String.join("\n", failures));
    }

    /** {@code base} as a composite scene with {@code points} transfer-function points {@code spacing} apart, written to {@code file}. */
    private static Path compositeScene(JsonObject base, int points, double spacing, Path file) throws Exception {
        JsonObject scene = base.deepCopy();
        scene.addProperty("mode", "composite");
        JsonArray tf = new JsonArray();
        for (int i = 0; i < points; i++) {
            tf.add(JsonParser.parseString("{\"value\": " + i * spacing + ", \"color\": [1, 0.5, 0.25], \"opacity\": 0.01}"));
        }
        scene.add("transferFunction", tf);
        return Files.writeString(file, JsonTree.text(scene, null));
    }

    @Test
    void aVolumeLargerThanTheHeapIsRefusedBeforeItIsRead(@TempDir Path tmp) throws Exception {
        Path raw = tmp.resolve("big_512x512x512_uint16.raw");
        try (RandomAccessFile f = new RandomAccessFile(raw.toFile(), "rw")) {
            f.setLength(512L * 512 * 512 * 2); // sparse: 256 MiB that take no disk
        }
        PeakRss r = PeakRss.run(List.of("-Xmx128m"), List.of("info", raw.toString()), tmp, TIMEOUT_S);
        String err = r.err().strip();
        assertEquals(2, r.status(), err);
        assertTrue(err.contains(raw.toString()) && err.contains("too large for this Java heap") && err.contains("256 MiB")
                && err.contains("JAVA_OPTS=-Xmx"), err);
        assertTrue(!err.contains("OutOfMemoryError") && !err.contains("internal error") && err.lines().count() == 1, err);
        assertTrue(r.peakKb() < 256 * 1024, "peak RSS " + (r.peakKb() >> 10) + " MB: the voxels were allocated");
    }
}
