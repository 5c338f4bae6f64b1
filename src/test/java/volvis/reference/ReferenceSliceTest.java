package volvis.reference;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.reference.ReferenceFixtures.scene;

import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.View;
import volvis.volume.Volume;

/** The reference's slice planes and gray window against closed forms on a linear ramp. */
class ReferenceSliceTest {
    /** f = 3i + 2j + 5k with spacing (1, 2, 0.5): f(x, y, z) = 3x + y + 10z, max 3·7 + 2·5 + 5·8 = 71. */
    private static final Volume RAMP = ReferenceVolumes.of("ramp", new int[] {8, 6, 9}, new double[] {1, 2, 0.5}, false,
            (i, j, k) -> 3 * i + 2 * j + 5 * k);
    private static final Color3 BG = new Color3(0.1, 0.2, 0.3);

    @Test
    void axisZFacingTheViewerShowsTheRampAtThatHeight() {
        int w = 20;
        int h = 16;
        double s = Math.sqrt(7 * 7 + 10 * 10 + 4 * 4) / h; // D / min(w, h)
        for (double z : new double[] {0, 1.3, 2.25, 4}) {
            ReferenceImage image = ReferenceRenderer.render(RAMP, scene(Mode.SLICER, w, h, View.DEFAULT).background(BG)
                    .slice(new Slice(SliceAxis.Z, z)).build());
            int inside = 0;
            for (int py = 0; py < h; py++) {
                for (int px = 0; px < w; px++) {
                    double x = 3.5 + (px + 0.5 - w / 2.0) * s;
                    double y = 5 + (h / 2.0 - py - 0.5) * s;
                    double expected = x >= 0 && x <= 7 && y >= 0 && y <= 10 ? (3 * x + y + 10 * z) / 71 : BG.r();
                    inside += expected == BG.r() ? 0 : 1;
                    assertEquals(expected, image.channel(px, py, 0), 1e-9, "z " + z + " pixel " + px + "," + py);
                }
            }
            assertTrue(inside > 50);
        }
    }

    @Test
    void obliqueRaysMeetAnAxisPlaneWhereTheLineEquationSays() {
        View view = new View(40, 25, 0, 1, 0, 0);
        ReferenceRenderer r = new ReferenceRenderer(ReferenceVoxelField.of(RAMP, volvis.volume.Filter.TRILINEAR));
        Scene sc = scene(Mode.SLICER, 18, 18, view).background(BG).slice(new Slice(SliceAxis.X, 2.5)).build();
        ReferenceImage image = r.render(sc);
        ReferenceCamera camera = r.camera(sc);
        int inside = 0;
        for (int py = 0; py < 18; py++) {
            for (int px = 0; px < 18; px++) {
                double[] p = camera.pixelPoint(px, py);
                double[] d = camera.direction();
                double t = (2.5 - p[0]) / d[0];
                double y = p[1] + t * d[1];
                double z = p[2] + t * d[2];
                boolean in = y >= 0 && y <= 10 && z >= 0 && z <= 4;
                double expected = in ? (3 * 2.5 + y + 10 * z) / 71 : BG.r();
                inside += in ? 1 : 0;
                assertEquals(expected, image.channel(px, py, 0), 1e-9, "pixel " + px + "," + py);
            }
        }
        assertTrue(inside > 30);
    }

    @Test
    void parallelRaysAndPlanesOutsideShowTheBackground() {
        Object[][] cases = {{new View(90, 0, 0, 1, 0, 0), new Slice(SliceAxis.Z, 2)}, {View.DEFAULT, new Slice(SliceAxis.Y, 5)},
            {View.DEFAULT, new Slice(SliceAxis.Z, 4.5)}, {View.DEFAULT, new Slice(SliceAxis.VIEW, 6.5)}};
        for (Object[] c : cases) {
            ReferenceImage image = ReferenceRenderer.render(RAMP, scene(Mode.SLICER, 12, 12, (View) c[0]).background(BG)
                    .slice((Slice) c[1]).build());
            for (int py = 0; py < 12; py++) {
                for (int px = 0; px < 12; px++) {
                    assertEquals(BG.g(), image.channel(px, py, 1), 0, c[1] + " pixel " + px + "," + py);
                }
            }
        }
    }

    @Test
    void theWindowClampsAndScales() {
        // the view plane moved to z = 2 + 1 = 3 looking down -z; window 45 ± 10 over values 30..71
        GrayWindow window = new GrayWindow(45, 20);
        int n = 16;
        double s = Math.sqrt(7 * 7 + 10 * 10 + 4 * 4) / n;
        for (Mode mode : new Mode[] {Mode.SLICER, Mode.MIP, Mode.LMIP}) {
            double z = mode == Mode.SLICER ? 3 : 4; // MIP and LMIP: the largest value, at the entry face z = 4
            ReferenceImage image = ReferenceRenderer.render(RAMP, scene(mode, n, n, View.DEFAULT).background(BG)
                    .slice(new Slice(SliceAxis.VIEW, 1)).window(window).lmipThreshold(0.2).build());
            int black = 0;
            int white = 0;
            for (int py = 0; py < n; py++) {
                for (int px = 0; px < n; px++) {
                    double x = 3.5 + (px + 0.5 - n / 2.0) * s;
                    double y = 5 + (n / 2.0 - py - 0.5) * s;
                    if (x < 0 || x > 7 || y < 0 || y > 10) {
                        continue;
                    }
                    double grey = Math.min(1, Math.max(0, (3 * x + y + 10 * z - 35) / 20));
                    black += grey == 0 ? 1 : 0;
                    white += grey == 1 ? 1 : 0;
                    assertEquals(grey, image.channel(px, py, 2), 1e-9, mode + " pixel " + px + "," + py);
                }
            }
            assertTrue(white > 0 && (mode != Mode.SLICER || black > 0), mode + ": both clamps reached");
        }
    }
}
