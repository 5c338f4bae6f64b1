package volvis.gui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.function.UnaryOperator;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFormattedTextField;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.scene.GrayWindow;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.View;
import volvis.volume.Volume;

/**
 * The slicer's plane (axis and position) and the gray mapping's window (level and width), shown for the modes
 * that read them. Choosing axis x, y or z also turns the view to look along that axis, so the slice is seen
 * face on; the view can be turned freely afterwards, the plane stays.
 */
public final class SlicerControls extends JPanel implements ViewerState.Listener {
    private static final long serialVersionUID = 1L;
    /** Slider positions across a range: fine enough for one voxel of a 2048-voxel axis. */
    static final int SLIDER_STEPS = 2000;

    private final ViewerState state;
    private final JPanel slicePanel = new JPanel(new GridBagLayout());
    private final JPanel windowPanel = new JPanel(new GridBagLayout());
    private final JComboBox<SliceAxis> axis = new JComboBox<>(SliceAxis.values());
    private static final String SLICE = "Slice";
    private static final String WINDOW = "Window (gray mapping)";
    private final RangeField position = new RangeField("slice position", Tooltips.text(SLICE, "position"));
    private final RangeField level = new RangeField("window level", Tooltips.text(WINDOW, "level"));
    private final RangeField width = new RangeField("window width", Tooltips.text(WINDOW, "width"), 1e-3);
    private final JButton resetWindow = new JButton("Reset");
    private boolean updating;

    public SlicerControls(ViewerState state) {
        super(new GridBagLayout());
        this.state = state;
        axis.setName("slice axis");
        axis.setToolTipText(Tooltips.text(SLICE, "axis"));
        resetWindow.setName("reset window");
        resetWindow.setToolTipText(Tooltips.text(WINDOW, "Reset"));
        row(slicePanel, 0, new JLabel("axis"), axis);
        row(slicePanel, 1, new JLabel("position"), position.spinner);
        wide(slicePanel, 2, position.slider);
        row(windowPanel, 0, new JLabel("level"), level.spinner);
        wide(windowPanel, 1, level.slider);
        row(windowPanel, 2, new JLabel("width"), width.spinner);
        wide(windowPanel, 3, width.slider);
        wide(windowPanel, 4, resetWindow);
        slicePanel.setBorder(BorderFactory.createTitledBorder(SLICE));
        windowPanel.setBorder(BorderFactory.createTitledBorder(WINDOW));
        wide(this, 0, slicePanel);
        wide(this, 1, windowPanel);
        axis.addActionListener(e -> chooseAxis((SliceAxis) axis.getSelectedItem()));
        position.onChange = (value, adjusting) -> edit(b -> b.slice(new Slice(state.scene().slice().axis(), value)),
                adjusting);
        level.onChange = (value, adjusting) -> editWindow(value, null, adjusting);
        width.onChange = (value, adjusting) -> editWindow(null, value, adjusting);
        resetWindow.addActionListener(e -> edit(b -> b.window(null), false));
        slicePanel.setVisible(false);
        windowPanel.setVisible(false);
        state.addListener(this);
    }

    /** Selects an axis as the user would in the combo box. */
    public void selectAxis(SliceAxis a) {
        axis.setSelectedItem(a);
    }

    JComboBox<SliceAxis> axisChoice() {
        return axis;
    }

    JSlider positionSlider() {
        return position.slider;
    }

    JSpinner positionField() {
        return position.spinner;
    }

    JSpinner levelField() {
        return level.spinner;
    }

    JSpinner widthField() {
        return width.spinner;
    }

    JSlider levelSlider() {
        return level.slider;
    }

    JButton resetWindowButton() {
        return resetWindow;
    }

    private void chooseAxis(SliceAxis a) {
        if (updating || !state.hasVolume() || a == state.scene().slice().axis()) {
            return;
        }
        Volume v = state.spacedVolume();
        double start = a == SliceAxis.VIEW ? 0 : v.extent(a.index()) / 2;
        edit(b -> {
            b.slice(new Slice(a, start));
            View view = state.scene().view();
            if (a != SliceAxis.VIEW) {
                b.view(facing(a, view.zoom()));
            }
            return b;
        }, false);
    }

    /** The view looking along −axis at the volume's centre: x from +x (azimuth 90), y from above, z from the front. */
    static View facing(SliceAxis a, double zoom) {
        return switch (a) {
            case X -> new View(90, 0, 0, zoom, 0, 0);
            case Y -> new View(0, 90, 0, zoom, 0, 0);
            case Z, VIEW -> new View(0, 0, 0, zoom, 0, 0);
        };
    }

    private void editWindow(Double newLevel, Double newWidth, boolean adjusting) {
        GrayWindow w = state.scene().effectiveWindow(state.spacedVolume());
        double l = newLevel != null ? newLevel : w.level();
        double wd = Math.max(newWidth != null ? newWidth : w.width(), 1e-3); // the slider's left end is not 0 wide
        edit(b -> b.window(new GrayWindow(l, wd)), adjusting);
    }

