package volvis.gui;

import java.awt.BorderLayout;
import java.awt.GridLayout;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingWorker;
import volvis.scene.Color3;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.volume.Volume;

/**
 * The 2D transfer function tab: the histogram editor with Kniss's triangle (mode kniss), numeric
 * fields for it, and Levoy's value / thickness / opacity / colour (mode levoy).
 */
public final class TransferFunction2DPanel extends JPanel implements ViewerState.Listener {
    private static final long serialVersionUID = 1L;

    private final ViewerState state;
    private final TransferFunction2DEditor editor;
    private final Consumer<Boolean> onBusy;
    private final JSpinner kValue = spinner();
    private final JSpinner kRadius = spinner();
    private final JSpinner kGradMin = spinner();
    private final JSpinner kGradMax = spinner();
    private final JSpinner kOpacity = new JSpinner(new SpinnerNumberModel(0.5, 0.0, 1.0, 0.01));
    private final ColorButton kColor;
    private final JSpinner lValue = spinner();
    private final JSpinner lRadius = spinner();
    private final JSpinner lOpacity = new JSpinner(new SpinnerNumberModel(0.5, 0.0, 1.0, 0.01));
    private final ColorButton lColor;
    private Volume histogramOf;
    private boolean updating;

    public TransferFunction2DPanel(ViewerState state, Consumer<Boolean> onBusy) {
        super(new BorderLayout(4, 4));
        this.state = state;
        this.onBusy = onBusy;
        this.editor = new TransferFunction2DEditor(state);
        this.kColor = new ColorButton("Triangle colour", c -> editKniss(c));
        this.lColor = new ColorButton("Levoy colour", c -> editLevoy(c));
        setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        add(editor, BorderLayout.CENTER);
        JPanel kniss = grid("Kniss triangle (mode kniss)", "base value", kValue, "radius at top", kRadius,
                "gradient min", kGradMin, "gradient max", kGradMax, "opacity", kOpacity, "colour", kColor);
        JPanel levoy = grid("Levoy iso-contour (mode levoy)", "value", lValue, "thickness r", lRadius,
                "opacity", lOpacity, "colour", lColor);
        JPanel south = new JPanel(new GridLayout(1, 2, 4, 0));
        south.add(kniss);
        south.add(levoy);
        add(south, BorderLayout.SOUTH);
        for (JSpinner s : new JSpinner[] {kValue, kRadius, kGradMin, kGradMax, kOpacity}) {
            s.addChangeListener(e -> editKniss(null));
        }
        for (JSpinner s : new JSpinner[] {lValue, lRadius, lOpacity}) {
            s.addChangeListener(e -> editLevoy(null));
        }
        state.addListener(this);
    }

    public TransferFunction2DEditor editor() {
        return editor;
    }

    private static JSpinner spinner() {
        JSpinner s = new JSpinner(new SpinnerNumberModel(0.0, 0.0, 1e12, 1.0));
        s.setEditor(new JSpinner.NumberEditor(s, "0.####"));
        return s;
    }

    private static JPanel grid(String title, Object... cells) {
        JPanel p = new JPanel(new GridLayout(0, 2, 4, 2));
        p.setBorder(BorderFactory.createTitledBorder(title));
        for (Object c : cells) {
            p.add(c instanceof String s ? new JLabel(s) : (java.awt.Component) c);
        }
        return p;
    }

    private static double num(JSpinner s) {
        return ((Number) s.getValue()).doubleValue();
    }

    private void editKniss(Color3 colour) {
        if (updating || !state.hasVolume() || state.scene().kniss() == null) {
            return;
        }
        KnissSettings k = state.scene().kniss();
        double gmin = num(kGradMin);
        double gmax = Math.max(gmin, num(kGradMax));
        state.beginTfEdit();
        editor.setKniss(new KnissSettings(num(kValue), num(kRadius), gmin, gmax, num(kOpacity),
                colour != null ? colour : k.color()), false);
    }

    private void editLevoy(Color3 colour) {
        if (updating || !state.hasVolume() || state.scene().levoy() == null) {
            return;
        }
        LevoySettings l = state.scene().levoy();
        state.beginTfEdit();
        state.update(state.scene().toBuilder().levoy(new LevoySettings(num(lValue), num(lRadius), num(lOpacity),
                colour != null ? colour : l.color())).mode(volvis.scene.Mode.LEVOY).build(), false);
    }

    @Override
    public void stateChanged(ViewerState st, ViewerState.Change change, boolean interactive) {
        if (!st.hasVolume()) {
            return;
        }
        Volume v = st.spacedVolume();
        if (v != histogramOf && isShowing()) {
            computeHistogram(v);
        }
        updating = true;
        try {
            KnissSettings k = st.scene().kniss();
            if (k != null) {
                kValue.setValue(k.value());
                kRadius.setValue(k.radius());
                kGradMin.setValue(k.gradientMin());
                kGradMax.setValue(k.gradientMax());
                kOpacity.setValue(k.opacity());
                kColor.setColor(k.color());
            }
            LevoySettings l = st.scene().levoy();
            if (l != null) {
                lValue.setValue(l.value());
                lRadius.setValue(l.radius());
                lOpacity.setValue(l.opacity());
                lColor.setColor(l.color());
            }
        } finally {
            updating = false;
        }
        editor.repaint();
    }

    /** Computes the histogram of the current volume if it is not there yet (when the tab is shown). */
    public void ensureHistogram() {
        if (state.hasVolume() && state.spacedVolume() != histogramOf) {
            computeHistogram(state.spacedVolume());
        }
    }

    private void computeHistogram(Volume v) {
        histogramOf = v;
        editor.setHistogram(null);
        onBusy.accept(true);
        new SwingWorker<GradientHistogram, Void>() {
            @Override
            protected GradientHistogram doInBackground() {
                return GradientHistogram.compute(v, 256, 128);
            }

            @Override
            protected void done() {
                onBusy.accept(false);
                try {
                    if (v == histogramOf) {
                        editor.setHistogram(get());
                    }
                } catch (ExecutionException e) {
                    histogramOf = null;
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }
}
