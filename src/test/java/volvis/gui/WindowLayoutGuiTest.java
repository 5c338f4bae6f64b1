package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** Issue 18, point 5: a small window keeps a render view of at least half its width; at 2× scale the window fits the screen. */
class WindowLayoutGuiTest {
    @Test
    void aWindowOf900By600KeepsHalfItsWidthForTheView() throws Exception {
        VolVisApplication app = GuiTestSupport.openOn(GuiTestSupport.HEAD_CT);
        try {
            runOnEdt(() -> {
                app.renderPanel().setViewSize(800, 700); // a view that wants more than half of 900 px
                app.frame().pack();
                app.frame().setLocation(0, 0);
                app.frame().setSize(1300, 850);
                app.frame().validate();
            });
            runOnEdt(() -> app.frame().setSize(900, 600));
            waitFor("the window at 900 × 600", () -> app.frame().getWidth() == 900 && app.renderPanel().isShowing());
            Thread.sleep(300); // the split's resize listener runs after the layout
            int view = onEdt(() -> app.renderPanel().getWidth());
            assertTrue(view >= 450, "the render view keeps at least half of 900 px, got " + view);
            int controls = onEdt(() -> app.tabs().getParent().getParent().getParent().getWidth());
            assertTrue(controls > 0 && view + controls <= 900, "the controls share the rest: " + controls);
            GuiTestSupport.awaitCurrentFrame(app);
            new RobotUser().screenshot(onEdt(() -> app.frame().getBounds()),
                    Path.of("target", "screenshots", "point5-900x600.png"));
        } finally {
            GuiTestSupport.close(app);
        }
    }

    @Test
    void atTwiceTheScaleTheWindowOpensInsideTheScreen() throws Exception {
        GuiTestSupport.assumeDisplay();
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Dsun.java2d.uiScale=2", "-Djava.util.prefs.userRoot=" + System.getProperty("java.util.prefs.userRoot",
                        "target/test-prefs"), "-cp", System.getProperty("java.class.path"), HiDpiProbe.class.getName()));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        assertTrue(p.waitFor(90, TimeUnit.SECONDS), "the probe finished");
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(0, p.exitValue(), out);
        int[] frame = numbers(out, "FRAME ");
        int[] usable = numbers(out, "USABLE ");
        assertTrue(frame[0] >= usable[0] && frame[1] >= usable[1] && frame[0] + frame[2] <= usable[0] + usable[2]
                && frame[1] + frame[3] <= usable[1] + usable[3], "the window lies inside the usable screen: " + out);
        assertTrue(frame[2] > 100 && frame[3] > 100, out);
    }

    private static int[] numbers(String out, String prefix) {
        for (String line : out.split("\\R")) {
            if (line.startsWith(prefix)) {
                String[] f = line.substring(prefix.length()).trim().split(" ");
                int[] n = new int[f.length];
                for (int i = 0; i < f.length; i++) {
                    n[i] = Integer.parseInt(f[i]);
                }
                return n;
            }
        }
        throw new AssertionError("no " + prefix + "line in " + out);
    }
}
