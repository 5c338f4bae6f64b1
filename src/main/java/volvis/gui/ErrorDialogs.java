package volvis.gui;

import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;

/** Turns any exception nothing else caught into a short message dialog instead of a stack trace. */
final class ErrorDialogs {
    private ErrorDialogs() {
    }

    static void install() {
        Thread.setDefaultUncaughtExceptionHandler((thread, error) -> {
            String m = error.getMessage() == null ? error.getClass().getSimpleName() : error.getMessage();
            Runnable show = () -> JOptionPane.showMessageDialog(null, "Something went wrong: " + m, "VolVis",
                    JOptionPane.ERROR_MESSAGE);
            if (SwingUtilities.isEventDispatchThread()) {
                show.run();
            } else {
                SwingUtilities.invokeLater(show);
            }
        });
    }
}
