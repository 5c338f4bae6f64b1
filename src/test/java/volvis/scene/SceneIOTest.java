package volvis.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import volvis.volume.Filter;

class SceneIOTest {
    /** The example of SCENE.md, verbatim. */
    private static final String EXAMPLE = """
            {
              "volume": "datasets/ct_vtk_headsq_64x64x93_uint16.fld",
              "spacing": [3.2, 3.2, 1.5],
              "image": [512, 512],
              "view": {"azimuth": 30, "elevation": 20, "roll": 0, "zoom": 1.0, "pan": [0, 0]},
              "background": [0, 0, 0],
              "mode": "composite",
              "interpolation": "trilinear",
              "step": 0.5,
              "transferFunction": [
                {"value": 0,    "color": [0, 0, 0],       "opacity": 0},
                {"value": 900,  "color": [0.9, 0.6, 0.5], "opacity": 0.02},
                {"value": 1800, "color": [1, 1, 1],       "opacity": 0.6}
              ],
              "shading": {"model": "phong", "ka": 0.1, "kd": 0.7, "ks": 0.2, "shininess": 10}
            }
            """;
    private static final Path BASE = Path.of("/data/project/scenes");

    private static Scene parse(String json) throws SceneFormatException {
        return SceneIO.read(json.replace('\'', '"'), BASE, "test.json");
    }

    @Test
    void readsTheExampleOfSceneMd() throws Exception {
        Scene s = SceneIO.read(EXAMPLE, BASE, "example.json");
        assertEquals(BASE.resolve("datasets/ct_vtk_headsq_64x64x93_uint16.fld"), s.volume());
        assertEquals(List.of(3.2, 3.2, 1.5), List.of(s.spacing()[0], s.spacing()[1], s.spacing()[2]));
        assertEquals(512, s.width());
        assertEquals(512, s.height());
        assertEquals(new View(30, 20, 0, 1.0, 0, 0), s.view());
        assertEquals(Color3.BLACK, s.background());
        assertEquals(Mode.COMPOSITE, s.mode());
        assertEquals(Filter.TRILINEAR, s.interpolation());
        assertEquals(0.5, s.step());
        List<ControlPoint> p = s.transferFunction().points();
        assertEquals(3, p.size());
        assertEquals(new ControlPoint(0, new Color3(0, 0, 0), 0), p.get(0));
        assertEquals(new ControlPoint(900, new Color3(0.9, 0.6, 0.5), 0.02), p.get(1));
        assertEquals(new ControlPoint(1800, new Color3(1, 1, 1), 0.6), p.get(2));
        assertEquals(new Shading(ShadingModel.PHONG, 0.1, 0.7, 0.2, 10), s.shading());
        // keys the example leaves out keep their defaults
        assertEquals(Mapping.GRAY, s.mapping());
        assertEquals(0.95, s.lmipThreshold());
        assertEquals(IsoSettings.DEFAULT, s.iso());
        assertNull(s.levoy());
        assertNull(s.kniss());
    }

    @Test
    void missingKeysTakeTheDefaultsOfSceneMd() throws Exception {
        Scene s = parse("{'volume': 'v.raw'}");
        assertEquals(BASE.resolve("v.raw"), s.volume());
        assertNull(s.spacing());
        assertEquals(512, s.width());
        assertEquals(512, s.height());
        assertEquals(new View(0, 0, 0, 1, 0, 0), s.view());
        assertEquals(new Color3(0, 0, 0), s.background());
        assertEquals(Mode.SLICER, s.mode());
        assertEquals(Filter.TRILINEAR, s.interpolation());
        assertNull(s.step());
        assertNull(s.transferFunction());
        assertEquals(Mapping.GRAY, s.mapping());
        assertEquals(0.95, s.lmipThreshold());
        assertEquals(new IsoSettings(null, new Color3(1, 1, 1), true), s.iso());
        assertEquals(new Shading(ShadingModel.NONE, 0.1, 0.7, 0.2, 10), s.shading());
        assertEquals(Scene.builder(BASE.resolve("v.raw")).build(), s);
    }