    private void edit(UnaryOperator<Scene.Builder> change, boolean adjusting) {
        if (updating || !state.hasVolume()) {
            return;
        }
        state.update(change.apply(state.scene().toBuilder()).build(), adjusting);
    }

    @Override
    public void stateChanged(ViewerState st, ViewerState.Change change, boolean interactive) {
        if (!st.hasVolume() || interactive) {
            return; // the drag's final, non-interactive change syncs the controls
        }
        updating = true;
        try {
            Scene s = st.scene();
            Volume v = st.spacedVolume();
            Mode mode = s.mode();
            slicePanel.setVisible(mode.readsSlice());
            windowPanel.setVisible(mode.readsWindow(s.mapping()));
            SliceAxis a = s.slice().axis();
            axis.setSelectedItem(a);
            double diagonal = Math.sqrt(v.extent(0) * v.extent(0) + v.extent(1) * v.extent(1) + v.extent(2) * v.extent(2));
            if (a == SliceAxis.VIEW) {
                position.setRange(-diagonal / 2, diagonal / 2, s.slice().position());
            } else {
                position.setRange(0, v.extent(a.index()), s.slice().position());
            }
            GrayWindow w = s.effectiveWindow(v);
            double top = Math.max(v.max(), 1);
            level.setRange(Math.min(v.min(), w.level()), Math.max(top, w.level()), w.level());
            width.setRange(Math.min(1, w.width()), Math.max(top, w.width()), w.width());
            resetWindow.setEnabled(s.window() != null);
        } finally {
            updating = false;
        }
        revalidate();
    }

    private static void row(JPanel p, int y, JComponent label, JComponent field) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = y;
        g.anchor = GridBagConstraints.WEST;
        g.insets = new Insets(1, 2, 1, 6);
        p.add(label, g);
        g.gridx = 1;
        g.weightx = 1;
        g.fill = GridBagConstraints.HORIZONTAL;
        p.add(field, g);
    }

    private static void wide(JPanel p, int y, JComponent c) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = y;
        g.gridwidth = 2;
        g.weightx = 1;
        g.fill = GridBagConstraints.HORIZONTAL;
        g.insets = new Insets(1, 2, 1, 2);
        p.add(c, g);
    }

    /** What a slider or field reports: the new value and whether a slider drag is still going on. */
    interface ValueListener {
        void changed(double value, boolean adjusting);
    }

    /**
     * A slider of {@link #SLIDER_STEPS} steps over [lo, hi] beside a number field, kept in step: the slider
     * reports while it is dragged, the field when a number is committed (Enter, Tab or leaving the field).
     */
    private static final class RangeField {
        final JSlider slider = new JSlider(0, SLIDER_STEPS, 0);
        final JSpinner spinner;
        ValueListener onChange;
        private double lo;
        private double hi = 1;
        private boolean syncing;

        RangeField(String name, String tip) {
            this(name, tip, -1e9);
        }

        /** {@code minimum}: the smallest number the field takes (a window's width must stay > 0). */
        RangeField(String name, String tip, double minimum) {
            spinner = new JSpinner(new SpinnerNumberModel(Math.max(0.0, minimum), minimum, 1e9, 1.0));
            slider.setName(name + " slider");
            spinner.setName(name);
            slider.setToolTipText(tip);
            spinner.setToolTipText(tip);
            spinner.setEditor(new JSpinner.NumberEditor(spinner, "0.###"));
            JFormattedTextField text = ((JSpinner.DefaultEditor) spinner.getEditor()).getTextField();
            text.setFocusLostBehavior(JFormattedTextField.COMMIT_OR_REVERT);
            text.setColumns(7);
            slider.addChangeListener(e -> {
                if (!syncing) {
                    double v = lo + (hi - lo) * slider.getValue() / SLIDER_STEPS;
                    syncing = true;
                    spinner.setValue(v);
                    syncing = false;
                    onChange.changed(v, slider.getValueIsAdjusting());
                }
            });
            spinner.addChangeListener(e -> {
                if (!syncing) {
                    double v = ((Number) spinner.getValue()).doubleValue();
                    syncing = true;
                    slider.setValue(sliderStep(v));
                    syncing = false;
                    onChange.changed(v, false);
                }
            });
        }

        /** Sets the slider's range and both controls' value without reporting a change. */
        void setRange(double low, double high, double value) {
            syncing = true;
            try {
                lo = low;
                hi = high > low ? high : low + 1;
                SpinnerNumberModel m = (SpinnerNumberModel) spinner.getModel();
                m.setStepSize(Math.max((hi - lo) / 200, 1e-3));
                spinner.setValue(value);
                slider.setValue(sliderStep(value));
            } finally {
                syncing = false;
            }
        }

        private int sliderStep(double v) {
            return (int) Math.round(Math.max(0, Math.min(1, (v - lo) / (hi - lo))) * SLIDER_STEPS);
        }
    }
}
