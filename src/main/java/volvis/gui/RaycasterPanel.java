package volvis.gui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.GridLayout;
import java.awt.Insets;
import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import java.util.function.UnaryOperator;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.scene.IsoSettings;
import volvis.scene.Mapping;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.volume.Filter;
import volvis.volume.Volume;

/** The Raycaster tab: mode, shading, interpolation, step, iso surface, LMIP, mapping and interactive settings. */
public final class RaycasterPanel extends JPanel implements ViewerState.Listener {
    private static final long serialVersionUID = 1L;

    private final ViewerState state;
    private final InteractiveSettings interactive;
    private final Map<Mode, JRadioButton> modes = new EnumMap<>(Mode.class);
    private final JComboBox<ShadingModel> shadingModel = new JComboBox<>(ShadingModel.values());
    private final JSpinner ka = spinner(0.1, 0, 10, 0.05);
    private final JSpinner kd = spinner(0.7, 0, 10, 0.05);
    private final JSpinner ks = spinner(0.2, 0, 10, 0.05);
    private final JSpinner shininess = spinner(10, 0.1, 1000, 1);
    private final JComboBox<Filter> interpolation = new JComboBox<>(Filter.values());
    private final JCheckBox autoStep = new JCheckBox("smallest spacing", true);
    private final JSpinner step = spinner(1, 0.01, 100, 0.1);
    private final JSpinner isoValue = spinner(0, 0, 65535, 1);
    private final ColorButton isoColor;
    private final ColorButton background;
    private final JCheckBox bisection = new JCheckBox("bisection refinement", true);
    private final JSpinner lmipThreshold = spinner(0.95, 0, 1, 0.01);
    private final JRadioButton gray = new JRadioButton("gray");
    private final JRadioButton mappedTf = new JRadioButton("transfer function");
    private final JCheckBox interactiveOn = new JCheckBox("interactive frames while dragging", true);
    private final JSpinner stepMultiplier = spinner(InteractiveSettings.DEFAULT_STEP_MULTIPLIER, 1, 16, 0.5);
    private final JSpinner blockSize = new JSpinner(new SpinnerNumberModel(3, 1, 16, 1));
    private final JCheckBox adaptive = new JCheckBox("adapt block to target", true);
    private final JSpinner targetMillis = spinner(InteractiveSettings.DEFAULT_TARGET_MILLIS, 5, 1000, 5);
    private final JLabel timing = new JLabel("-");
    private final ModeOpening modeOpening = new ModeOpening();
    private final SlicerControls slicerControls;
    private boolean updating;

    public RaycasterPanel(ViewerState state, InteractiveSettings interactive) {
        super(new GridBagLayout());
        this.state = state;
        this.interactive = interactive;
        this.isoColor = new ColorButton("Iso-surface colour", c -> edit(b -> b.iso(
                new IsoSettings(state.scene().iso().value(), c, state.scene().iso().refine()))));
        this.background = new ColorButton("Background colour", c -> edit(b -> b.background(c)));
        setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        int row = 0;
        section(row++, "Mode", modeButtons());
        section(row++, "Shading", grid(new JLabel("model"), shadingModel, new JLabel("ka"), ka, new JLabel("kd"), kd,
                new JLabel("ks"), ks, new JLabel("shininess"), shininess));
        section(row++, "Sampling", grid(new JLabel("interpolation"), interpolation, new JLabel("step"), step,
                new JLabel(""), autoStep));
        section(row++, "Iso-surface", grid(new JLabel("value"), isoValue, new JLabel("colour"), isoColor,
                new JLabel(""), bisection));
        ButtonGroup mg = new ButtonGroup();
        mg.add(gray);
        mg.add(mappedTf);
        section(row++, "Slicer / MIP / LMIP", grid(new JLabel("mapping"), gray, new JLabel(""), mappedTf,
                new JLabel("LMIP threshold"), lmipThreshold));
        slicerControls = new SlicerControls(state);
        add(slicerControls, sectionConstraints(row++));
        section(row++, "Display", grid(new JLabel("background"), background));
        section(row++, "Interaction", grid(new JLabel(""), interactiveOn, new JLabel("step ×"), stepMultiplier,
                new JLabel("block k×k"), blockSize, new JLabel(""), adaptive, new JLabel("target ms"), targetMillis,
                new JLabel("last frame"), timing));
        GridBagConstraints filler = new GridBagConstraints();
        filler.gridy = row;
        filler.weighty = 1;
        add(new JLabel(), filler);
        wire();
        state.addListener(this);
    }

    private JComponent modeButtons() {
        JPanel p = new JPanel(new GridLayout(0, 2));
        ButtonGroup g = new ButtonGroup();
        for (Mode m : Mode.values()) {
            JRadioButton b = new JRadioButton(m.key());
            b.addActionListener(e -> {
                if (!updating && state.hasVolume()) {
                    state.update(modeOpening.open(state.scene(), m, state.volume()), false);
                }
            });
            g.add(b);
            modes.put(m, b);
            p.add(b);
        }
        return p;
    }

