package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.View;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * A drag frame made with the application's interactive settings must look like a lower-resolution rendering of
 * the same scene: no pixel may be far darker than the darkest pixel of the full frame within the block's reach
 * (a pixel is interpolated from the rays of the blocks around it, all at most k pixels away).
 */
class InteractiveFrameFidelityTest {
    private static final int SIDE = 200;
    /** Far darker: a fifth of the range in mean channel level; the skipped shells measured 78 to 125. */
    private static final int FAR_DARKER = 48;

    @ParameterizedTest
    @ValueSource(strings = {"isosurface", "levoy", "composite"})
    void dragFramesOfARealCtAreNeverFarDarkerThanTheFullFrameNearby(String modeKey) throws Exception {
        Path file = GuiTestSupport.HEAD_CT;
        Assumptions.assumeTrue(Files.isRegularFile(file), "shared datasets not present");
        Volume v = VolumeIO.read(file);
        Scene base = SceneDefaults.forVolume(v, file, null, SIDE, SIDE).toBuilder()
                .mode(Mode.fromKey(modeKey))
                .shading(Shading.of(ShadingModel.PHONG))
                .iso(new IsoSettings(1150.0, Color3.WHITE, true))
                .levoy(new LevoySettings(1150, 2.0, 0.6, new Color3(0.9, 0.8, 0.7)))
                .build();
        RaycastRenderer renderer = new RaycastRenderer(v);
        InteractiveSettings settings = new InteractiveSettings();
        settings.setAdaptive(false);
        for (View view : new View[] {new View(30, 20, 0, 1, 0, 0), new View(0, 0, 0, 1.4, 0, 0)}) {
            Scene s = base.toBuilder().view(view).build();
            int[] full = renderer.render(s, RenderOptions.full());
            for (int k = 2; k <= InteractiveSettings.MAX_ADAPTIVE_BLOCK; k++) {
                settings.setBlockSize(k);
                int[] drag = renderer.render(s, settings.options(true));
                int worst = worstDarkening(drag, full, k);
                assertTrue(worst <= FAR_DARKER, modeKey + " at " + view + ", block " + k + ": a pixel " + worst
                        + " levels darker than any full-frame pixel within " + k + " pixels");
            }
        }
    }

    /** The largest amount by which a pixel of {@code drag} is darker than every pixel of {@code full} within r. */
    private static int worstDarkening(int[] drag, int[] full, int r) {
        int worst = 0;
        for (int y = 0; y < SIDE; y++) {
            for (int x = 0; x < SIDE; x++) {
                int darkestNearby = Integer.MAX_VALUE;
                for (int yy = Math.max(0, y - r); yy <= Math.min(SIDE - 1, y + r); yy++) {
                    for (int xx = Math.max(0, x - r); xx <= Math.min(SIDE - 1, x + r); xx++) {
                        darkestNearby = Math.min(darkestNearby, level(full[yy * SIDE + xx]));
                    }
                }
                worst = Math.max(worst, darkestNearby - level(drag[y * SIDE + x]));
            }
        }
        return worst;
    }

    private static int level(int argb) {
        return ((argb >> 16 & 0xFF) + (argb >> 8 & 0xFF) + (argb & 0xFF)) / 3;
    }
}
