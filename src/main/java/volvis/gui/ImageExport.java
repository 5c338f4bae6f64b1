package volvis.gui;

import java.awt.Component;
import java.awt.GridLayout;
import java.util.Optional;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.scene.Scene;

/** Export of the current scene as a PNG at the view's size or a larger one, rendered headless. */
public final class ImageExport {
    private ImageExport() {
    }

    /** Asks for the image size, starting at the view's; empty when cancelled. */
    public static Optional<int[]> askSize(Component parent, int width, int height) {
        JSpinner w = NumberFields.configure(new JSpinner(new SpinnerNumberModel(width, 1, 16384, 1)));
        JSpinner h = NumberFields.configure(new JSpinner(new SpinnerNumberModel(height, 1, 16384, 1)));
        w.setName("export width");
        h.setName("export height");
        w.setToolTipText("Width of the exported PNG in pixels (1 to 16384); the framing stays the view's");
        h.setToolTipText("Height of the exported PNG in pixels (1 to 16384); the framing stays the view's");
        JPanel p = new JPanel(new GridLayout(0, 2, 6, 4));
        p.add(new JLabel("Width"));
        p.add(w);
        p.add(new JLabel("Height"));
        p.add(h);
        p.add(new JLabel("(the view is " + width + " × " + height + ")"));
        int answer = JOptionPane.showConfirmDialog(parent, p, "Export image", JOptionPane.OK_CANCEL_OPTION,
                JOptionPane.PLAIN_MESSAGE);
        NumberFields.commitAll(p);
        return answer == JOptionPane.OK_OPTION ? Optional.of(new int[] {(Integer) w.getValue(), (Integer) h.getValue()})
                : Optional.empty();
    }

    /** The scene at another image size: the same framing (pixel size scales with the shorter side). */
    public static Scene resized(Scene s, int width, int height) {
        return s.toBuilder().image(width, height).build();
    }
}
