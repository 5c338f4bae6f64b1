package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.util.ArrayList;
import java.util.List;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.text.JTextComponent;

/** Finds the controls of a window for the tests. */
final class Controls {
    private Controls() {
    }

    /** Every control a user operates inside {@code root}: buttons, boxes, spinners, sliders, text fields, editors. */
    static List<JComponent> all(Container root) {
        List<JComponent> out = new ArrayList<>();
        collect(root, out);
        return out;
    }

    private static void collect(Container parent, List<JComponent> out) {
        for (Component c : parent.getComponents()) {
            if (c instanceof AbstractButton || c instanceof JComboBox || c instanceof JSpinner || c instanceof JSlider
                    || (c instanceof JTextComponent t && t.isEditable() && !(t.getParent() instanceof JSpinner.DefaultEditor))
                    || c instanceof TransferFunctionEditor || c instanceof TransferFunction2DEditor) {
                out.add((JComponent) c);
                if (c instanceof JSpinner || c instanceof JComboBox) {
                    continue; // their inner arrows and fields belong to them
                }
            }
            if (c instanceof Container inner) {
                collect(inner, out);
            }
        }
    }

    /** The one spinner inside {@code root} whose tooltip is the one Tooltips gives {@code section/label}. */
    static JSpinner spinner(Container root, String section, String label) {
        String tip = Tooltips.text(section, label);
        JSpinner found = null;
        for (JComponent c : all(root)) {
            if (c instanceof JSpinner s && tip != null && tip.equals(s.getToolTipText())) {
                if (found != null) {
                    throw new AssertionError("two spinners have the tooltip of " + section + "/" + label);
                }
                found = s;
            }
        }
        if (found == null) {
            throw new AssertionError("no spinner labelled " + section + "/" + label);
        }
        return found;
    }

    /** The first button inside {@code root} with this text. */
    static AbstractButton button(Container root, String text) {
        for (JComponent c : all(root)) {
            if (c instanceof AbstractButton b && text.equals(b.getText())) {
                return b;
            }
        }
        throw new AssertionError("no button " + text);
    }

    static String describe(JComponent c) {
        String text = c instanceof AbstractButton b ? b.getText() : null;
        return c.getClass().getSimpleName() + (text != null ? " \"" + text + "\"" : "") + (c.getName() != null ? " ("
                + c.getName() + ")" : "") + " in " + (c.getParent() == null ? "?" : c.getParent().getClass().getSimpleName());
    }
}
