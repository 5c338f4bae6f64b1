package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.gui.GuiTestSupport.onEdt;
import static volvis.gui.GuiTestSupport.runOnEdt;
import static volvis.gui.GuiTestSupport.waitFor;

import java.awt.Point;
import java.awt.datatransfer.DataFlavor;
import java.awt.datatransfer.Transferable;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.prefs.Preferences;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.Mode;
import volvis.scene.TransferFunctionPresets;

/** Issue 18, points 9 and 10: tooltips, editor readouts, presets, Help, remembered settings, drops, filters, quitting, recent files, saved scenes. */
class ComfortGuiTest {
    private static final Path SHOTS = Path.of("target", "screenshots");
    private VolVisApplication app;

    @TempDir
    Path dir;

    private VolVisApplication open(UserSettings settings) throws Exception {
        GuiTestSupport.assumeDisplay();
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.isRegularFile(GuiTestSupport.HEAD_CT));
        VolVisApplication a = onEdt(() -> {
            VolVisApplication x = new VolVisApplication(FrameRenderer.raycaster(), settings);
            x.frame().setVisible(true);
            return x;
        });
        runOnEdt(() -> {
            a.frame().setLocation(0, 0);
            a.frame().setSize(1100, 850);
            a.frame().validate();
        });
        onEdt(() -> a.openVolume(GuiTestSupport.HEAD_CT)).get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        return a;
    }

    @AfterEach
    void stop() throws Exception {
        runOnEdt(() -> {
            for (java.awt.Window w : java.awt.Window.getWindows()) {
                if (w instanceof JDialog d && d.isVisible()) {
                    d.dispose(); // a dialog a failed test left open would block the next test's input
                }
            }
        });
        if (app != null && onEdt(() -> app.frame().isDisplayable())) {
            GuiTestSupport.close(app);
        }
    }

    @Test
    void everyControlOfEveryTabHasATooltip() throws Exception {
        app = open(null);
        List<String> missing = onEdt(() -> {
            List<String> out = new ArrayList<>();
            for (JComponent c : Controls.all(app.tabs())) {
                if (c.getToolTipText() == null || c.getToolTipText().isBlank()) {
                    out.add(Controls.describe(c));
                }
            }
            return out;
        });
        assertTrue(missing.isEmpty(), "controls without a tooltip (add their text to Tooltips): " + missing);
        List<String> madeUp = onEdt(() -> {
            List<String> out = new ArrayList<>();
            for (JComponent c : Controls.all(app.tabs())) {
                if (!Tooltips.inTable(c.getToolTipText())) {
                    out.add(Controls.describe(c) + ": " + c.getToolTipText());
                }
            }
            return out;
        });
        assertTrue(madeUp.isEmpty(), "tooltips not from the Tooltips table: " + madeUp);
        // the slice and window controls (shown for the slicer only) are found by their section and label
        SlicerControls slicer = app.raycasterPanel().slicerControls();
        assertEquals(onEdt(slicer::positionField), Controls.spinner(slicer, "Slice", "position"));
        assertEquals(onEdt(slicer::levelField), Controls.spinner(slicer, "Window (gray mapping)", "level"));
        assertEquals(onEdt(slicer::widthField), Controls.spinner(slicer, "Window (gray mapping)", "width"));
        assertEquals(Tooltips.text("Slice", "axis"), onEdt(() -> slicer.axisChoice().getToolTipText()));
        assertEquals(Tooltips.text("Slice", "position"), onEdt(() -> slicer.positionSlider().getToolTipText()));
        assertEquals(Tooltips.text("Window (gray mapping)", "level"), onEdt(() -> slicer.levelSlider().getToolTipText()));
        assertEquals(Tooltips.text("Window (gray mapping)", "Reset"),
                onEdt(() -> slicer.resetWindowButton().getToolTipText()));
        assertTrue(Tooltips.text(null, "ka").contains("Ambient"));
        RobotUser user = new RobotUser();
        runOnEdt(() -> app.tabs().setSelectedIndex(1));
        user.moveTo(RobotUser.centre(Controls.spinner(app.raycasterPanel(), null, "step")));
        Thread.sleep(1500); // the tooltip's initial delay
        user.screenshot(onEdt(() -> app.frame().getBounds()), SHOTS.resolve("point9-tooltip.png"));
    }

    @Test
    void editorsShowTicksAndTheValueUnderTheMouse() throws Exception {
        app = open(null);
        RobotUser user = new RobotUser();
        runOnEdt(() -> app.tabs().setSelectedIndex(2));
        TransferFunctionEditor ed = app.transferFunctionPanel().editor();
        Point c = RobotUser.centre(ed);
        user.moveTo(new Point(c.x + 7, c.y - 9));
        waitFor("the 1-D readout", () -> ed.readout().startsWith("value "));
        String text = onEdt(ed::readout);
        assertFalse(text.contains(","), "plain numbers: " + text);
        double value = Double.parseDouble(text.split("\\s+")[1]);
        assertTrue(value > 1500 && value < 2500, "the middle of 0..3926 is under the mouse: " + text);
        user.screenshot(onEdt(() -> app.frame().getBounds()), SHOTS.resolve("point9-tf-readout.png"));
        // a preset applies as soon as it is picked, with the keyboard in the open list
        user.click(onEdt(() -> app.transferFunctionPanel().presets()));
        user.key(0, KeyEvent.VK_DOWN);
        user.key(0, KeyEvent.VK_ENTER);
        waitFor("the CT bone preset in the scene", () -> app.state().scene().transferFunction().equals(
                TransferFunctionPresets.CT_BONE.forRange(0, 3926)));
        runOnEdt(() -> app.tabs().setSelectedIndex(3));
        TransferFunction2DEditor ed2 = app.transferFunction2DPanel().editor();
        waitFor("the 2-D histogram", () -> ed2.histogram() != null);
        user.moveTo(RobotUser.centre(ed2));
        waitFor("the 2-D readout", () -> ed2.readout().contains("|gradient|"));
        user.screenshot(onEdt(() -> app.frame().getBounds()), SHOTS.resolve("point9-2d-readout.png"));
    }

    @Test
    void backgroundAndHelpAreAClickAway() throws Exception {
        app = open(null);
        RobotUser user = new RobotUser();
        runOnEdt(() -> app.tabs().setSelectedIndex(1));
        JComponent button = onEdt(() -> Controls.all(app.raycasterPanel()).stream()
                .filter(b -> Tooltips.text(null, "background").equals(b.getToolTipText())
                        && b instanceof ColorButton).findFirst().orElseThrow());
        user.click(button);
        waitFor("the colour chooser", () -> GuiTestSupport.visibleDialog() != null);
        JDialog chooser = onEdt(GuiTestSupport::visibleDialog);
        runOnEdt(() -> findAll(chooser, javax.swing.JColorChooser.class).get(0).setColor(new java.awt.Color(51, 102, 153)));
        user.click(onEdt(() -> Controls.button(chooser.getContentPane(), "OK")));
        waitFor("the background in the scene", () -> app.state().scene().background().equals(
                new Color3(51 / 255.0, 102 / 255.0, 153 / 255.0)));
        user.click(app.renderPanel());
        user.key(0, KeyEvent.VK_F1);
        waitFor("the shortcuts dialog", () -> GuiTestSupport.visibleDialog() != null);
        JDialog help = onEdt(GuiTestSupport::visibleDialog);
        javax.swing.JTable table = onEdt(() -> findAll(help, javax.swing.JTable.class).get(0));
        String all = onEdt(() -> {
            StringBuilder sb = new StringBuilder();
            for (int r = 0; r < table.getRowCount(); r++) {
                sb.append(table.getValueAt(r, 0)).append(" = ").append(table.getValueAt(r, 1)).append('\n');
            }
            return sb.toString();
        });
        assertTrue(all.contains("Ctrl+S = File › Save scene…") && all.contains("Ctrl+O = File › Open volume…")
                && all.contains("Wheel"), all);
        user.screenshot(onEdt(help::getBounds), SHOTS.resolve("point9-help.png"));
        user.click(onEdt(() -> Controls.button(help.getContentPane(), "OK")));
        assertTrue(HelpMenu.documentationText().contains("gui.md"));
    }

    @Test
    void settingsAreRememberedBetweenLaunches() throws Exception {
        Preferences node = Preferences.userRoot().node("volvis/test/settings-" + System.nanoTime());
        try {
            UserSettings settings = new UserSettings(node);
            app = open(settings);
            runOnEdt(() -> {
                app.raycasterPanel().selectMode(Mode.MIP);
                app.transferFunctionPanel().editor().replace(TransferFunctionPresets.RAINBOW.forRange(0, 3926));
                app.frame().setSize(1000, 800);
            });
            runOnEdt(app::quit);
            app = open(settings);
            assertEquals(Mode.MIP, onEdt(() -> app.state().scene().mode()), "the mode of the last session");
            assertEquals(TransferFunctionPresets.RAINBOW.forRange(0, 3926),
                    onEdt(() -> app.state().scene().transferFunction()), "the TF made for this volume");
            assertEquals(new java.awt.Dimension(1000, 800), settings.windowSize().orElseThrow());
            assertEquals(GuiTestSupport.HEAD_CT.toAbsolutePath().normalize().getParent(),
                    settings.lastFolder().orElseThrow());
            GuiTestSupport.close(app);
        } finally {
            node.removeNode();
        }
    }

    @Test
    void aDroppedFileOpensAndTheOpenDialogFiltersByType() throws Exception {
        app = open(null);
        Path scene = dir.resolve("dropped.json");
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.MIP));
        onEdt(() -> {
            app.saveScene(scene);
            return null;
        });
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.COMPOSITE));
        Transferable files = new Transferable() {
            @Override
            public DataFlavor[] getTransferDataFlavors() {
                return new DataFlavor[] {DataFlavor.javaFileListFlavor};
            }

            @Override
            public boolean isDataFlavorSupported(DataFlavor f) {
                return DataFlavor.javaFileListFlavor.equals(f);
            }

            @Override
            public Object getTransferData(DataFlavor f) {
                return List.of(scene.toFile());
            }
        };
        boolean taken = onEdt(() -> {
            JComponent root = app.frame().getRootPane();
            return root.getTransferHandler().importData(new TransferHandler.TransferSupport(root, files));
        });
        assertTrue(taken);
        waitFor("the dropped scene", () -> app.state().scene().mode() == Mode.MIP && app.statusText().startsWith("Loaded"));
        SwingUtilities.invokeLater(app::chooseVolume);
        waitFor("the open dialog", () -> GuiTestSupport.visibleDialog() != null
                && !findAll(GuiTestSupport.visibleDialog(), JFileChooser.class).isEmpty());
        JFileChooser fc = onEdt(() -> findAll(GuiTestSupport.visibleDialog(), JFileChooser.class).get(0));
        String filter = onEdt(() -> fc.getFileFilter().getDescription());
        for (String ext : new String[] {".fld", ".nrrd", ".nhdr", ".mhd", ".mha", ".raw", ".dat"}) {
            assertTrue(filter.contains(ext), filter);
        }
        assertTrue(onEdt(() -> fc.getFileFilter().accept(GuiTestSupport.HEAD_CT.toFile())));
        Path text = Files.writeString(dir.resolve("notes.txt"), "x");
        assertFalse(onEdt(() -> fc.getFileFilter().accept(text.toFile())));
        user().screenshot(onEdt(() -> GuiTestSupport.visibleDialog().getBounds()), SHOTS.resolve("point9-open-filter.png"));
        runOnEdt(fc::cancelSelection);
    }

    private RobotUser user() throws Exception {
        return new RobotUser();
    }

    @Test
    void quittingWithUnsavedChangesAsksFirst() throws Exception {
        app = open(null);
        RobotUser user = new RobotUser();
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.ISOSURFACE));
        assertTrue(onEdt(app::hasUnsavedChanges));
        user.click(app.renderPanel());
        user.key(KeyEvent.VK_CONTROL, KeyEvent.VK_Q);
        waitFor("the unsaved-changes prompt", () -> GuiTestSupport.visibleDialog() != null);
        JDialog ask = onEdt(GuiTestSupport::visibleDialog);
        assertTrue(onEdt(() -> GuiTestSupport.text(ask.getContentPane())).contains("changed since it was last saved"));
        user.screenshot(onEdt(ask::getBounds), SHOTS.resolve("point9-quit-prompt.png"));
        user.click(onEdt(() -> Controls.button(ask.getContentPane(), "Cancel")));
        waitFor("the prompt gone", () -> GuiTestSupport.visibleDialog() == null);
        assertTrue(onEdt(() -> app.frame().isDisplayable()), "Cancel keeps the window");
        onEdt(() -> {
            app.saveScene(dir.resolve("saved.json"));
            return null;
        });
        assertFalse(onEdt(app::hasUnsavedChanges), "saved");
        user.click(app.renderPanel());
        user.key(KeyEvent.VK_CONTROL, KeyEvent.VK_Q);
        waitFor("the window closed without a prompt", () -> !app.frame().isDisplayable());
    }

    @Test
    void recentFilesShowGoneFilesAndSavedScenesKeepEveryMode() throws Exception {
        app = open(null);
        Color3 red = new Color3(1, 0, 0);
        runOnEdt(() -> {
            app.raycasterPanel().selectMode(Mode.ISOSURFACE);
            app.state().update(app.state().scene().toBuilder().iso(new IsoSettings(900.0, red, true))
                    .spacing(new double[] {2, 2, 3}).build(), false);
            app.raycasterPanel().selectMode(Mode.COMPOSITE);
        });
        Path scene = dir.resolve("every-mode.json");
        onEdt(() -> {
            app.saveScene(scene);
            return null;
        });
        assertTrue(Files.readString(scene).contains("\"iso\""), "the iso settings are saved in composite mode");
        GuiTestSupport.close(app);
        app = open(null);
        onEdt(() -> app.openScene(scene)).get(GuiTestSupport.TIMEOUT_MS, TimeUnit.MILLISECONDS);
        String loading = onEdt(app::statusText);
        assertTrue(loading.contains("spacing 2 × 2 × 3"), "the status line gives the scene's spacing: " + loading);
        GuiTestSupport.awaitCurrentFrame(app);
        String status = onEdt(app::statusText);
        assertTrue(status.startsWith("Loaded ") && status.contains("spacing 2 × 2 × 3"),
                "and still does once the frame is on screen: " + status);
        java.awt.Container load = onEdt(() -> (java.awt.Container) app.tabs().getComponentAt(0));
        assertEquals(3.0, onEdt(() -> ((Number) Controls.spinner(load, null, "Spacing z").getValue()).doubleValue()),
                "the Load tab agrees");
        // switching mode is news of its own: the status line says what is rendered (RenderFeelGuiTest)
        runOnEdt(() -> app.raycasterPanel().selectMode(Mode.ISOSURFACE));
        assertEquals(red, onEdt(() -> app.state().scene().iso().color()), "the iso colour came back");
        assertEquals(900.0, onEdt(() -> app.state().scene().iso().value()));
        // the scene file goes; the menu shows it as missing, and picking it names the file and the problem
        Files.delete(scene);
        RobotUser user = new RobotUser();
        JMenu fileMenu = onEdt(() -> app.frame().getJMenuBar().getMenu(0));
        user.click(fileMenu);
        JMenu recent = onEdt(() -> (JMenu) java.util.Arrays.stream(fileMenu.getMenuComponents())
                .filter(c -> c instanceof JMenu m && m.getText().equals("Recent files")).findFirst().orElseThrow());
        user.click(recent);
        JMenuItem gone = onEdt(() -> (JMenuItem) java.util.Arrays.stream(recent.getMenuComponents())
                .filter(c -> c instanceof JMenuItem i && i.getText().startsWith("every-mode.json")).findFirst().orElseThrow());
        assertEquals("every-mode.json (missing)", onEdt(gone::getText));
        assertFalse(onEdt(gone::isEnabled));
        user.screenshot(onEdt(() -> app.frame().getBounds()), SHOTS.resolve("point10-recent-missing.png"));
        user.key(0, KeyEvent.VK_ESCAPE);
        user.key(0, KeyEvent.VK_ESCAPE);
        SwingUtilities.invokeLater(() -> app.openRecent(scene.toAbsolutePath().normalize()));
        waitFor("the message", () -> GuiTestSupport.visibleDialog() != null);
        JDialog d = onEdt(GuiTestSupport::visibleDialog);
        String message = onEdt(() -> GuiTestSupport.text(d.getContentPane()));
        assertTrue(message.contains("every-mode.json") && message.contains("no longer exists"), message);
        user.screenshot(onEdt(d::getBounds), SHOTS.resolve("point10-recent-gone.png"));
        user.click(onEdt(() -> Controls.button(d.getContentPane(), "OK")));
        assertFalse(onEdt(() -> app.recent().list()).contains(scene.toAbsolutePath().normalize()), "taken off the list");
    }

    private static <T> List<T> findAll(java.awt.Container c, Class<T> type) {
        List<T> out = new ArrayList<>();
        for (java.awt.Component child : c.getComponents()) {
            if (type.isInstance(child)) {
                out.add(type.cast(child));
            }
            if (child instanceof java.awt.Container inner) {
                out.addAll(findAll(inner, type));
            }
        }
        return out;
    }

}
