package volvis.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Bad scenes: each must fail with a message that names the file, the key and the problem. */
class SceneIOErrorsTest {
    private static final String V = "'volume': 'v.raw', ";
    private static final String TF = "'transferFunction': [";
    private static final String LEVOY = "'levoy': {'value': 1, 'radius': 2, 'opacity': 0.5, 'color': [1, 1, 1]}";

    private static Arguments bad(String json, String... fragments) {
        return Arguments.of(json, fragments);
    }

    static Stream<Arguments> badScenes() {
        return Stream.of(
                bad("{" + V + "'shadding': {}}", "unknown key 'shadding' at top level", "did you mean 'shading'?", "known: volume,"),
                bad("{" + V + "'shading': {'model': 'phong', 'kx': 1}}", "unknown key 'kx' in shading", "known: model, ka"),
                bad("{" + V + "'view': {'fov': 30}}", "unknown key 'fov' in view"),
                bad("{" + V + TF + "{'value': 0, 'color': [0, 0, 0], 'opacity': 0},"
                        + " {'value': 1, 'color': [1, 1, 1], 'alpha': 1}]}", "unknown key 'alpha' in transferFunction[1]"),
                bad("{" + V + "'iso': {'level': 3}}", "unknown key 'level' in iso"),
                bad("{" + V + "'kniss': {'value': 1, 'radius': 1, 'gradientMin': 0, 'gradientMax': 1, 'opacity': 1,"
                        + " 'color': [1, 1, 1], 'apex': 2}}", "unknown key 'apex' in kniss"),
                bad("{" + V + "'step': '0.5'}", "'step' must be a number, got string"),
                bad("{" + V + "'step': null}", "'step' must be a number, got null"),
                bad("{" + V + "'step': -1}", "'step' must be > 0, got -1"),
                bad("{" + V + "'step': 0}", "'step' must be > 0, got 0"),
                bad("{" + V + "'step': 1e400}", "'step' must be a finite number, got 1e400"),
                bad("{" + V + "'view': {'azimuth': -1e999}}", "'view.azimuth' must be a finite number"),
                bad("{" + V + TF + "{'value': 1e-400, 'color': [0, 0, 0], 'opacity': 0}]}",
                        "'transferFunction[0].value' is too close to zero"),
                bad("{" + V + "'image': [0, 5]}", "'image[0]' must be a whole number from 1 to 16384, got 0"),
                bad("{" + V + "'image': [512, 512.5]}", "'image[1]' must be a whole number", "got 512.5"),
                bad("{" + V + "'image': [20000, 512]}", "'image[0]'", "16384, got 20000"),
                bad("{" + V + "'image': [512]}", "'image' must have 2 entries, got 1"),
                bad("{" + V + "'image': '512x512'}", "'image' must be an array, got string"),
                bad("{" + V + "'background': [1.5, 0, 0]}", "'background[0]' is a colour channel and must lie in 0..1, got 1.5"),
                bad("{" + V + TF + "{'value': 0, 'color': [0, 0, 0], 'opacity': -0.1}]}",
                        "'transferFunction[0].opacity' must lie in 0..1, got -0.1"),
                bad("{" + V + TF + "{'value': 0, 'color': [0, 0, 0, 1], 'opacity': 0}]}",
                        "'transferFunction[0].color' must have 3 entries, got 4"),
                bad("{" + V + TF + "{'value': 5, 'color': [0, 0, 0], 'opacity': 0},"
                        + " {'value': 5, 'color': [1, 1, 1], 'opacity': 1}]}",
                        "'transferFunction[1].value' is 5, the same as point 0", "may not share a value"),
                bad("{" + V + TF + "{'value': 900, 'color': [0, 0, 0], 'opacity': 0},"
                        + " {'value': 800, 'color': [1, 1, 1], 'opacity': 1}]}",
                        "'transferFunction[1].value' is 800, below point 0's 900", "sorted by increasing value"),
                bad("{" + V + "'transferFunction': []}", "'transferFunction' needs at least one control point"),
                bad("{" + V + TF + "{'value': 0, 'opacity': 0}]}", "missing required key 'color' in transferFunction[0]"),
                bad("{" + V + TF + "[0, 0, 0, 0, 0]]}", "'transferFunction[0]' must be an object, got array"),
                bad("{" + V + "'mode': 'composite', 'levoy': {'value': 1, 'opacity': 0.5, 'color': [1, 1, 1]}}",
                        "missing required key 'radius' in levoy"),
                bad("{" + V + "'levoy': {'value': 1, 'radius': 2, 'opacity': 1.5, 'color': [1, 1, 1]}}",
                        "'levoy.opacity' must lie in 0..1, got 1.5"),
                bad("{" + V + "'mode': 'levoy'}", "mode 'levoy' needs a 'levoy' object"),
                bad("{" + V + "'mode': 'kniss', " + LEVOY + "}", "mode 'kniss' needs a 'kniss' object"),
                bad("{" + V + "'kniss': {'value': 1, 'radius': 1, 'gradientMin': 5, 'gradientMax': 2, 'opacity': 1,"
                        + " 'color': [1, 1, 1]}}", "'kniss.gradientMin' (5) must not exceed 'kniss.gradientMax' (2)"),
                bad("{'spacing': [1, 1, 1]}", "missing required key 'volume' at top level"),
                bad("{'volume': 42}", "'volume' must be a string, got number"),
                bad("{'volume': ' '}", "'volume' must name the dataset file"),
                bad("{" + V + "'view': {'zoom': 0}}", "'view.zoom' must be > 0, got 0"),
                bad("{" + V + "'view': {'pan': [0]}}", "'view.pan' must have 2 entries, got 1"),
                bad("{" + V + "'view': [0, 0]}", "'view' must be an object, got array"),
                bad("{" + V + "'mode': 'raycast'}", "'mode'", "unknown mode 'raycast'"),
                bad("{" + V + "'mode': 3}", "'mode' must be a string, got number"),
                bad("{" + V + "'interpolation': 'cubic'}", "'interpolation'", "unknown interpolation 'cubic'"),
                bad("{" + V + "'mapping': 'grey'}", "'mapping'", "unknown mapping 'grey'"),
                bad("{" + V + "'shading': {'model': 'lambert'}}", "'shading.model'", "unknown shading model 'lambert'"),
                bad("{" + V + "'shading': {'ks': -0.2}}", "'shading.ks' must be >= 0, got -0.2"),
                bad("{" + V + "'shading': {'shininess': 0}}", "'shading.shininess' must be > 0, got 0"),
                bad("{" + V + "'lmip': {'threshold': 1.2}}", "'lmip.threshold' must lie in 0..1, got 1.2"),
                bad("{" + V + "'iso': {'refine': 'yes'}}", "'iso.refine' must be true or false, got string"),
                bad("{" + V + "'iso': {'color': [0, 0, -1]}}", "'iso.color[2]' is a colour channel"),
                bad("{" + V + "'spacing': [1, 0, 1]}", "'spacing[1]' must be > 0, got 0"),
                bad("{" + V + "'spacing': [1, 1]}", "'spacing' must have 3 entries, got 2"),
                bad("{" + V + "'step': 1, 'step': 2}", "duplicate key 'step' at top level"),
                bad("{" + V + "'view': {'zoom': 1, 'zoom': 2}}", "duplicate key 'zoom' in view"),
                bad("{" + V + "'step': NaN}", "not valid JSON"),
                bad("{" + V + "'step': 1 /* half */}", "not valid JSON"),
                bad("{" + V + "'step': 1,}", "not valid JSON"),
                bad("{" + V + "'step': 1} {}", "unexpected text after the closing '}'"),
                bad("[{" + V + "'step': 1}]", "must hold one JSON object", "found an array"),
                bad("{" + V + "'step': 1", "the JSON ends too early"),
                bad("  ", "the file is empty"),
                bad("{" + V + "'spacing': [1, 1e308, 1]}", "'spacing[1]': expected a positive voxel size from 1e-9 to 1e9",
                        "got 1e+308"),
                bad("{" + V + "'spacing': [1e-300, 1, 1]}", "'spacing[0]'", "got 1e-300"),
                bad("{" + V + "'spacing': [1, 1, 1e-320]}", "'spacing[2]'", "got 1e-320"),
                bad("{" + V + "'mode': '" + "mip".repeat(10_000) + "'}", "unknown mode 'mipmipmip", "…' (expected slicer"),
                bad("{" + V + "'" + "k".repeat(5_000) + "': 1}", "unknown key 'kkkk", "…' at top level"),
                bad("{" + V + "'shading': {'model': 'ph\\u0001ong'}}", "unknown shading model 'ph\\x01ong'"),
                bad("{" + V + "'slice': {'axis': 'w'}}", "'slice.axis'", "unknown slice axis 'w' (expected view, x, y or z)"),
                bad("{" + V + "'slice': {'axis': 'X'}}", "'slice.axis'", "unknown slice axis 'X'"),
                bad("{" + V + "'slice': {'axis': 2}}", "'slice.axis' must be a string, got number"),
                bad("{" + V + "'slice': {'position': '3'}}", "'slice.position' must be a number, got string"),
                bad("{" + V + "'slice': {'position': 1e400}}", "'slice.position' must be a finite number"),
                bad("{" + V + "'slice': {'axis': 'z', 'offset': 3}}", "unknown key 'offset' in slice", "known: axis, position"),
                bad("{" + V + "'slice': 'z'}", "'slice' must be an object, got string"),
                bad("{" + V + "'window': {'level': 100, 'width': 0}}", "'window.width' must be > 0, got 0"),
                bad("{" + V + "'window': {'level': 100, 'width': -5}}", "'window.width' must be > 0, got -5"),
                bad("{" + V + "'window': {'level': 100}}", "missing required key 'width' in window"),
                bad("{" + V + "'window': {'width': 100}}", "missing required key 'level' in window"),
                bad("{" + V + "'window': {'level': null, 'width': 100}}", "'window.level' must be a number, got null"),
                bad("{" + V + "'window': {'level': 1, 'width': 1, 'center': 1}}", "unknown key 'center' in window",
                        "known: level, width"),
                bad("{" + V + "'windw': {'level': 1, 'width': 1}}", "unknown key 'windw'", "did you mean 'window'?"));
    }