    @Test
    void partialObjectsFillInTheirOwnDefaults() throws Exception {
        Scene s = parse("{'volume': 'v.raw', 'view': {'zoom': 2.5}, 'shading': {'model': 'blinn'},"
                + " 'iso': {'value': 7}, 'lmip': {}}");
        assertEquals(new View(0, 0, 0, 2.5, 0, 0), s.view());
        assertEquals(new Shading(ShadingModel.BLINN, 0.1, 0.7, 0.2, 10), s.shading());
        assertEquals(new IsoSettings(7.0, Color3.WHITE, true), s.iso());
        assertEquals(0.95, s.lmipThreshold());
        Scene k = parse("{'volume': 'v.raw', 'shading': {'ks': 0.5}}");
        assertEquals(new Shading(ShadingModel.NONE, 0.1, 0.7, 0.5, 10), k.shading());
    }

    @Test
    void keysTheModeDoesNotReadAreCheckedAndKept() throws Exception {
        Scene s = parse("{'volume': 'v.raw', 'mode': 'mip', 'shading': {'model': 'gooch'},"
                + " 'levoy': {'value': 5, 'radius': 2, 'opacity': 0.5, 'color': [1, 0, 0]},"
                + " 'iso': {'value': 3, 'color': [0, 1, 0], 'refine': false}}");
        assertEquals(Mode.MIP, s.mode());
        assertEquals(ShadingModel.GOOCH, s.shading().model());
        assertEquals(new LevoySettings(5, 2, 0.5, new Color3(1, 0, 0)), s.levoy());
        assertEquals(new IsoSettings(3.0, new Color3(0, 1, 0), false), s.iso());
    }

    @Test
    void volumePathsResolveAgainstTheSceneFolder(@TempDir Path dir) throws Exception {
        Path sceneFile = dir.resolve("scenes/a.json");
        Files.createDirectories(sceneFile.getParent());
        Files.writeString(sceneFile, "{\"volume\": \"../data/v.fld\"}");
        assertEquals(dir.toAbsolutePath().resolve("data/v.fld").normalize(), SceneIO.read(sceneFile).volume());
        Path absolute = dir.resolve("elsewhere/w.fld").toAbsolutePath();
        Files.writeString(sceneFile, "{\"volume\": " + JsonText.string(absolute.toString()) + "}");
        assertEquals(absolute, SceneIO.read(sceneFile).volume());
        assertEquals(Path.of("rel/v.fld"), SceneIO.read("{\"volume\": \"rel/v.fld\"}", null, "x").volume());
    }

    @Test
    void writesTheVolumeRelativeOnlyBelowTheSceneFoldersParent(@TempDir Path dir) {
        Path root = dir.toAbsolutePath();
        Path sceneFile = root.resolve("project/scenes/a.json");
        assertEquals("../data/v.fld", SceneWriter.volumePath(root.resolve("project/data/v.fld"), sceneFile));
        assertEquals("sub/v.fld", SceneWriter.volumePath(root.resolve("project/scenes/sub/v.fld"), sceneFile));
        assertEquals("v.fld", SceneWriter.volumePath(root.resolve("project/scenes/v.fld"), sceneFile));
        // beside the project folder, not below it: absolute
        Path outside = root.resolve("other/v.fld");
        assertEquals(outside.toString(), SceneWriter.volumePath(outside, sceneFile));
        assertEquals(outside.toString(), SceneWriter.volumePath(outside, null));
        // a folder whose name merely starts like the anchor is not below it
        Path lookalike = root.resolve("project2/v.fld");
        assertEquals(lookalike.toString(), SceneWriter.volumePath(lookalike, sceneFile));
    }

    @Test
    void writtenRelativeAndAbsolutePathsReadBackToTheSameVolume(@TempDir Path dir) throws Exception {
        Path sceneFile = dir.resolve("project/scenes/a.json");
        Files.createDirectories(sceneFile.getParent());
        for (Path volume : List.of(dir.resolve("project/data/v.fld"), dir.resolve("far/away/v.fld"))) {
            Scene s = Scene.builder(volume.toAbsolutePath()).build();
            SceneIO.write(s, sceneFile);
            assertEquals(s, SceneIO.read(sceneFile));
        }
    }

