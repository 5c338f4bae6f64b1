package volvis.gui;

import java.awt.Rectangle;

/** Launched in its own JVM by WindowLayoutGuiTest (with -Dsun.java2d.uiScale=2): prints the window's and the usable screen's bounds. */
public final class HiDpiProbe {
    private HiDpiProbe() {
    }

    public static void main(String[] args) throws Exception {
        VolVisApplication app = VolVisApplication.launch(args);
        Rectangle[] r = GuiTestSupport.onEdt(() -> new Rectangle[] {app.frame().getBounds(),
            WindowFit.usableBounds(app.frame())});
        System.out.println("FRAME " + r[0].x + " " + r[0].y + " " + r[0].width + " " + r[0].height);
        System.out.println("USABLE " + r[1].x + " " + r[1].y + " " + r[1].width + " " + r[1].height);
        System.out.flush();
        System.exit(0);
    }
}
