package volvis.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** SceneIO.Keys.EVERY_MODE keeps every mode's settings through a file; the default still writes the mode's keys only. */
class SceneEveryModeTest {
    @TempDir
    Path dir;

    private Scene sliceSceneHoldingEveryModesSettings() {
        return Scene.builder(dir.resolve("head.fld")).mode(Mode.SLICER).image(40, 30)
                .step(0.75)
                .transferFunction(new TransferFunction(List.of(new ControlPoint(0, Color3.BLACK, 0),
                        new ControlPoint(900, new Color3(1, 0.5, 0.25), 0.5))))
                .mapping(Mapping.GRAY)
                .lmipThreshold(0.8)
                .iso(new IsoSettings(700.0, new Color3(1, 0, 0), false))
                .levoy(new LevoySettings(600, 2.5, 0.4, new Color3(0, 1, 0)))
                .kniss(new KnissSettings(500, 90, 1, 300, 0.3, new Color3(0, 0, 1)))
                .shading(new Shading(ShadingModel.BLINN, 0.2, 0.6, 0.3, 20))
                .build();
    }

    @Test
    void everyModeWritesAndReadsBackEveryModesSettings() throws Exception {
        Scene s = sliceSceneHoldingEveryModesSettings();
        Path file = dir.resolve("scene.json");
        SceneIO.write(s, file, SceneIO.Keys.EVERY_MODE);
        Scene back = SceneIO.read(file);
        assertEquals(new Color3(1, 0, 0), back.iso().color(), "the iso colour came back");
        assertEquals(700.0, back.iso().value());
        assertFalse(back.iso().refine());
        assertEquals(new LevoySettings(600, 2.5, 0.4, new Color3(0, 1, 0)), back.levoy());
        assertEquals(new KnissSettings(500, 90, 1, 300, 0.3, new Color3(0, 0, 1)), back.kniss());
        assertEquals(new Shading(ShadingModel.BLINN, 0.2, 0.6, 0.3, 20), back.shading());
        assertEquals(0.8, back.lmipThreshold());
        assertEquals(0.75, back.step());
        assertEquals(s.transferFunction(), back.transferFunction());
        assertEquals(s, back, "the whole scene round-trips");
    }

    @Test
    void theDefaultStillWritesOnlyTheKeysTheModeReads() throws Exception {
        String json = SceneIO.toJson(sliceSceneHoldingEveryModesSettings(), dir.resolve("scene.json"));
        for (String key : new String[] {"\"iso\"", "\"levoy\"", "\"kniss\"", "\"shading\"", "\"lmip\"", "\"step\"",
            "\"transferFunction\""}) {
            assertFalse(json.contains(key), key + " is not read by the slicer with gray mapping: " + json);
        }
        assertTrue(json.contains("\"mapping\""));
    }
}