    /** A scene per mode with every field that mode reads set away from its default. */
    static Scene sceneFor(Mode mode) {
        TransferFunction tf = new TransferFunction(List.of(
                new ControlPoint(-12.25, new Color3(0.1, 0.2, 0.3), 0),
                new ControlPoint(1.0 / 3, new Color3(0.7, 0.35, 1.0 / 7), 0.02),
                new ControlPoint(4095, Color3.WHITE, 0.875)));
        Scene.Builder b = Scene.builder(Path.of("/data/vol/head.fld"))
                .spacing(new double[] {3.2, 3.2, 1.5})
                .image(640, 480)
                .view(new View(30.5, -20, 0.1, 1.75, 12.5, -3e-7))
                .background(new Color3(0.1, 0.2, 0.3))
                .mode(mode)
                .interpolation(Filter.TRICUBIC);
        switch (mode) {
            case SLICER -> b.mapping(Mapping.TRANSFER_FUNCTION).transferFunction(tf).slice(new Slice(SliceAxis.Y, -12.25));
            case MIP -> b.step(0.25).mapping(Mapping.TRANSFER_FUNCTION).transferFunction(tf);
            case LMIP -> b.step(0.1).lmipThreshold(0.8).window(new GrayWindow(700.5, 1300));
            case COMPOSITE -> b.step(0.5).transferFunction(tf).shading(new Shading(ShadingModel.PHONG, 0.2, 0.6, 0.3, 32));
            case ISOSURFACE -> b.step(0.3).iso(new IsoSettings(1234.5, new Color3(1, 0.5, 0), false))
                    .shading(Shading.of(ShadingModel.SCHLICK));
            case LEVOY -> b.step(1.0).levoy(new LevoySettings(900, 2.5, 0.4, new Color3(0.9, 0.6, 0.5)))
                    .shading(Shading.of(ShadingModel.BLINN));
            case KNISS -> b.kniss(new KnissSettings(1500, 300, 10, 250.5, 0.7, new Color3(1, 1, 0.9)))
                    .shading(Shading.of(ShadingModel.GOOCH));
        }
        return b.build();
    }

    @ParameterizedTest
    @EnumSource(Mode.class)
    void roundTripReadWriteReadIsExact(Mode mode, @TempDir Path dir) throws Exception {
        Scene s = sceneFor(mode);
        Path file = dir.resolve("scene.json");
        SceneIO.write(s, file);
        Scene back = SceneIO.read(file);
        assertEquals(s, back);
        SceneIO.write(back, file);
        assertEquals(back, SceneIO.read(file));
        assertEquals(SceneIO.toJson(s, file), Files.readString(file), "writing is stable");
    }

    private static Set<String> keys(String json) {
        return JsonParser.parseString(json).getAsJsonObject().keySet();
    }

    @Test
    void writesExactlyTheKeysEachModeReads() {
        Set<String> always = Set.of("volume", "spacing", "image", "view", "background", "mode", "interpolation");
        // a scene that carries every setting, switched through the modes
        Scene full = sceneFor(Mode.COMPOSITE).toBuilder().mapping(Mapping.TRANSFER_FUNCTION).lmipThreshold(0.5)
                .iso(new IsoSettings(3.0, Color3.WHITE, true)).levoy(new LevoySettings(1, 1, 1, Color3.WHITE))
                .kniss(new KnissSettings(1, 1, 0, 1, 1, Color3.WHITE)).slice(new Slice(SliceAxis.Z, 3))
                .window(new GrayWindow(100, 50)).build();
        assertModeKeys(full, Mode.SLICER, always, "transferFunction", "mapping", "slice");
        assertModeKeys(full, Mode.MIP, always, "step", "transferFunction", "mapping");
        assertModeKeys(full, Mode.LMIP, always, "step", "transferFunction", "mapping", "lmip");
        assertModeKeys(full, Mode.COMPOSITE, always, "step", "transferFunction", "shading");
        assertModeKeys(full, Mode.ISOSURFACE, always, "step", "iso", "shading");
        assertModeKeys(full, Mode.LEVOY, always, "step", "levoy", "shading");
        assertModeKeys(full, Mode.KNISS, always, "step", "kniss", "shading");
        // gray mapping reads no transfer function, but the window
        Scene gray = full.toBuilder().mapping(Mapping.GRAY).build();
        assertModeKeys(gray, Mode.SLICER, always, "mapping", "slice", "window");
        assertModeKeys(gray, Mode.MIP, always, "step", "mapping", "window");
        assertModeKeys(gray, Mode.LMIP, always, "step", "mapping", "lmip", "window");
        assertModeKeys(gray, Mode.COMPOSITE, always, "step", "transferFunction", "shading");
        // the default slice and an unset window are left out
        Scene plain = gray.toBuilder().slice(Slice.DEFAULT).window(null).build();
        assertModeKeys(plain, Mode.SLICER, always, "mapping");
    }

