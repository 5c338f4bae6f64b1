package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.awaitCurrentFrame;
import static volvis.gui.GuiTestSupport.capture;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Orientation cues in the real window: the View menu names its presets by the data's axes and, for a file that
 * states the patient orientation, by the side of the patient; the axes triad in the corner follows the camera
 * (SCENE.md: at azimuth 0, elevation 0, x points right and y up; seen from +x, image right is −z).
 */
class OrientationCuesGuiTest {
    private VolVisApplication app;

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    /** A 24³ NRRD in left-posterior-superior space holding a bright ball. */
    private static Path lpsBall(Path dir) throws Exception {
        int n = 24;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 24 24 24\nencoding: raw\n"
                + "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n\n")
                .getBytes(StandardCharsets.US_ASCII));
        for (int z = 0; z < n; z++) {
            for (int y = 0; y < n; y++) {
                for (int x = 0; x < n; x++) {
                    double r = Math.sqrt((x - 11.5) * (x - 11.5) + (y - 11.5) * (y - 11.5) + (z - 11.5) * (z - 11.5));
                    out.write(r < 8 ? 200 : 0);
                }
            }
        }
        Path f = dir.resolve("ball.nrrd");
        Files.write(f, out.toByteArray());
        return f;
    }

    @Test
    void presetsAreNamedByTheDataAxesAndThePatientSides(@TempDir Path dir) throws Exception {
        app = GuiTestSupport.openOn(lpsBall(dir));
        assertEquals(List.of(
                "From +z (look along −z): superior", "From −z (look along +z): inferior",
                "From −x (look along +x): right", "From +x (look along −x): left",
                "From +y (look along −y): posterior", "From −y (look along +y): anterior"),
                onEdt(() -> app.menus().viewPresetLabels()));
        // a file that states no orientation: the data's axes only
        onEdt(() -> app.openVolume(GuiTestSupport.HEAD_CT)).get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        assertEquals("From +z (look along −z)", onEdt(() -> app.menus().viewPresetLabels().get(0)));
    }

    /** The mean position (x, y) of the triad pixels where channel {@code c} (0 r, 1 g, 2 b) clearly dominates. */
    private static double[] centroid(int[] argb, int width, int x0, int y0, int side, int c) {
        double sx = 0;
        double sy = 0;
        int n = 0;
        for (int y = y0; y < y0 + side; y++) {
            for (int x = x0; x < x0 + side; x++) {
                int p = argb[y * width + x];
                int[] ch = {p >> 16 & 0xFF, p >> 8 & 0xFF, p & 0xFF};
                if (ch[c] > 120 && ch[c] > 2 * ch[(c + 1) % 3] && ch[c] > 2 * ch[(c + 2) % 3]) {
                    sx += x - x0;
                    sy += y - y0;
                    n++;
                }
            }
        }
        return n == 0 ? new double[] {Double.NaN, Double.NaN, 0} : new double[] {sx / n, sy / n, n};
    }

    @Test
    void theTriadFollowsTheCamera(@TempDir Path dir) throws Exception {
        app = GuiTestSupport.openOn(lpsBall(dir));
        runOnEdt(() -> app.renderPanel().setShowBoundingBox(false));
        Frame f = awaitCurrentFrame(app);
        int side = AxesTriad.SIDE;
        int x0 = 4;
        int y0 = f.height() - side - 4;
        double mid = side / 2.0;
        int[] front = capture(app);
        double[] red = centroid(front, f.width(), x0, y0, side, 0);
        double[] green = centroid(front, f.width(), x0, y0, side, 1);
        assertTrue(red[0] > mid + 8 && Math.abs(red[1] - mid) < 8, "x points right: red at " + red[0] + ", " + red[1]);
        assertTrue(green[1] < mid - 8 && Math.abs(green[0] - mid) < 8, "y points up: green at " + green[0] + ", " + green[1]);
        RenderFeelGuiTest.screenshot(app, "axes-triad-front.png");
        // Ctrl+4, a real key press: the view from +x, where image right is -z
        runOnEdt(() -> app.frame().toFront());
        Robot robot = new Robot();
        robot.keyPress(KeyEvent.VK_CONTROL);
        robot.keyPress(KeyEvent.VK_4);
        robot.keyRelease(KeyEvent.VK_4);
        robot.keyRelease(KeyEvent.VK_CONTROL);
        waitFor("the view from +x", () -> app.state().scene().view().azimuth() == 90);
        Frame g = awaitCurrentFrame(app);
        int[] fromX = capture(app);
        double[] blue = centroid(fromX, g.width(), x0, y0, side, 2);
        double[] green2 = centroid(fromX, g.width(), x0, y0, side, 1);
        assertTrue(blue[0] < mid - 8, "z points left seen from +x: blue at " + blue[0]);
        assertTrue(green2[1] < mid - 8, "y still up: green at " + green2[1]);
        RenderFeelGuiTest.screenshot(app, "axes-triad-from-plus-x.png");
    }
}
