package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.Locale;
import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import javax.swing.text.DefaultFormatter;

/**
 * Number fields that keep what the user typed: every spinner commits each valid keystroke (so a value
 * typed without Enter or Tab reaches the model before focus moves or a button is pressed) and shows its
 * number plainly, the same on every system: "1351.196", never "1,351.196" or "1351,196".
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
            JFormattedTextField field = editor.getTextField();
            field.setFocusLostBehavior(JFormattedTextField.COMMIT_OR_REVERT);
            if (field.getFormatter() instanceof DefaultFormatter formatter) {
                formatter.setCommitsOnValidEdit(true);
            }
        }
        return spinner;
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
