package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextField;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;
import javax.swing.SwingUtilities;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import volvis.volume.RankedLayout;
import volvis.volume.RawLayout;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;
import volvis.volume.VoxelType;

/**
 * Asks for the layout and voxel size of a headerless file whose name does not give them. It lists the layouts
 * the file's size allows, smoothest data first ({@link VolumeIO#guessRawLayouts}), with the best one chosen;
 * picking one fills the fields, and the fields say at once whether what is typed matches the file's size. OK
 * with a layout that does not fit keeps the dialog open with what was typed. The fields are plain text that
 * is read as it stands, so a value counts whether or not Enter was pressed.
 */
public final class RawLayoutDialog {
    /** What the user chose: how to read the file, and the voxel size to give the volume. */
    public record RawImport(RawLayout layout, double[] spacing) {
        public RawImport {
            spacing = spacing.clone();
        }

        @Override
        public double[] spacing() {
            return spacing.clone();
        }
    }

    private static final java.util.regex.Pattern DECIMAL = java.util.regex.Pattern.compile(
            "[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?");
    private static final Color PROBLEM = new Color(0xB0, 0x20, 0x20);
    private static final Color FITS = new Color(0x1E, 0x7A, 0x32);

    private final Path file;
    private final long fileSize;
    private final JDialog dialog;
    private final JList<RankedLayout> candidates;
    private final JTextField width = numberField("width", 6);
    private final JTextField height = numberField("height", 6);
    private final JTextField depth = numberField("depth", 6);
    private final JComboBox<VoxelType> type = new JComboBox<>(VoxelType.values());
    private final JComboBox<String> order = new JComboBox<>(new String[] {"little-endian", "big-endian"});
    private final JTextField header = numberField("header", 8);
    private final JTextField[] spacing = {numberField("spacing x", 6), numberField("spacing y", 6), numberField("spacing z", 6)};
    private final JLabel sizeCheck = new JLabel(" ");
    private boolean filling;
    private RawImport result;