    @Test
    void aSceneFileMustBeARegularFileOfAtMostEightMegabytes(@TempDir Path dir) throws IOException {
        Path huge = Files.writeString(dir.resolve("huge.json"), "{\"volume\": \"v.raw\", \"x\": \""
                + "a".repeat(SceneIO.MAX_FILE_BYTES) + "\"}");
        assertMessage(huge, huge + ": larger than the 8 MiB a scene file may have (" + Files.size(huge) + " bytes)");
        assertMessage(dir, dir + ": is a folder, not a scene file");
        Path devZero = Path.of("/dev/zero");
        if (Files.exists(devZero)) {
            assertMessage(devZero, "/dev/zero: not a regular file (a device, a FIFO or a socket)");
        }
        Path exact = Files.writeString(dir.resolve("exact.json"), "{\"volume\": \"v.raw\"}"
                + " ".repeat(SceneIO.MAX_FILE_BYTES - 19));
        assertEquals(SceneIO.MAX_FILE_BYTES, Files.size(exact));
        assertEquals("v.raw", SceneIO.read(exact).volume().getFileName().toString(), "a file of exactly the limit is read");
    }

    @Test
    void aSceneWithAControlPointForEverySixteenBitValueRoundTrips(@TempDir Path dir) throws IOException {
        ControlPoint[] points = new ControlPoint[65_536];
        for (int v = 0; v < points.length; v++) {
            points[v] = new ControlPoint(v, new Color3(0.1 + v % 7 * 0.1, 0.25, 0.5), v % 1000 / 1000.0);
        }
        Scene scene = Scene.builder(Path.of("synthetic.fld")).mode(Mode.COMPOSITE).image(8, 8)
                .transferFunction(new TransferFunction(java.util.List.of(points)))
                .build();
        Path file = dir.resolve("every_value.json");
        SceneIO.write(scene, file);
        assertTrue(Files.size(file) < SceneIO.MAX_FILE_BYTES, Files.size(file) + " bytes");
        assertEquals(scene.transferFunction(), SceneIO.read(file).transferFunction());
    }

    private static void assertMessage(Path file, String expected) {
        SceneFormatException e = assertThrows(SceneFormatException.class, () -> SceneIO.read(file));
        assertTrue(e.getMessage().startsWith(expected), e.getMessage());
    }

    @ParameterizedTest
    @MethodSource("badScenes")
    void badSceneNamesTheProblem(String json, String[] fragments) {
        SceneFormatException e = assertThrows(SceneFormatException.class,
                () -> SceneIO.read(json.replace('\'', '"'), Path.of("/base"), "bad.json"));
        String message = e.getMessage();
        assertTrue(message.startsWith("bad.json: "), message);
        for (String fragment : fragments) {
            assertTrue(message.contains(fragment), "expected '" + fragment + "' in: " + message);
        }
    }
}
