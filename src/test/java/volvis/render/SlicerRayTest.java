package volvis.render;

import volvis.scene.Color3;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.View;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.blue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.channel;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.red;
import static volvis.render.RaycastRendererFixtures.scene;

import org.junit.jupiter.api.Test;
import volvis.volume.Volume;

class SlicerRayTest {
    /** f = i + 2j + 3k: trilinear reproduces it exactly anywhere in the box. */
    private static final Volume LINEAR = bytes(9, 7, 5, (i, j, k) -> i + 2 * j + 3 * k);

    @Test
    void theSliceShowsTheValueAtThePlanePointAndBackgroundOutside() {
        for (View view : new View[] {View.DEFAULT, new View(30, -20, 15, 1.3, 0.5, -0.25), new View(90, 0, 0, 1, 0, 0)}) {
            Scene s = scene(Mode.SLICER, 33, 21).view(view).background(new Color3(0, 0, 0.8)).build();
            int[] pixels = new RaycastRenderer(LINEAR).render(s, exact());
            Camera camera = Camera.of(s, LINEAR);
            double[] centre = {4, 3, 2};
            int inside = 0;
            for (int py = 0; py < 21; py++) {
                for (int px = 0; px < 33; px++) {
                    double[] p = RaycastRendererFixtures.pixelOrigin(centre, camera.u(), camera.v(), camera.pixelSize(),
                            33, 21, view.panX(), view.panY(), px, py);
                    int argb = pixels[py * 33 + px];
                    boolean in = p[0] >= -1e-9 && p[0] <= 8 + 1e-9 && p[1] >= -1e-9 && p[1] <= 6 + 1e-9
                            && p[2] >= -1e-9 && p[2] <= 4 + 1e-9;
                    if (in) {
                        inside++;
                        double expected = (p[0] + 2 * p[1] + 3 * p[2]) / LINEAR.max();
                        assertEquals(channel(expected), red(argb), 1, view + " pixel " + px + "," + py);
                        assertEquals(red(argb), blue(argb), "gray is gray");
                    } else {
                        assertEquals(channel(0.8), blue(argb), view + " background at " + px + "," + py);
                        assertEquals(0, red(argb));
                    }
                }
            }
            assertEquals(true, inside > 50, "the plane crosses the box");
        }
    }

    @Test
    void grayMappingOfAnAllZeroVolumeIsBlackNotNaN() {
        Volume zero = bytes(3, 3, 3, (i, j, k) -> 0);
        Scene s = scene(Mode.SLICER, 5, 5).background(Color3.WHITE).view(new View(0, 0, 0, 0.5, 0, 0)).build();
        int[] pixels = new RaycastRenderer(zero).render(s, exact());
        assertEquals(0xFF000000, pixels[2 * 5 + 2]);
        assertEquals(0xFFFFFFFF, pixels[0]);
    }

    /** f = 7i + 5j + 11k on an anisotropic grid (physical f = 7x/2 + 5y/0.5 + 11z/1.5): 16-bit, exact under trilinear. */
    private static final double[] SPACING = {2, 0.5, 1.5};
    private static final Volume RAMP = RaycastRendererFixtures.shorts(6, 9, 7, (i, j, k) -> 7 * i + 5 * j + 11 * k)
            .withSpacing(SPACING);
    private static final double[] EXTENT = {10, 4, 9};
    private static final Color3 BG = new Color3(0, 0, 0.8);

    private static double ramp(double[] p) {
        return 7 * p[0] / SPACING[0] + 5 * p[1] / SPACING[1] + 11 * p[2] / SPACING[2];
    }

    /** W, U, V of a view after SCENE.md, written out here apart from Camera (no roll, no exact 90° values needed). */
    private static double[][] basis(View view) {
        double a = Math.toRadians(view.azimuth());
        double e = Math.toRadians(view.elevation());
        double r = Math.toRadians(view.roll());
        double[] w = {Math.sin(a) * Math.cos(e), Math.sin(e), Math.cos(a) * Math.cos(e)};
        double[] u0 = {Math.cos(a), 0, -Math.sin(a)};
        double[] v0 = {w[1] * u0[2] - w[2] * u0[1], w[2] * u0[0] - w[0] * u0[2], w[0] * u0[1] - w[1] * u0[0]};
        double[] u = new double[3];
        double[] v = new double[3];
        for (int i = 0; i < 3; i++) {
            u[i] = Math.cos(r) * u0[i] + Math.sin(r) * v0[i];
            v[i] = -Math.sin(r) * u0[i] + Math.cos(r) * v0[i];
        }
        return new double[][] {w, u, v};
    }

