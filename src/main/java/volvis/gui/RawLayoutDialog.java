package volvis.gui;

import java.awt.Component;
import java.awt.GridLayout;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.volume.RawLayout;
import volvis.volume.VolumeIO;
import volvis.volume.VoxelType;

/** Asks for the layout of a headerless file whose name does not give it, starting from the readers' best guess. */
public final class RawLayoutDialog {
    private RawLayoutDialog() {
    }

    /** Shows the dialog; empty when the user cancels or the numbers do not make a layout. */
    public static Optional<RawLayout> ask(Component parent, Path file) throws IOException {
        String fileName = file.getFileName().toString();
        long fileSize = Files.size(file);
        List<RawLayout> guesses = VolumeIO.guessRawLayouts(file).stream().map(volvis.volume.RankedLayout::layout).toList();
        RawLayout guess = guesses.isEmpty()
                ? new RawLayout(new int[] {2, 2, 2}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0) : guesses.get(0);
        int[] d = guess.dims();
        JSpinner x = spinner(d[0]);
        JSpinner y = spinner(d[1]);
        JSpinner z = spinner(d[2]);
        JComboBox<VoxelType> type = new JComboBox<>(VoxelType.values());
        type.setSelectedItem(guess.type());
        JComboBox<String> order = new JComboBox<>(new String[] {"little-endian", "big-endian"});
        // Boxed Longs: with primitive longs Java picks the double constructor and the value comes back a Double.
        JSpinner header = new JSpinner(new SpinnerNumberModel(Long.valueOf(guess.headerBytes()), Long.valueOf(0),
                Long.valueOf(Math.max(0L, fileSize)), Long.valueOf(1)));
        JPanel p = new JPanel(new GridLayout(0, 2, 6, 4));
        p.add(new JLabel("File size"));
        p.add(new JLabel(fileSize + " bytes"));
        p.add(new JLabel("Width (x)"));
        p.add(x);
        p.add(new JLabel("Height (y)"));
        p.add(y);
        p.add(new JLabel("Depth (z)"));
        p.add(z);
        p.add(new JLabel("Voxel type"));
        p.add(type);
        p.add(new JLabel("Byte order"));
        p.add(order);
        p.add(new JLabel("Header bytes"));
        p.add(header);
        int answer = JOptionPane.showConfirmDialog(parent, p, "Layout of " + fileName,
                JOptionPane.OK_CANCEL_OPTION, JOptionPane.QUESTION_MESSAGE);
        if (answer != JOptionPane.OK_OPTION) {
            return Optional.empty();
        }
        ByteOrder bo = order.getSelectedIndex() == 0 ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN;
        return Optional.of(new RawLayout(new int[] {(Integer) x.getValue(), (Integer) y.getValue(),
                (Integer) z.getValue()}, (VoxelType) type.getSelectedItem(), bo, ((Number) header.getValue()).longValue()));
    }

    private static JSpinner spinner(int value) {
        return new JSpinner(new SpinnerNumberModel(value, 1, 1 << 16, 1));
    }
}
