package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.scene.Mode;

/**
 * Issue 18, point 4: a number typed into any field, without Enter or Tab, counts once the user clicks elsewhere
 * or presses the dialog's button; typed with real key events into each kind of field.
 */
class NumberFieldsGuiTest {
    private VolVisApplication app;
    private RobotUser user;

    @TempDir
    Path dir;

    @BeforeEach
    void start() throws Exception {
        app = GuiTestSupport.openOn(GuiTestSupport.HEAD_CT);
        runOnEdt(() -> {
            app.frame().setLocation(0, 0);
            app.frame().setSize(1100, 850);
            app.frame().validate();
        });
        user = new RobotUser();
    }

    @AfterEach
    void stop() throws Exception {
        GuiTestSupport.close(app);
    }

    private void showTab(String title) throws Exception {
        runOnEdt(() -> app.tabs().setSelectedIndex(app.tabs().indexOfTab(title)));
    }

    @Test
    void exportSizeTypedWithoutEnterIsTheSizeExported() throws Exception {
        SwingUtilities.invokeLater(app::chooseExport);
        waitFor("the export size dialog", () -> GuiTestSupport.visibleDialog() != null);
        JDialog dialog = onEdt(GuiTestSupport::visibleDialog);
        JSpinner width = onEdt(() -> (JSpinner) Controls.all(dialog.getContentPane()).stream()
                .filter(c -> "export width".equals(c.getName())).findFirst().orElseThrow());
        user.typeInto(width, "1924");
        user.screenshot(onEdt(dialog::getBounds), Path.of("target", "screenshots", "point4-export-size.png"));
        user.click(onEdt(() -> Controls.button(dialog.getContentPane(), "OK")));
        waitFor("the file chooser", () -> {
            JDialog d = GuiTestSupport.visibleDialog();
            return d != null && d != dialog && !Controls.all(d.getContentPane()).isEmpty()
                    && findChooser(d) != null;
        });
        Path png = dir.resolve("export.png");
        runOnEdt(() -> {
            JFileChooser fc = findChooser(GuiTestSupport.visibleDialog());
            fc.setSelectedFile(png.toFile());
            fc.approveSelection();
        });
        waitFor("the PNG", () -> Files.isRegularFile(png) && onEdtStatus().startsWith("Exported"));
        BufferedImage img = ImageIO.read(png.toFile());
        assertNotNull(img);
        assertEquals(1924, img.getWidth(), "the width typed without Enter");
    }

    private String onEdtStatus() {
        return app.statusText();
    }

    private static JFileChooser findChooser(java.awt.Container c) {
        if (c == null) {
            return null;
        }
        for (java.awt.Component child : c.getComponents()) {
            if (child instanceof JFileChooser fc) {
                return fc;
            }
            if (child instanceof java.awt.Container inner) {
                JFileChooser fc = findChooser(inner);
                if (fc != null) {
                    return fc;
                }
            }
        }
        return null;
    }

    @Test
    void raycasterSpinnersCommitWhenTheUserClicksElsewhere() throws Exception {
        showTab("Raycaster");
        JSpinner ka = Controls.spinner(app.raycasterPanel(), null, "ka");
        JSpinner kd = Controls.spinner(app.raycasterPanel(), null, "kd");
        user.typeInto(ka, "0.35");
        user.click(app.renderPanel()); // the GL view takes no focus: the press itself commits
        waitFor("ka 0.35 in the scene", () -> app.state().scene().shading().ka() == 0.35);
        user.typeInto(kd, "0.55");
        user.typeInto(Controls.spinner(app.raycasterPanel(), null, "LMIP threshold"), "0.8");
        waitFor("kd 0.55 (focus moved on)", () -> app.state().scene().shading().kd() == 0.55);
        // a click the loaded window did not take (the mode is still composite) is given again, at most twice more
        for (int attempt = 0; attempt < 3 && onEdt(() -> app.state().scene().mode()) != Mode.MIP; attempt++) {
            user.click(Controls.button(app.raycasterPanel(), "mip"));
            Thread.sleep(300);
        }
        waitFor("LMIP 0.8, committed by the press on a radio button", () -> app.state().scene().lmipThreshold() == 0.8
                && app.state().scene().mode() == Mode.MIP);
    }

    @Test
    void transferFunctionPointFieldsCommitAndShowPlainNumbers() throws Exception {
        showTab("Transfer function");
        runOnEdt(() -> app.transferFunctionPanel().editor().select(2));
        JSpinner value = Controls.spinner(app.transferFunctionPanel(), "Selected point", "value");
        JSpinner opacity = Controls.spinner(app.transferFunctionPanel(), "Selected point", "opacity");
        double lo = onEdt(() -> app.transferFunctionPanel().editor().transferFunction().points().get(1).value());
        double hi = onEdt(() -> app.transferFunctionPanel().editor().transferFunction().points().get(3).value());
        double target = Math.floor((lo + hi) / 2) + 0.5;
        String typed = AxisTicks.plain(target, 1);
        user.typeInto(value, typed);
        user.typeInto(opacity, "0.42");
        waitFor("the point's value", () -> app.state().scene().transferFunction().points().get(2).value() == target);
        user.click(Controls.button(app.transferFunctionPanel(), "log histogram"));
        waitFor("the point's opacity", () -> app.state().scene().transferFunction().points().stream()
                .anyMatch(p -> p.value() == target && p.opacity() == 0.42));
        runOnEdt(() -> app.transferFunctionPanel().editor().select(3));
        String shown = onEdt(() -> ((JSpinner.DefaultEditor) value.getEditor()).getTextField().getText());
        assertEquals(AxisTicks.plain(hi, 3), shown, "a plain number, no grouping");
    }

    @Test
    void twoDimensionalAndLoadFieldsCommitWhenTheUserMovesOn() throws Exception {
        showTab("2D transfer function");
        user.typeInto(Controls.spinner(app.transferFunction2DPanel(), null, "base value"), "1200");
        user.typeInto(Controls.spinner(app.transferFunction2DPanel(), "Levoy iso-contour (mode levoy)", "value"), "1500");
        waitFor("kniss base value 1200, mode kniss", () -> app.state().scene().kniss().value() == 1200);
        user.click(app.transferFunction2DPanel().editor());
        waitFor("levoy value 1500, mode levoy", () -> app.state().scene().levoy().value() == 1500
                && app.state().scene().mode() == Mode.LEVOY);
        showTab("Load");
        java.awt.Container load = onEdt(() -> (java.awt.Container) app.tabs().getComponentAt(0));
        user.typeInto(Controls.spinner(load, null, "Spacing x"), "2.5");
        user.key(0, KeyEvent.VK_SHIFT); // a key that is not Enter or Tab commits nothing
        user.click(app.renderPanel());
        waitFor("spacing x 2.5", () -> app.state().scene().spacing() != null && app.state().scene().spacing()[0] == 2.5);
    }
}