    /**
     * Renders the ramp's slicer with {@code slice} and checks every pixel against the closed form: the ramp's
     * value where the pixel's ray meets the plane (grey value / max, or through {@code window}), background
     * where it misses the box. Returns the number of pixels inside.
     */
    private static int assertSliceOfTheRamp(View view, Slice slice, GrayWindow window) {
        int w = 31;
        int h = 27;
        Scene s = scene(Mode.SLICER, w, h).view(view).background(BG).slice(slice).window(window).build();
        int[] pixels = new RaycastRenderer(RAMP).render(s, exact());
        double[][] b = basis(view);
        double diagonal = Math.sqrt(10 * 10 + 4 * 4 + 9 * 9);
        double size = diagonal / (Math.min(w, h) * view.zoom());
        double[] centre = {5, 2, 4.5};
        int inside = 0;
        for (int py = 0; py < h; py++) {
            for (int px = 0; px < w; px++) {
                double[] p = RaycastRendererFixtures.pixelOrigin(centre, b[1], b[2], size, w, h, view.panX(), view.panY(),
                        px, py);
                double[] q;
                if (slice.axis() == SliceAxis.VIEW) {
                    q = new double[] {p[0] + slice.position() * b[0][0], p[1] + slice.position() * b[0][1],
                        p[2] + slice.position() * b[0][2]};
                } else {
                    int a = slice.axis().index();
                    double t = (p[a] - slice.position()) / b[0][a]; // along -W
                    q = new double[] {p[0] - t * b[0][0], p[1] - t * b[0][1], p[2] - t * b[0][2]};
                    q[a] = slice.position();
                }
                int argb = pixels[py * w + px];
                String where = view + " " + slice + " pixel " + px + "," + py;
                double margin = 1e-9; // pixels this close to a face may go either way
                boolean in = true;
                boolean near = false;
                for (int i = 0; i < 3; i++) {
                    in &= q[i] >= 0 && q[i] <= EXTENT[i];
                    if (i != slice.axis().index()) { // an axis plane's own coordinate is exact
                        near |= Math.abs(q[i]) < margin || Math.abs(q[i] - EXTENT[i]) < margin;
                    }
                }
                if (near) {
                    continue;
                }
                if (in) {
                    inside++;
                    double value = ramp(q);
                    double grey = window == null ? value / RAMP.max()
                            : (value - (window.level() - window.width() / 2)) / window.width();
                    assertEquals(channel(grey), red(argb), 1, where);
                    assertEquals(red(argb), blue(argb), where + ": gray is gray");
                } else {
                    assertEquals(channel(0.8), blue(argb), where + ": background");
                    assertEquals(0, red(argb), where + ": background");
                }
            }
        }
        return inside;
    }

    @Test
    void anAxisPlaneShowsTheRampAtThatCoordinate() {
        View[] views = {View.DEFAULT, new View(30, -20, 15, 1.3, 0.5, -0.25), new View(-70, 35, 0, 0.9, 0, 0)};
        for (View view : views) {
            // z: the faces, a grid plane, between grid planes; seen face on or obliquely
            for (double z : new double[] {0, 3, 4.2, 9}) {
                assertTrue(assertSliceOfTheRamp(view, new Slice(SliceAxis.Z, z), null) > 20, view + " z " + z);
            }
        }
        View side = new View(90, 0, 0, 1, 0, 0); // looking along -x
        View oblique = new View(60, 10, 0, 1, 0, 0);
        for (double x : new double[] {0, 2.5, 7.7, 10}) {
            assertTrue(assertSliceOfTheRamp(side, new Slice(SliceAxis.X, x), null) > 20, "x " + x);
            assertTrue(assertSliceOfTheRamp(oblique, new Slice(SliceAxis.X, x), null) > 20, "oblique x " + x);
        }
        View top = new View(0, 90, 0, 1, 0, 0); // looking along -y
        View topOblique = new View(20, 70, 0, 1, 0, 0);
        for (double y : new double[] {0, 1.3, 4}) {
            assertTrue(assertSliceOfTheRamp(top, new Slice(SliceAxis.Y, y), null) > 20, "y " + y);
            assertTrue(assertSliceOfTheRamp(topOblique, new Slice(SliceAxis.Y, y), null) > 20, "oblique y " + y);
        }
    }

