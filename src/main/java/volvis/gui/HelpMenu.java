package volvis.gui;

import java.awt.Component;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.KeyStroke;

/** The Help menu: the keyboard and mouse controls, where the documentation is, and About. */
final class HelpMenu {
    /** The mouse gestures of the render view and the editors (the menus' shortcuts are read from the menu bar). */
    private static final String[][] MOUSE = {
        {"Left drag (view)", "Turn the volume"},
        {"Wheel (view)", "Zoom"},
        {"Right, middle or Shift+left drag (view)", "Pan"},
        {"Click (transfer function)", "Add a control point"},
        {"Drag a point (transfer function)", "Move it"},
        {"Right-click / Delete (transfer function)", "Remove the point"},
        {"Drag apex / top corner / cyan lines (2D)", "Kniss base value / radius / gradient bounds"},
        {"Drop a file on the window", "Open it (volume or .json scene)"},
    };

    private HelpMenu() {
    }

    static JMenu build(Component parent, JMenuBar bar) {
        JMenu help = new JMenu("Help");
        JMenuItem keys = new JMenuItem("Keyboard and mouse shortcuts…");
        keys.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0));
        keys.addActionListener(e -> showShortcuts(parent, bar));
        JMenuItem docs = new JMenuItem("Documentation…");
        docs.addActionListener(e -> showDocumentation(parent));
        JMenuItem about = new JMenuItem("About VolVis…");
        about.addActionListener(e -> JOptionPane.showMessageDialog(parent, aboutText(), "About VolVis",
                JOptionPane.INFORMATION_MESSAGE));
        help.add(keys);
        help.add(docs);
        help.addSeparator();
        help.add(about);
        return help;
    }

    /** Every menu item of {@code bar} that has an accelerator, as (keys, menu › item), then the mouse gestures. */
    static List<String[]> shortcuts(JMenuBar bar) {
        List<String[]> rows = new ArrayList<>();
        for (int i = 0; i < bar.getMenuCount(); i++) {
            JMenu menu = bar.getMenu(i);
            for (int j = 0; j < menu.getItemCount(); j++) {
                JMenuItem it = menu.getItem(j);
                if (it != null && it.getAccelerator() != null) {
                    rows.add(new String[] {keyText(it.getAccelerator()), menu.getText() + " › " + it.getText()});
                }
            }
        }
        for (String[] m : MOUSE) {
            rows.add(m.clone());
        }
        return rows;
    }

    private static String keyText(KeyStroke k) {
        String mods = InputEvent.getModifiersExText(k.getModifiers());
        String key = KeyEvent.getKeyText(k.getKeyCode());
        return mods.isEmpty() ? key : mods + "+" + key;
    }

    private static void showShortcuts(Component parent, JMenuBar bar) {
        List<String[]> rows = shortcuts(bar);
        JTable table = new JTable(rows.toArray(new String[0][]), new String[] {"Keys / mouse", "Does"});
        table.setEnabled(false);
        table.getColumnModel().getColumn(0).setPreferredWidth(230);
        table.getColumnModel().getColumn(1).setPreferredWidth(330);
        JScrollPane scroll = new JScrollPane(table);
        scroll.setPreferredSize(new java.awt.Dimension(580, Math.min(460, 24 + rows.size() * table.getRowHeight())));
        JOptionPane.showMessageDialog(parent, scroll, "Keyboard and mouse shortcuts", JOptionPane.PLAIN_MESSAGE);
    }

    /** The project's docs folder beside the classes or the jar (target/classes → ../../docs), if present. */
    static Path docsFolder() {
        try {
            Path code = Path.of(HelpMenu.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            for (Path p = code; p != null; p = p.getParent()) {
                if (Files.isRegularFile(p.resolve("docs").resolve("gui.md"))) {
                    return p.resolve("docs").toAbsolutePath().normalize();
                }
            }
        } catch (java.net.URISyntaxException | SecurityException | NullPointerException e) {
            return null; // no code source location: name the documents without a folder
        }
        return null;
    }

    static String documentationText() {
        Path docs = docsFolder();
        String where = docs == null ? "the docs folder of the VolVis sources" : docs.toString();
        return "The documentation lies in " + where + ":\n"
                + "  gui.md          this application: layout, controls, menus\n"
                + "  cli.md          the command line (./volvis render | info | generate | bench)\n"
                + "  scene-files.md  the scene files the application saves and opens\n"
                + "  modes.md        what each rendering mode shows\n"
                + "and the project's README.md beside that folder.";
    }

    private static void showDocumentation(Component parent) {
        JTextArea text = new JTextArea(documentationText());
        text.setEditable(false);
        text.setFont(new java.awt.Font(java.awt.Font.MONOSPACED, java.awt.Font.PLAIN, 12));
        JOptionPane.showMessageDialog(parent, text, "VolVis documentation", JOptionPane.INFORMATION_MESSAGE);
    }

    static String aboutText() {
        Package p = HelpMenu.class.getPackage();
        String version = p != null && p.getImplementationVersion() != null ? " " + p.getImplementationVersion() : "";
        return "VolVis" + version + ": a volume renderer (CPU ray caster, Swing + JOGL view).\n"
                + "Java " + System.getProperty("java.version") + ", " + Runtime.getRuntime().availableProcessors()
                + " processors, " + (Runtime.getRuntime().maxMemory() >> 20) + " MiB heap.\n"
                + "Press F1 for the shortcuts; Help › Documentation says where the manuals are.";
    }
}