    private void wire() {
        shadingModel.addActionListener(e -> editShading());
        for (JSpinner s : new JSpinner[] {ka, kd, ks, shininess}) {
            s.addChangeListener(e -> editShading());
        }
        interpolation.addActionListener(e -> edit(b -> b.interpolation((Filter) interpolation.getSelectedItem())));
        autoStep.addActionListener(e -> editStep());
        step.addChangeListener(e -> editStep());
        isoValue.addChangeListener(e -> edit(b -> b.iso(new IsoSettings(number(isoValue),
                state.scene().iso().color(), state.scene().iso().refine()))));
        bisection.addActionListener(e -> edit(b -> b.iso(new IsoSettings(state.scene().iso().value(),
                state.scene().iso().color(), bisection.isSelected()))));
        lmipThreshold.addChangeListener(e -> edit(b -> b.lmipThreshold(number(lmipThreshold))));
        gray.addActionListener(e -> edit(b -> b.mapping(Mapping.GRAY)));
        mappedTf.addActionListener(e -> edit(b -> b.mapping(Mapping.TRANSFER_FUNCTION)));
        interactiveOn.addActionListener(e -> interactive.setEnabled(interactiveOn.isSelected()));
        stepMultiplier.addChangeListener(e -> interactive.setStepMultiplier(number(stepMultiplier)));
        blockSize.addChangeListener(e -> interactive.setBlockSize((Integer) blockSize.getValue()));
        adaptive.addActionListener(e -> {
            interactive.setAdaptive(adaptive.isSelected());
            targetMillis.setEnabled(adaptive.isSelected());
        });
        targetMillis.addChangeListener(e -> interactive.setTargetMillis(number(targetMillis)));
    }

    /** The slice and window controls. */
    public SlicerControls slicerControls() {
        return slicerControls;
    }

    /** Selects a mode as the radio button would. */
    public void selectMode(Mode m) {
        modes.get(m).doClick();
    }

    /** Shows the time of the last frame. */
    public void showTiming(Frame f) {
        double fps = f.millis() > 0 ? 1000.0 / f.millis() : Double.POSITIVE_INFINITY;
        timing.setText(String.format(Locale.ROOT, "%d ms (%.1f fps)%s", f.millis(), fps,
                f.interactive() ? ", interactive " + f.options().blockSize() + "×" + f.options().blockSize() : ""));
    }

    private void editShading() {
        edit(b -> b.shading(new Shading((ShadingModel) shadingModel.getSelectedItem(), number(ka), number(kd),
                number(ks), number(shininess))));
    }

    private void editStep() {
        step.setEnabled(!autoStep.isSelected());
        edit(b -> b.step(autoStep.isSelected() ? null : number(step)));
    }

    private void edit(UnaryOperator<Scene.Builder> change) {
        if (updating || !state.hasVolume()) {
            return;
        }
        try {
            state.update(change.apply(state.scene().toBuilder()).build(), false);
        } catch (IllegalArgumentException e) {
            timing.setText(e.getMessage());
        }
    }

    @Override
    public void stateChanged(ViewerState st, ViewerState.Change change, boolean dragging) {
        if (!st.hasVolume() || dragging) {
            return; // nothing here changes while dragging; the drag's final, non-interactive change syncs it
        }
        updating = true;
        try {
            Scene s = st.scene();
            Volume v = st.spacedVolume();
            modes.get(s.mode()).setSelected(true);
            shadingModel.setSelectedItem(s.shading().model());
            ka.setValue(s.shading().ka());
            kd.setValue(s.shading().kd());
            ks.setValue(s.shading().ks());
            shininess.setValue(s.shading().shininess());
            interpolation.setSelectedItem(s.interpolation());
            autoStep.setSelected(s.step() == null);
            step.setEnabled(s.step() != null);
            step.setValue(s.effectiveStep(v));
            ((SpinnerNumberModel) isoValue.getModel()).setMaximum((double) Math.max(v.max(), 1));
            isoValue.setValue(s.effectiveIsoValue(v));
            isoColor.setColor(s.iso().color());
            background.setColor(s.background());
            bisection.setSelected(s.iso().refine());
            lmipThreshold.setValue(s.lmipThreshold());
            gray.setSelected(s.mapping() == Mapping.GRAY);
            mappedTf.setSelected(s.mapping() == Mapping.TRANSFER_FUNCTION);
        } finally {
            updating = false;
        }
    }

    private void section(int row, String title, JComponent content) {
        content.setBorder(BorderFactory.createTitledBorder(title));
        add(content, sectionConstraints(row));
    }

    private static GridBagConstraints sectionConstraints(int row) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = row;
        g.fill = GridBagConstraints.HORIZONTAL;
        g.weightx = 1;
        g.insets = new Insets(2, 2, 2, 2);
        return g;
    }

    private static JPanel grid(JComponent... cells) {
        JPanel p = new JPanel(new GridLayout(0, 2, 4, 2));
        for (JComponent c : cells) {
            p.add(c);
        }
        return p;
    }

    private static JSpinner spinner(double value, double min, double max, double stepSize) {
        JSpinner s = new JSpinner(new SpinnerNumberModel(value, min, max, stepSize));
        s.setEditor(new JSpinner.NumberEditor(s, "0.####"));
        return s;
    }

    private static double number(JSpinner s) {
        return ((Number) s.getValue()).doubleValue();
    }
}
