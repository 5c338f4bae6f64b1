package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.awaitCurrentFrame;
import static volvis.gui.GuiTestSupport.capture;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;

import java.nio.file.Path;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import volvis.scene.Scene;
import volvis.scene.View;
import volvis.volume.Volume;

/**
 * The JOGL view on its own: it must show a frame pixel for pixel, and draw the box where the
 * camera puts the corners. The frames here come from a test-only pattern, not from the renderer.
 */
class RenderViewDisplayTest {
    private VolVisApplication app;

    /** A deterministic pattern that depends on the scene's size and view, so stale frames are caught. */
    private static int[] pattern(Scene s) {
        int[] px = new int[s.width() * s.height()];
        int seed = (int) (s.view().azimuth() * 7 + s.view().elevation() * 13);
        for (int y = 0; y < s.height(); y++) {
            for (int x = 0; x < s.width(); x++) {
                int r = (x * 5 + seed) & 0xFF;
                int g = (y * 3) & 0xFF;
                int b = ((x ^ y) + seed) & 0xFF;
                px[y * s.width() + x] = 0xFF000000 | r << 16 | g << 8 | b;
            }
        }
        return px;
    }

    @BeforeEach
    void start() throws Exception {
        GuiTestSupport.assumeDisplay();
        app = onEdt(() -> {
            VolVisApplication a = new VolVisApplication((r, s, o, c) -> pattern(s));
            a.frame().setVisible(true);
            return a;
        });
        Volume cube = Volume.ofBytes("cube", new int[] {8, 8, 8}, new double[] {1, 1, 2}, new byte[512]);
        runOnEdt(() -> {
            app.renderPanel().setShowAxes(false); // the axes triad has its own test
            app.state().setVolume(cube, Path.of("cube.raw"), "raw", Scene.builder(Path.of("cube.raw")).build());
            app.renderPanel().followViewSize();
        });
    }

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    @Test
    void viewShowsTheFrameExactly() throws Exception {
        runOnEdt(() -> app.renderPanel().setShowBoundingBox(false));
        Frame f = awaitCurrentFrame(app);
        int[] seen = capture(app);
        assertEquals(f.width() * f.height(), seen.length, "the frame is rendered at the view's size");
        assertArrayEquals(pattern(f.scene()), seen);
        // a new view reaches the screen too
        runOnEdt(() -> app.state().update(app.state().scene().toBuilder().view(new View(30, 10, 0, 1, 0, 0)).build(),
                false));
        Frame g = awaitCurrentFrame(app);
        assertArrayEquals(pattern(g.scene()), capture(app));
    }

    @Test
    void boundingBoxIsDrawnWhereTheCameraProjectsTheCorners() throws Exception {
        runOnEdt(() -> app.state().update(app.state().scene().toBuilder()
                .view(new View(35, 25, 0, 1, 0, 0)).build(), false));
        Frame f = awaitCurrentFrame(app);
        runOnEdt(() -> app.renderPanel().setShowBoundingBox(true));
        int[] seen = capture(app);
        int[] frame = f.argb();
        Volume v = f.scene().applySpacing(onEdt(() -> app.state().volume()));
        double[] ext = {v.extent(0), v.extent(1), v.extent(2)};
        OrthoCamera cam = new OrthoCamera(f.scene().view(), ext, f.width(), f.height());
        // the pixel under each edge's midpoint changed (the line is drawn over the frame) ...
        float[] e = cam.boxEdges(ext);
        int changed = 0;
        for (int i = 0; i < e.length; i += 4) {
            int x = (int) Math.floor((e[i] + e[i + 2]) / 2);
            int y = (int) Math.floor((e[i + 1] + e[i + 3]) / 2);
            int k = y * f.width() + x;
            if (seen[k] != frame[k]) {
                changed++;
            }
        }
        assertEquals(12, changed, "every edge's midpoint is covered by its line");
        // ... and far from all edges (the frame's centre projects inside the box) pixels are untouched
        double[] c = cam.project(new Vector3D(ext[0] / 2, ext[1] / 2, ext[2] / 2));
        int k = (int) c[1] * f.width() + (int) c[0];
        assertEquals(frame[k], seen[k]);
        assertTrue(cam.pixelSize() > 0);
    }
}
