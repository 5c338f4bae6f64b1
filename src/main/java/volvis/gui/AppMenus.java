package volvis.gui;

import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.nio.file.Path;
import javax.swing.AbstractAction;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.event.MenuEvent;
import javax.swing.event.MenuListener;

/** The menu bar: File, Edit, View and Help, with their shortcuts. */
final class AppMenus {
    private final VolVisApplication app;
    private final JMenu recentMenu = new JMenu("Recent files");
    private JMenuItem undoItem;
    private JMenuItem redoItem;
    private final java.util.Map<TrackballInteractor.Preset, JMenuItem> presetItems =
            new java.util.EnumMap<>(TrackballInteractor.Preset.class);

    AppMenus(VolVisApplication app) {
        this.app = app;
    }

    JMenuBar build() {
        int m = VolVisApplication.menuKey();
        JMenu file = new JMenu("File");
        file.add(item("Open volume…", 'O', m, app::chooseVolume));
        file.add(item("Open scene…", 'O', m | InputEvent.SHIFT_DOWN_MASK, app::chooseScene));
        file.add(item("Save scene…", 'S', m, app::chooseSaveScene));
        file.add(item("Export image…", 'E', m, app::chooseExport));
        file.add(recentMenu);
        file.addSeparator();
        file.add(item("Quit", 'Q', m, app::requestQuit));
        JMenu edit = new JMenu("Edit");
        undoItem = item("Undo transfer-function edit", 'Z', m, app::undo);
        redoItem = item("Redo transfer-function edit", 'Y', m, app::redo);
        edit.add(undoItem);
        edit.add(redoItem);
        edit.addMenuListener(new MenuListener() {
            @Override
            public void menuSelected(MenuEvent e) {
                undoItem.setEnabled(app.state().canUndo());
                redoItem.setEnabled(app.state().canRedo());
            }

            @Override
            public void menuDeselected(MenuEvent e) {
                undoItem.setEnabled(true);
                redoItem.setEnabled(true);
            }

            @Override
            public void menuCanceled(MenuEvent e) {
                menuDeselected(e);
            }
        });
        JMenu view = new JMenu("View");
        char k = '1';
        for (TrackballInteractor.Preset p : TrackballInteractor.Preset.values()) {
            JMenuItem it = item(p.label(null), k++, m, () -> app.renderPanel().interactor().applyPreset(p));
            presetItems.put(p, it);
            view.add(it);
        }
        view.add(item("Reset view", '0', m, () -> app.renderPanel().interactor().reset()));
        JCheckBoxMenuItem box = new JCheckBoxMenuItem("Bounding box", true);
        box.setAccelerator(KeyStroke.getKeyStroke(VolVisApplication.key('B'), m));
        box.addActionListener(e -> app.renderPanel().setShowBoundingBox(box.isSelected()));
        view.add(box);
        JCheckBoxMenuItem axes = new JCheckBoxMenuItem("Axes triad", true);
        axes.setAccelerator(KeyStroke.getKeyStroke(VolVisApplication.key('T'), m));
        axes.addActionListener(e -> app.renderPanel().setShowAxes(axes.isSelected()));
        view.add(axes);
        JMenuBar bar = new JMenuBar();
        bar.add(file);
        bar.add(edit);
        bar.add(view);
        bar.add(HelpMenu.build(app.frame(), bar));
        recentMenu.addMenuListener(new MenuListener() {
            @Override
            public void menuSelected(MenuEvent e) {
                refreshRecent(); // a file deleted since the last look shows as missing
            }

            @Override
            public void menuDeselected(MenuEvent e) {
            }

            @Override
            public void menuCanceled(MenuEvent e) {
            }
        });
        refreshRecent();
        return bar;
    }

    /** Names the view presets for the loaded volume's patient orientation (null: by the data's axes only). */
    void refreshViewPresets(volvis.volume.AnatomicalOrientation orientation) {
        presetItems.forEach((p, it) -> it.setText(p.label(orientation)));
    }

    /** The View menu's preset labels in menu order (for tests). */
    java.util.List<String> viewPresetLabels() {
        return presetItems.values().stream().map(JMenuItem::getText).toList();
    }

    void refreshRecent() {
        recentMenu.removeAll();
        for (Path p : app.recent().list()) {
            boolean present = java.nio.file.Files.isRegularFile(p);
            JMenuItem it = new JMenuItem(p.getFileName() + (present ? "" : " (missing)"));
            it.setToolTipText(present ? p.toString() : p + ": the file no longer exists");
            it.setEnabled(present);
            it.addActionListener(e -> app.openRecent(p));
            recentMenu.add(it);
        }
        recentMenu.setEnabled(recentMenu.getItemCount() > 0);
    }

    private static JMenuItem item(String label, char key, int modifiers, Runnable action) {
        JMenuItem it = new JMenuItem(new AbstractAction(label) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                NumberFields.commitFocused(); // a number typed just before Ctrl+S or Ctrl+E counts
                action.run();
            }
        });
        it.setAccelerator(KeyStroke.getKeyStroke(VolVisApplication.key(key), modifiers));
        return it;
    }
}
