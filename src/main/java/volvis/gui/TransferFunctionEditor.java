package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntConsumer;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import volvis.scene.Color3;
import volvis.scene.ControlPoint;
import volvis.scene.Scene;
import volvis.scene.TransferFunction;
import volvis.volume.Volume;

/**
 * The 1-D transfer-function editor: the value histogram (linear or log), the control points joined
 * by lines (x = value, y = opacity) and the colour strip. Click adds a point, drag moves it,
 * right-click or Delete removes it. Every edit goes to the model as a new scene.
 */
public final class TransferFunctionEditor extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final int STRIP = 18;
    private static final int PAD = 8;
    private static final int HIT = 6;
    /** Room below the colour strip for the value axis' labels. */
    private static final int AXIS = 14;

    private final ViewerState state;
    private boolean logScale = true;
    private int selected = -1;
    private int dragging = -1;
    private IntConsumer onSelect = i -> { };
    /** The mouse position over the plot, or null when the mouse is elsewhere. */
    private java.awt.Point hover;

    public TransferFunctionEditor(ViewerState state) {
        this.state = state;
        setPreferredSize(new Dimension(380, 240));
        setFocusable(true);
        MouseAdapter mouse = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                pressed(e);
            }

            @Override
            public void mouseMoved(MouseEvent e) {
                hover = e.getPoint();
                repaint();
            }

            @Override
            public void mouseExited(MouseEvent e) {
                hover = null;
                repaint();
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                hover = e.getPoint();
                if (dragging >= 0) {
                    movePoint(dragging, valueAt(e.getX()), opacityAt(e.getY()), true);
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (dragging >= 0) {
                    dragging = -1;
                    state.refine();
                }
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                if ((e.getKeyCode() == KeyEvent.VK_DELETE || e.getKeyCode() == KeyEvent.VK_BACK_SPACE) && selected >= 0) {
                    removePoint(selected);
                }
            }
        });
    }

    public void setOnSelect(IntConsumer listener) {
        this.onSelect = listener;
    }

    public void setLogScale(boolean log) {
        logScale = log;
        repaint();
    }

    public int selected() {
        return selected;
    }

    /** The transfer function being edited (the scene's, or the default ramp it stands for). */
    public TransferFunction transferFunction() {
        return state.scene().effectiveTransferFunction(state.spacedVolume());
    }

    public void select(int index) {
        selected = index;
        onSelect.accept(index);
        repaint();
    }

    /** Adds a point (one undo step); returns its index, or -1 where a point with that value exists. */
    public int addPoint(ControlPoint p) {
        List<ControlPoint> pts = new ArrayList<>(transferFunction().points());
        int at = 0;
        while (at < pts.size() && pts.get(at).value() < p.value()) {
            at++;
        }
        if (at < pts.size() && pts.get(at).value() == p.value()) {
            return -1;
        }
        pts.add(at, p);
        state.beginTfEdit();
        apply(pts, false);
        select(at);
        return at;
    }

    /** Moves point {@code i}, kept strictly between its neighbours; {@code interactive} while dragging. */
    public void movePoint(int i, double value, double opacity, boolean interactive) {
        List<ControlPoint> pts = new ArrayList<>(transferFunction().points());
        ControlPoint p = pts.get(i);
        double span = Math.max(1e-9, valueMax() - valueMin());
        double lo = i > 0 ? pts.get(i - 1).value() + span * 1e-6 : -Double.MAX_VALUE;
        double hi = i < pts.size() - 1 ? pts.get(i + 1).value() - span * 1e-6 : Double.MAX_VALUE;
        double v = Math.max(lo, Math.min(hi, value));
        pts.set(i, new ControlPoint(v, p.color(), Math.max(0, Math.min(1, opacity))));
        apply(pts, interactive);
    }

    public void setColor(int i, Color3 c) {
        List<ControlPoint> pts = new ArrayList<>(transferFunction().points());
        state.beginTfEdit();
        pts.set(i, new ControlPoint(pts.get(i).value(), c, pts.get(i).opacity()));
        apply(pts, false);
    }

    /** Removes point {@code i}; the last point stays. */
    public void removePoint(int i) {
        List<ControlPoint> pts = new ArrayList<>(transferFunction().points());
        if (pts.size() <= 1 || i < 0 || i >= pts.size()) {
            return;
        }
        state.beginTfEdit();
        pts.remove(i);
        apply(pts, false);
        select(-1);
    }

    /** Replaces the whole function (a preset or a loaded file): one undo step. */
    public void replace(TransferFunction tf) {
        state.beginTfEdit();
        state.update(state.scene().toBuilder().transferFunction(tf).build(), false);
        select(-1);
    }

    private void apply(List<ControlPoint> pts, boolean interactive) {
        Scene s = state.scene().toBuilder().transferFunction(new TransferFunction(pts)).build();
        state.update(s, interactive);
        repaint();
    }

    private void pressed(MouseEvent e) {
        if (!state.hasVolume()) {
            return;
        }
        int hit = pointAt(e.getX(), e.getY());
        if (SwingUtilities.isRightMouseButton(e)) {
            if (hit >= 0) {
                removePoint(hit);
            }
            return;
        }
        if (hit >= 0) {
            state.beginTfEdit();
            dragging = hit;
            select(hit);
            return;
        }
        double v = valueAt(e.getX());
        double[] c = new double[4];
        transferFunction().evaluate(v, c);
        int at = addPoint(new ControlPoint(v, new Color3(c[0], c[1], c[2]), opacityAt(e.getY())));
        dragging = at;
    }

    private int pointAt(int x, int y) {
        List<ControlPoint> pts = transferFunction().points();
        for (int i = 0; i < pts.size(); i++) {
            if (Math.abs(xOf(pts.get(i).value()) - x) <= HIT && Math.abs(yOf(pts.get(i).opacity()) - y) <= HIT) {
                return i;
            }
        }
        return -1;
    }

    double valueMin() {
        return state.spacedVolume().min();
    }

    double valueMax() {
        Volume v = state.spacedVolume();
        return Math.max(v.max(), v.min() + 1);
    }

    private int plotWidth() {
        return Math.max(1, getWidth() - 2 * PAD);
    }

    private int plotHeight() {
        return Math.max(1, getHeight() - 2 * PAD - STRIP - 4 - AXIS);
    }

    private double xOf(double value) {
        return PAD + (value - valueMin()) / (valueMax() - valueMin()) * plotWidth();
    }

    private double yOf(double opacity) {
        return PAD + (1 - opacity) * plotHeight();
    }

    private double valueAt(int x) {
        double t = Math.max(0, Math.min(1, (x - PAD) / (double) plotWidth()));
        return valueMin() + t * (valueMax() - valueMin());
    }

    private double opacityAt(int y) {
        return Math.max(0, Math.min(1, 1 - (y - PAD) / (double) plotHeight()));
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(new Color(30, 30, 34));
        g.fillRect(0, 0, getWidth(), getHeight());
        if (!state.hasVolume()) {
            g.dispose();
            return;
        }
        paintHistogram(g);
        TransferFunction tf = transferFunction();
        List<ControlPoint> pts = tf.points();
        g.setStroke(new BasicStroke(1.5f));
        g.setColor(Color.WHITE);
        for (int i = 1; i < pts.size(); i++) {
            g.drawLine((int) xOf(pts.get(i - 1).value()), (int) yOf(pts.get(i - 1).opacity()),
                    (int) xOf(pts.get(i).value()), (int) yOf(pts.get(i).opacity()));
        }
        for (int i = 0; i < pts.size(); i++) {
            int x = (int) xOf(pts.get(i).value());
            int y = (int) yOf(pts.get(i).opacity());
            g.setColor(ColorButton.toAwt(pts.get(i).color()));
            g.fillOval(x - 5, y - 5, 10, 10);
            g.setColor(i == selected ? Color.YELLOW : Color.LIGHT_GRAY);
            g.drawOval(x - 5, y - 5, 10, 10);
        }
        double[] c = new double[4];
        int stripY = PAD + plotHeight() + 4;
        for (int x = 0; x < plotWidth(); x++) {
            tf.evaluate(valueAt(x + PAD), c);
            g.setColor(ColorButton.toAwt(new Color3(c[0], c[1], c[2])));
            g.drawLine(x + PAD, stripY, x + PAD, stripY + STRIP);
        }
        paintAxes(g, stripY + STRIP);
        paintReadout(g);
        g.dispose();
    }

    /** The value under the mouse and the opacity the function gives there; empty when the mouse is not over the plot. */
    public String readout() {
        if (hover == null || !state.hasVolume() || hover.x < PAD || hover.x > PAD + plotWidth()) {
            return "";
        }
        double v = valueAt(hover.x);
        double[] c = new double[4];
        transferFunction().evaluate(v, c);
        String at = hover.y <= PAD + plotHeight() ? "  (pointer opacity " + AxisTicks.plain(opacityAt(hover.y), 3) + ")"
                : "";
        return "value " + AxisTicks.plain(v, 2) + "  opacity " + AxisTicks.plain(c[3], 3) + at;
    }

    private void paintAxes(Graphics2D g, int below) {
        g.setFont(g.getFont().deriveFont(10f));
        java.awt.FontMetrics fm = g.getFontMetrics();
        g.setColor(Color.LIGHT_GRAY);
        int lastRight = Integer.MIN_VALUE;
        for (double t : AxisTicks.ticks(valueMin(), valueMax(), Math.max(2, plotWidth() / 70))) {
            int x = (int) Math.round(xOf(t));
            g.drawLine(x, below, x, below + 3);
            String label = AxisTicks.plain(t, 3);
            int left = Math.max(0, Math.min(getWidth() - fm.stringWidth(label), x - fm.stringWidth(label) / 2));
            if (left > lastRight + 4) {
                g.drawString(label, left, below + 3 + fm.getAscent());
                lastRight = left + fm.stringWidth(label);
            }
        }
        for (double o : new double[] {0, 0.5, 1}) {
            int y = (int) Math.round(yOf(o));
            g.drawLine(PAD - 4, y, PAD, y);
            g.drawString(AxisTicks.plain(o, 1), PAD + 2, Math.max(fm.getAscent(), Math.min(PAD + plotHeight(),
                    y + fm.getAscent() / 2)));
        }
    }

    private void paintReadout(Graphics2D g) {
        String text = readout();
        if (!text.isEmpty()) {
            java.awt.FontMetrics fm = g.getFontMetrics();
            int x = Math.max(PAD, getWidth() - PAD - fm.stringWidth(text) - 4);
            g.setColor(new Color(0, 0, 0, 170));
            g.fillRect(x - 3, PAD, fm.stringWidth(text) + 6, fm.getHeight() + 2);
            g.setColor(Color.YELLOW);
            g.drawString(text, x, PAD + fm.getAscent() + 1);
        }
    }

    private void paintHistogram(Graphics2D g) {
        long[] h = state.spacedVolume().histogram();
        int w = plotWidth();
        double[] bins = new double[w];
        double lo = valueMin();
        double span = valueMax() - lo;
        for (int v = (int) lo; v < h.length; v++) {
            int b = (int) Math.min(w - 1, (v - lo) / span * w);
            bins[b] += h[v];
        }
        double max = 0;
        for (int i = 0; i < w; i++) {
            bins[i] = logScale ? Math.log1p(bins[i]) : bins[i];
            max = Math.max(max, bins[i]);
        }
        g.setColor(new Color(90, 90, 110));
        for (int i = 0; i < w && max > 0; i++) {
            int bh = (int) Math.round(bins[i] / max * plotHeight());
            g.drawLine(PAD + i, PAD + plotHeight(), PAD + i, PAD + plotHeight() - bh);
        }
    }
}
