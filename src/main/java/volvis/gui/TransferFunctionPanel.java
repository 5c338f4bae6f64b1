package volvis.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.io.IOException;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.filechooser.FileNameExtensionFilter;
import volvis.scene.ControlPoint;
import volvis.scene.TransferFunctionIO;
import volvis.scene.TransferFunctionPresets;

/** The Transfer function tab: the editor, numeric fields for the selected point, presets and files. */
public final class TransferFunctionPanel extends JPanel implements ViewerState.Listener {
    private static final long serialVersionUID = 1L;

    private final ViewerState state;
    private final TransferFunctionEditor editor;
    private final JSpinner value = new JSpinner(new SpinnerNumberModel(0.0, -1e9, 1e9, 1.0));
    private final JSpinner opacity = new JSpinner(new SpinnerNumberModel(0.0, 0.0, 1.0, 0.01));
    private final ColorButton color;
    private final JLabel which = new JLabel("no point selected");
    private final JComboBox<TransferFunctionPresets> presets = new JComboBox<>(TransferFunctionPresets.values());
    private final Consumer<String> onError;
    private boolean updating;

    public TransferFunctionPanel(ViewerState state, Consumer<String> onError) {
        super(new BorderLayout(4, 4));
        this.state = state;
        this.onError = onError;
        this.editor = new TransferFunctionEditor(state);
        this.color = new ColorButton("Control point colour", c -> {
            if (editor.selected() >= 0) {
                editor.setColor(editor.selected(), c);
            }
        });
        setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        add(editor, BorderLayout.CENTER);
        add(controls(), BorderLayout.SOUTH);
        editor.setOnSelect(i -> showSelected());
        value.addChangeListener(e -> editSelected());
        opacity.addChangeListener(e -> editSelected());
        state.addListener(this);
    }

    public TransferFunctionEditor editor() {
        return editor;
    }

    /** The preset chooser (for tests). */
    JComboBox<?> presets() {
        return presets;
    }

    private JPanel controls() {
        JPanel fields = new JPanel(new GridLayout(0, 2, 4, 2));
        fields.setBorder(BorderFactory.createTitledBorder("Selected point"));
        fields.add(which);
        fields.add(new JLabel());
        fields.add(new JLabel("value"));
        fields.add(value);
        fields.add(new JLabel("opacity"));
        fields.add(opacity);
        fields.add(new JLabel("colour"));
        fields.add(color);
        JCheckBox log = new JCheckBox("log histogram", true);
        log.addActionListener(e -> editor.setLogScale(log.isSelected()));
        // a preset applies as soon as it is picked (picking the same one again re-applies it)
        presets.addActionListener(e -> {
            if (state.hasVolume() && presets.getSelectedItem() != null) {
                editor.replace(((TransferFunctionPresets) presets.getSelectedItem()).forRange(editor.valueMin(),
                        editor.valueMax()));
            }
        });
        JButton save = new JButton("Save…");
        save.addActionListener(e -> saveFile());
        JButton load = new JButton("Load…");
        load.addActionListener(e -> loadFile());
        JPanel row1 = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        row1.add(log);
        row1.add(new JLabel("Preset"));
        row1.add(presets);
        JPanel row2 = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        row2.add(save);
        row2.add(load);
        JPanel hint = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        hint.add(new JLabel("Click adds, drag moves, right-click/Delete removes."));
        JPanel all = new JPanel(new GridLayout(0, 1));
        all.add(row1);
        all.add(row2);
        all.add(hint);
        JPanel south = new JPanel(new BorderLayout());
        south.add(fields, BorderLayout.NORTH);
        south.add(all, BorderLayout.SOUTH);
        return south;
    }

    private void saveFile() {
        if (!state.hasVolume()) {
            return;
        }
        JFileChooser fc = chooser();
        if (fc.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            java.nio.file.Path p = fc.getSelectedFile().toPath();
            if (!p.getFileName().toString().endsWith(".json")) {
                p = p.resolveSibling(p.getFileName() + ".json");
            }
            try {
                String name = p.getFileName().toString().replaceFirst("\\.json$", "");
                TransferFunctionIO.write(new TransferFunctionIO.Preset(name, editor.transferFunction()), p);
            } catch (IOException ex) {
                onError.accept(VolumeLoader.message(ex));
            }
        }
    }

    private void loadFile() {
        if (!state.hasVolume()) {
            return;
        }
        JFileChooser fc = chooser();
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            try {
                editor.replace(TransferFunctionIO.read(fc.getSelectedFile().toPath()).function());
            } catch (IOException ex) {
                onError.accept(VolumeLoader.message(ex));
            }
        }
    }

    private static JFileChooser chooser() {
        JFileChooser fc = new JFileChooser();
        fc.setFileFilter(new FileNameExtensionFilter("Transfer function (JSON)", "json"));
        return fc;
    }

    private void editSelected() {
        int i = editor.selected();
        if (updating || i < 0 || !state.hasVolume()) {
            return;
        }
        state.beginTfEdit();
        editor.movePoint(i, ((Number) value.getValue()).doubleValue(), ((Number) opacity.getValue()).doubleValue(),
                false);
    }

    private void showSelected() {
        updating = true;
        try {
            int i = editor.selected();
            boolean has = state.hasVolume() && i >= 0 && i < editor.transferFunction().points().size();
            value.setEnabled(has);
            opacity.setEnabled(has);
            color.setEnabled(has);
            if (has) {
                ControlPoint p = editor.transferFunction().points().get(i);
                which.setText("point " + (i + 1) + " of " + editor.transferFunction().points().size());
                value.setValue(p.value());
                opacity.setValue(p.opacity());
                color.setColor(p.color());
            } else {
                which.setText("no point selected");
            }
        } finally {
            updating = false;
        }
    }

    @Override
    public void stateChanged(ViewerState st, ViewerState.Change change, boolean interactive) {
        if (change == ViewerState.Change.VOLUME) {
            editor.select(-1);
        }
        showSelected();
        editor.repaint();
    }
}