    private RawLayoutDialog(Component parent, Path file, List<RankedLayout> ranked) throws IOException {
        this.file = file;
        this.fileSize = Files.size(file);
        java.awt.Window owner = parent == null ? null : SwingUtilities.getWindowAncestor(parent);
        if (parent instanceof java.awt.Window w) {
            owner = w;
        }
        dialog = new JDialog(owner, "Layout of " + file.getFileName(), java.awt.Dialog.ModalityType.APPLICATION_MODAL);
        dialog.setName("raw layout");
        candidates = new JList<>(ranked.toArray(RankedLayout[]::new));
        candidates.setName("candidates");
        candidates.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        candidates.setVisibleRowCount(6);
        candidates.setCellRenderer(new CandidateRenderer(ranked.isEmpty() ? 0 : ranked.get(0).roughness()));
        candidates.addListSelectionListener(e -> {
            if (!filling && candidates.getSelectedValue() != null) {
                fill(candidates.getSelectedValue().layout());
            }
        });
        type.setName("type");
        type.setRenderer(new DefaultListCellRenderer() {
            @Override
            public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected,
                                                          boolean focused) {
                Object text = value instanceof VoxelType t ? t.key() : value;
                return super.getListCellRendererComponent(list, text, index, selected, focused);
            }
        });
        order.setName("byte order");
        type.addActionListener(e -> changed());
        order.addActionListener(e -> changed());
        for (JTextField f : allFields()) {
            f.getDocument().addDocumentListener(new DocumentListener() {
                @Override
                public void insertUpdate(DocumentEvent e) {
                    changed();
                }

                @Override
                public void removeUpdate(DocumentEvent e) {
                    changed();
                }

                @Override
                public void changedUpdate(DocumentEvent e) {
                    changed();
                }
            });
        }
        for (JTextField s : spacing) {
            s.setText("1");
        }
        dialog.setContentPane(content(ranked.size()));
        if (ranked.isEmpty()) {
            fill(new RawLayout(new int[] {2, 2, 2}, VoxelType.UINT8, ByteOrder.LITTLE_ENDIAN, 0));
        } else {
            candidates.setSelectedIndex(0);
        }
        changed();
        dialog.pack();
        dialog.setLocationRelativeTo(parent);
    }

    /** Shows the dialog; empty when the user cancels. */
    public static Optional<RawImport> ask(Component parent, Path file) throws IOException {
        RawLayoutDialog d = new RawLayoutDialog(parent, file, VolumeIO.guessRawLayouts(file));
        d.dialog.setVisible(true); // modal: returns once OK found a valid layout, or on Cancel
        return Optional.ofNullable(d.result);
    }

    private JPanel content(int count) {
        JPanel fields = new JPanel(new GridBagLayout());
        int row = 0;
        row = addRow(fields, row, "Width (x)", width);
        row = addRow(fields, row, "Height (y)", height);
        row = addRow(fields, row, "Depth (z)", depth);
        row = addRow(fields, row, "Voxel type", type);
        row = addRow(fields, row, "Byte order", order);
        row = addRow(fields, row, "Header bytes", header);
        JPanel spacingRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        for (JTextField s : spacing) {
            spacingRow.add(s);
        }
        addRow(fields, row, "Spacing x, y, z", spacingRow);

        JLabel intro = new JLabel("<html>" + escape(file.getFileName().toString()) + ": " + String.format(Locale.ROOT,
                "%,d", fileSize) + " bytes, no layout in its name. " + (count == 0 ? "No layout of at least 2×2×2 voxels"
                + " fits its size." : count + " layouts fit its size; the smoothest data first:") + "</html>");
        JPanel top = new JPanel(new BorderLayout(0, 6));
        top.add(intro, BorderLayout.NORTH);
        JScrollPane list = new JScrollPane(candidates);
        list.setPreferredSize(new java.awt.Dimension(380, 130));
        top.add(list, BorderLayout.CENTER);

        JButton ok = new JButton("OK");
        JButton cancel = new JButton("Cancel");
        ok.addActionListener(e -> confirm());
        cancel.addActionListener(e -> dialog.dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(ok);
        buttons.add(cancel);
        dialog.getRootPane().setDefaultButton(ok);
        dialog.getRootPane().registerKeyboardAction(e -> dialog.dispose(), KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0),
                JComponent.WHEN_IN_FOCUSED_WINDOW);

        sizeCheck.setName("size check");
        JPanel bottom = new JPanel(new BorderLayout(0, 4));
        bottom.add(sizeCheck, BorderLayout.NORTH);
        bottom.add(buttons, BorderLayout.SOUTH);

        JPanel p = new JPanel(new BorderLayout(0, 8));
        p.setBorder(BorderFactory.createEmptyBorder(10, 10, 6, 10));
        p.add(top, BorderLayout.NORTH);
        p.add(fields, BorderLayout.CENTER);
        p.add(bottom, BorderLayout.SOUTH);
        return p;
    }

    private static int addRow(JPanel grid, int row, String label, Component field) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row;
        c.insets = new Insets(2, 0, 2, 8);
        c.anchor = GridBagConstraints.WEST;
        grid.add(new JLabel(label), c);
        c.gridx = 1;
        c.weightx = 1;
        grid.add(field, c);
        return row + 1;
    }

    private void fill(RawLayout l) {
        filling = true;
        try {
            int[] d = l.dims();
            width.setText(Integer.toString(d[0]));
            height.setText(Integer.toString(d[1]));
            depth.setText(Integer.toString(d[2]));
            type.setSelectedItem(l.type());
            order.setSelectedIndex(l.byteOrder() == ByteOrder.BIG_ENDIAN ? 1 : 0);
            header.setText(Long.toString(l.headerBytes()));
        } finally {
            filling = false;
        }
        changed();
    }

    /** What is typed, as a layout and spacing; or the first problem, naming the field. */
    private record Reading(RawImport value, String problem) {
    }

    private Reading read() {
        int[] dims = new int[3];
        JTextField[] sides = {width, height, depth};
        for (int i = 0; i < 3; i++) {
            String t = sides[i].getText().trim();
            try {
                dims[i] = Integer.parseInt(t);
            } catch (NumberFormatException e) {
                return problem(sides[i].getName() + ": '" + t + "' is not a whole number of voxels");
            }
            if (dims[i] < 1 || dims[i] > 65535) {
                return problem(sides[i].getName() + ": expected 1 to 65535 voxels, got " + dims[i]);
            }
        }
        long offset;
        try {
            offset = Long.parseLong(header.getText().trim());
        } catch (NumberFormatException e) {
            return problem("header: '" + header.getText().trim() + "' is not a whole number of bytes");
        }
        if (offset < 0) {
            return problem("header: expected 0 or more bytes, got " + offset);
        }
        double[] s = new double[3];
        for (int i = 0; i < 3; i++) {
            String t = spacing[i].getText().trim();
            if (!DECIMAL.matcher(t).matches()) {
                return problem(spacing[i].getName() + ": '" + t + "' is not a decimal number");
            }
            s[i] = Double.parseDouble(t);
            String why = Volume.spacingProblem(s[i]);
            if (why != null) {
                return problem(spacing[i].getName() + ": " + why);
            }
        }
        VoxelType t = (VoxelType) type.getSelectedItem();
        ByteOrder o = order.getSelectedIndex() == 1 ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        RawLayout layout;
        try {
            layout = new RawLayout(dims, t, o, offset);
        } catch (IllegalArgumentException e) {
            return problem(e.getMessage());
        }
        long expected = offset + layout.payloadBytes();
        if (expected != fileSize) {
            long gap = expected - fileSize;
            return problem(String.format(Locale.ROOT, "%d × %d × %d %s%s needs %,d bytes; the file has %,d (%,d %s)",
                    dims[0], dims[1], dims[2], t.key(), offset > 0 ? " after " + offset + " header bytes" : "", expected,
                    fileSize, Math.abs(gap), gap > 0 ? "too many" : "too few"));
        }
        return new Reading(new RawImport(layout, s), null);
    }

    private static Reading problem(String message) {
        return new Reading(null, message);
    }

    /** After every keystroke or choice: the size check, the byte order's relevance, the matching candidate. */
    private void changed() {
        if (filling) {
            return;
        }
        order.setEnabled(type.getSelectedItem() == VoxelType.UINT16);
        Reading r = read();
        if (r.problem() == null) {
            sizeCheck.setForeground(FITS);
            sizeCheck.setText(String.format(Locale.ROOT, "Matches the file size: %,d bytes", fileSize));
            selectCandidate(r.value().layout());
        } else {
            sizeCheck.setForeground(PROBLEM);
            sizeCheck.setText("<html>" + escape(r.problem()) + "</html>");
            filling = true;
            candidates.clearSelection();
            filling = false;
        }
    }

    private void selectCandidate(RawLayout l) {
        filling = true;
        try {
            for (int i = 0; i < candidates.getModel().getSize(); i++) {
                if (candidates.getModel().getElementAt(i).layout().equals(l)) {
                    candidates.setSelectedIndex(i);
                    candidates.ensureIndexIsVisible(i);
                    return;
                }
            }
            candidates.clearSelection();
        } finally {
            filling = false;
        }
    }

    private void confirm() {
        Reading r = read();
        if (r.problem() != null) {
            sizeCheck.setForeground(PROBLEM);
            sizeCheck.setText("<html><b>Not read:</b> " + escape(r.problem()) + "</html>");
            java.awt.Toolkit.getDefaultToolkit().beep();
            return; // stays open with what was typed
        }
        result = r.value();
        dialog.dispose();
    }

    private List<JTextField> allFields() {
        return Arrays.asList(width, height, depth, header, spacing[0], spacing[1], spacing[2]);
    }

    private static JTextField numberField(String name, int columns) {
        JTextField f = new JTextField(columns);
        f.setName(name);
        f.setHorizontalAlignment(JTextField.RIGHT);
        return f;
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    /** A candidate as a line of the list: dims, type, byte order, header, and how much rougher than the best. */
    private static final class CandidateRenderer extends DefaultListCellRenderer {
        private final double best;

        CandidateRenderer(double best) {
            this.best = best;
        }

        @Override
        public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected,
                                                      boolean focused) {
            RankedLayout r = (RankedLayout) value;
            RawLayout l = r.layout();
            int[] d = l.dims();
            String text = d[0] + " × " + d[1] + " × " + d[2] + "   " + l.type().key()
                    + (l.type() == VoxelType.UINT16 ? (l.byteOrder() == ByteOrder.BIG_ENDIAN ? " big-endian" : " little-endian") : "")
                    + (l.headerBytes() > 0 ? "   after " + l.headerBytes() + " header bytes" : "")
                    + (index == 0 ? "   best guess" : best > 0 ? String.format(Locale.ROOT, "   %.2f× as rough", r.roughness() / best) : "");
            return super.getListCellRendererComponent(list, text, index, selected, focused);
        }
    }
}