    private static void assertModeKeys(Scene s, Mode mode, Set<String> always, String... extra) {
        Set<String> expected = new java.util.HashSet<>(always);
        expected.addAll(List.of(extra));
        assertEquals(expected, keys(SceneIO.toJson(s.toBuilder().mode(mode).build(), null)), mode.key());
    }

    @Test
    void nullDefaultsAreLeftOut() {
        Scene s = Scene.builder(Path.of("/v.raw")).mode(Mode.ISOSURFACE).build();
        String json = SceneIO.toJson(s, null);
        assertEquals(Set.of("volume", "image", "view", "background", "mode", "interpolation", "iso", "shading"), keys(json));
        JsonObject iso = JsonParser.parseString(json).getAsJsonObject().getAsJsonObject("iso");
        assertEquals(Set.of("color", "refine"), iso.keySet());
        Scene composite = s.toBuilder().mode(Mode.COMPOSITE).build();
        assertFalse(keys(SceneIO.toJson(composite, null)).contains("transferFunction"));
    }

    @Test
    void writesTheExampleBackInItsOwnStyle() throws Exception {
        Scene s = SceneIO.read(EXAMPLE, BASE, "example.json");
        String json = SceneIO.toJson(s, BASE.resolve("example.json"));
        assertTrue(json.contains("\"volume\": \"datasets/ct_vtk_headsq_64x64x93_uint16.fld\""), json);
        assertTrue(json.contains("\"spacing\": [3.2, 3.2, 1.5]"), json);
        assertTrue(json.contains("\"image\": [512, 512]"), json);
        assertTrue(json.contains("{\"value\": 900, \"color\": [0.9, 0.6, 0.5], \"opacity\": 0.02}"), json);
        assertTrue(json.contains("\"shininess\": 10}"), json);
        assertEquals(s, SceneIO.read(json, BASE, "again.json"));
    }

    @Test
    void numbersAreShortestAndExact() {
        assertEquals("0.1", JsonText.number(0.1));
        assertEquals("1800", JsonText.number(1800));
        assertEquals("-3", JsonText.number(-3.0));
        assertEquals("1e23", JsonText.number(1e23));
        assertEquals("5e-324", JsonText.number(Double.MIN_VALUE));
        assertEquals("1e-7", JsonText.number(1e-7));
        assertEquals("0.000001", JsonText.number(1e-6));
        assertEquals("0.3333333333333333", JsonText.number(1.0 / 3));
        assertEquals("-0", JsonText.number(-0.0));
        java.util.Random random = new java.util.Random(7);
        for (int i = 0; i < 20000; i++) {
            double d = i % 2 == 0 ? Double.longBitsToDouble(random.nextLong()) : random.nextDouble() * 1000;
            if (!Double.isFinite(d)) {
                continue;
            }
            String text = JsonText.number(d);
            assertEquals(d, Double.parseDouble(text), text);
            // never more significant digits than Java's own round-tripping Double.toString
            assertTrue(significantDigits(text) <= significantDigits(Double.toString(d)), text + " vs " + d);
            // and one digit fewer does not round-trip
            int digits = significantDigits(text);
            if (digits > 1) {
                double shorter = new java.math.BigDecimal(d).round(new java.math.MathContext(digits - 1)).doubleValue();
                assertTrue(shorter != d, text);
            }
        }
    }

    private static int significantDigits(String number) {
        String mantissa = number.split("[eE]")[0].replace("-", "").replace(".", "");
        mantissa = mantissa.replaceFirst("^0+", "");
        mantissa = mantissa.replaceFirst("0+$", "");
        return Math.max(1, mantissa.length());
    }

    @Test
    void fileErrorsNameTheFile(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("broken.json");
        Files.write(file, new byte[] {'{', '"', (byte) 0xC3, (byte) 0x28, '"', ':', '1', '}'});
        SceneFormatException e = org.junit.jupiter.api.Assertions.assertThrows(SceneFormatException.class,
                () -> SceneIO.read(file));
        assertTrue(e.getMessage().startsWith(file + ": "), e.getMessage());
        assertTrue(e.getMessage().contains("UTF-8"), e.getMessage());
        Files.writeString(file, "\uFEFF{\"volume\": \"v.raw\", \"step\": -2}");
        e = org.junit.jupiter.api.Assertions.assertThrows(SceneFormatException.class, () -> SceneIO.read(file));
        assertEquals(file + ": 'step' must be > 0, got -2", e.getMessage());
    }
}
