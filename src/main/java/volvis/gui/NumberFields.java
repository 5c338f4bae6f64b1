package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.Locale;
import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import java.awt.AWTEvent;
import java.awt.KeyboardFocusManager;
import java.awt.Toolkit;
import java.awt.event.MouseEvent;

/**
 * Number fields that keep what the user typed: a number typed without Enter or Tab is committed when the
 * field loses the focus, when the mouse is pressed anywhere else (a button, the view, a menu, a dialog's
 * OK) and before a menu command runs; every spinner shows its number plainly, the same on every system:
 * "1351.196", never "1,351.196" or "1351,196". Committing as each key is typed would not do: a field whose
 * model clamps (a control point kept between its neighbours) would rewrite the text under the user's keys.
 */
public final class NumberFields {
    private NumberFields() {
    }

    /** Applies {@link #configure} to every spinner inside {@code root}, depth first; returns {@code root}. */
    public static <C extends Container> C configureAll(C root) {
        for (Component c : root.getComponents()) {
            if (c instanceof JSpinner s) {
                configure(s);
            } else if (c instanceof Container inner) {
                configureAll(inner);
            }
        }
        return root;
    }

    /** Makes one spinner plain (Locale-independent, no grouping) and committing as the user types. */
    public static JSpinner configure(JSpinner spinner) {
        if (spinner.getEditor() instanceof JSpinner.NumberEditor old) {
            String pattern = old.getFormat().toPattern().replace(",", "");
            String tooltip = spinner.getToolTipText();
            spinner.setLocale(Locale.ROOT);
            JSpinner.NumberEditor plain = new JSpinner.NumberEditor(spinner, pattern);
            DecimalFormat format = plain.getFormat();
            format.setDecimalFormatSymbols(DecimalFormatSymbols.getInstance(Locale.ROOT));
            format.setGroupingUsed(false);
            spinner.setEditor(plain);
            plain.getTextField().setValue(spinner.getValue());
            spinner.setToolTipText(tooltip);
        }
        if (spinner.getEditor() instanceof JSpinner.DefaultEditor editor) {
            editor.getTextField().setFocusLostBehavior(JFormattedTextField.COMMIT_OR_REVERT);
        }
        installCommitOnPress();
        return spinner;
    }

    private static boolean commitOnPressInstalled;

    /**
     * Once per application: a mouse press outside the field being edited commits it first (a click on the GL
     * view or a button that does not take the focus would otherwise leave the typed number uncommitted).
     */
    static synchronized void installCommitOnPress() {
        if (commitOnPressInstalled) {
            return;
        }
        commitOnPressInstalled = true;
        Toolkit.getDefaultToolkit().addAWTEventListener(e -> {
            if (e.getID() == MouseEvent.MOUSE_PRESSED && e.getSource() != focusedField()) {
                commitFocused();
            }
        }, AWTEvent.MOUSE_EVENT_MASK);
    }

    private static JFormattedTextField focusedField() {
        Component owner = KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner();
        return owner instanceof JFormattedTextField f ? f : null;
    }

    /** Commits the number being typed in the focused field, if it is a valid one (before a menu command runs). */
    public static void commitFocused() {
        JFormattedTextField f = focusedField();
        if (f != null && f.isEditValid()) {
            try {
                f.commitEdit();
            } catch (java.text.ParseException e) {
                // isEditValid said it parses; a formatter that changes its mind keeps the last value
            }
        }
    }

    /** Commits what is typed in every spinner inside {@code root} (before a dialog's values are read). */
    public static void commitAll(Container root) {
        for (Component c : root.getComponents()) {
            if (c instanceof JSpinner s && s.getEditor() instanceof JSpinner.DefaultEditor editor) {
                try {
                    editor.getTextField().commitEdit();
                } catch (java.text.ParseException e) {
                    // not a number: the spinner keeps its last valid value, which it shows again
                    editor.getTextField().setValue(s.getValue());
                }
            } else if (c instanceof Container inner) {
                commitAll(inner);
            }
        }
    }
}