    @Test
    void anAxisPlaneOutsideTheBoxOrParallelToTheRaysShowsOnlyTheBackground() {
        int bg = 0xFF000000 | channel(0.8);
        Object[][] cases = {
            {View.DEFAULT, new Slice(SliceAxis.Z, -0.01)}, {View.DEFAULT, new Slice(SliceAxis.Z, 9.01)},
            {new View(30, -20, 15, 1, 0, 0), new Slice(SliceAxis.X, 10.5)},
            {new View(30, -20, 15, 1, 0, 0), new Slice(SliceAxis.Y, -3)},
            // rays parallel to the plane: axis z seen from the side, x from the front, y from the front
            {new View(90, 0, 0, 1, 0, 0), new Slice(SliceAxis.Z, 4.5)}, {View.DEFAULT, new Slice(SliceAxis.X, 5)},
            {View.DEFAULT, new Slice(SliceAxis.Y, 2)}, {new View(90, 0, 0, 1, 0, 0), new Slice(SliceAxis.Y, 2)},
            {new View(0, 90, 0, 1, 0, 0), new Slice(SliceAxis.Z, 4.5)},
            // the view plane moved beyond the box's bounding sphere
            {new View(30, -20, 15, 1, 0, 0), new Slice(SliceAxis.VIEW, 7.1)},
            {new View(30, -20, 15, 1, 0, 0), new Slice(SliceAxis.VIEW, -7.1)}};
        for (Object[] c : cases) {
            Scene s = scene(Mode.SLICER, 20, 20).view((View) c[0]).background(BG).slice((Slice) c[1]).build();
            int[] pixels = new RaycastRenderer(RAMP).render(s, exact());
            for (int argb : pixels) {
                assertEquals(bg, argb, c[0] + " " + c[1]);
            }
        }
    }

    @Test
    void theViewPlaneMovesTowardsTheViewerWithThePosition() {
        // looking down -z the shifted view plane is z = 4.5 + position
        for (double position : new double[] {-4, -2, 1.75, 3}) {
            assertTrue(assertSliceOfTheRamp(View.DEFAULT, new Slice(SliceAxis.VIEW, position), null) > 20);
        }
        // moved onto a face, it is the axis plane of that face, pixel for pixel
        for (double[] face : new double[][] {{-4.5, 0}, {4.5, 9}}) {
            Scene.Builder b = scene(Mode.SLICER, 31, 27).background(BG);
            int[] view = new RaycastRenderer(RAMP).render(b.slice(new Slice(SliceAxis.VIEW, face[0])).build(), exact());
            int[] axis = new RaycastRenderer(RAMP).render(b.slice(new Slice(SliceAxis.Z, face[1])).build(), exact());
            org.junit.jupiter.api.Assertions.assertArrayEquals(axis, view, "view plane at " + face[0]);
            assertTrue(java.util.Arrays.stream(view).distinct().count() > 10, "the face shows the ramp");
        }
        for (double position : new double[] {-1.5, 1.2}) {
            assertTrue(assertSliceOfTheRamp(new View(30, -20, 15, 1.3, 0.5, -0.25), new Slice(SliceAxis.VIEW, position),
                    null) > 20);
        }
    }

    @Test
    void aWindowMapsItsLowEndToBlackAndItsHighEndToWhite() {
        GrayWindow narrow = new GrayWindow(60, 30); // the ramp spans 31..106 on this plane
        assertTrue(assertSliceOfTheRamp(View.DEFAULT, new Slice(SliceAxis.Z, 4.2), narrow) > 20);
        assertTrue(assertSliceOfTheRamp(new View(30, -20, 15, 1.3, 0.5, -0.25), Slice.DEFAULT, narrow) > 20);
        Scene s = scene(Mode.SLICER, 31, 27).background(BG).slice(new Slice(SliceAxis.Z, 4.2)).window(narrow).build();
        int[] pixels = new RaycastRenderer(RAMP).render(s, exact());
        long black = java.util.Arrays.stream(pixels).filter(p -> p == 0xFF000000).count();
        long white = java.util.Arrays.stream(pixels).filter(p -> p == 0xFFFFFFFF).count();
        assertTrue(black > 5 && white > 5, "values below and above the window clamp: " + black + " black, " + white + " white");
    }

    @Test
    void mipAndLmipMapTheirValueThroughTheWindow() {
        // looking down -z the ramp (rising with z) is largest at the entry face z = 9: both modes show f(x, y, 9)
        GrayWindow window = new GrayWindow(120, 30);
        for (Mode mode : new Mode[] {Mode.MIP, Mode.LMIP}) {
            int w = 25;
            int h = 21;
            Scene s = scene(mode, w, h).background(BG).window(window).lmipThreshold(0.1).build();
            int[] pixels = new RaycastRenderer(RAMP).render(s, exact());
            double size = Math.sqrt(10 * 10 + 4 * 4 + 9 * 9) / Math.min(w, h);
            int inside = 0;
            for (int py = 0; py < h; py++) {
                for (int px = 0; px < w; px++) {
                    double x = 5 + (px + 0.5 - w / 2.0) * size;
                    double y = 2 + (h / 2.0 - py - 0.5) * size;
                    if (x < 0 || x > 10 || y < 0 || y > 4) {
                        continue;
                    }
                    inside++;
                    double grey = (ramp(new double[] {x, y, 9}) - 105) / 30;
                    assertEquals(channel(grey), red(pixels[py * w + px]), 1, mode + " pixel " + px + "," + py);
                }
            }
            assertTrue(inside > 20);
        }
    }
}
