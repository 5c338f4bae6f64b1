package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import volvis.scene.KnissSettings;

/**
 * The 2-D transfer-function editor: the value × gradient-magnitude histogram in log grey with
 * Kniss's triangle over it. Drag the apex to move the base value, a top corner to change the radius,
 * and the two horizontal lines for gradientMin and gradientMax.
 */
public final class TransferFunction2DEditor extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final int PAD = 8;
    private static final int HIT = 6;
    /** Room below the plot for the value axis' labels. */
    private static final int AXIS = 14;

    private enum Handle { NONE, APEX, CORNER, GMIN, GMAX }

    private final ViewerState state;
    private GradientHistogram histogram;
    private BufferedImage picture;
    private Handle dragging = Handle.NONE;
    /** The mouse position, or null when the mouse is elsewhere. */
    private java.awt.Point hover;

    public TransferFunction2DEditor(ViewerState state) {
        this.state = state;
        setPreferredSize(new Dimension(380, 260));
        MouseAdapter mouse = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                dragging = handleAt(e.getX(), e.getY());
                if (dragging != Handle.NONE) {
                    state.beginTfEdit();
                }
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
                if (dragging != Handle.NONE) {
                    drag(dragging, e.getX(), e.getY());
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (dragging != Handle.NONE) {
                    dragging = Handle.NONE;
                    state.refine();
                }
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
    }

    /** Shows a histogram (null while it is being computed). */
    public void setHistogram(GradientHistogram h) {
        histogram = h;
        picture = h == null ? null : toImage(h);
        repaint();
    }

    public GradientHistogram histogram() {
        return histogram;
    }

    /** Sets the Kniss settings as a drag would (interactive while dragging) and shows them: the mode becomes kniss. */
    public void setKniss(KnissSettings k, boolean interactive) {
        // editing the triangle means the user wants to see it
        state.update(state.scene().toBuilder().kniss(k).mode(volvis.scene.Mode.KNISS).build(), interactive);
        repaint();
    }

    private void drag(Handle h, int x, int y) {
        KnissSettings k = state.scene().kniss();
        if (k == null || histogram == null) {
            return;
        }
        double v = valueAt(x);
        double g = gradientAt(y);
        KnissSettings next = switch (h) {
            case APEX -> new KnissSettings(v, k.radius(), k.gradientMin(), k.gradientMax(), k.opacity(), k.color());
            case CORNER -> new KnissSettings(k.value(), Math.abs(v - k.value()), k.gradientMin(), k.gradientMax(),
                    k.opacity(), k.color());
            case GMIN -> new KnissSettings(k.value(), k.radius(), Math.min(g, k.gradientMax()), k.gradientMax(),
                    k.opacity(), k.color());
            case GMAX -> new KnissSettings(k.value(), k.radius(), k.gradientMin(), Math.max(g, k.gradientMin()),
                    k.opacity(), k.color());
            case NONE -> k;
        };
        setKniss(next, true);
    }

    private Handle handleAt(int x, int y) {
        KnissSettings k = state.scene().kniss();
        if (k == null || histogram == null) {
            return Handle.NONE;
        }
        double top = yOf(histogram.maxGradient());
        if (Math.abs(x - xOf(k.value())) <= HIT && Math.abs(y - yOf(0)) <= HIT) {
            return Handle.APEX;
        }
        if (Math.abs(y - top) <= HIT && (Math.abs(x - xOf(k.value() + k.radius())) <= HIT
                || Math.abs(x - xOf(k.value() - k.radius())) <= HIT)) {
            return Handle.CORNER;
        }
        if (Math.abs(y - yOf(Math.min(k.gradientMax(), histogram.maxGradient()))) <= HIT) {
            return Handle.GMAX;
        }
        if (Math.abs(y - yOf(k.gradientMin())) <= HIT) {
            return Handle.GMIN;
        }
        return Handle.NONE;
    }

    private int plotWidth() {
        return Math.max(1, getWidth() - 2 * PAD);
    }

    private int plotHeight() {
        return Math.max(1, getHeight() - 2 * PAD - AXIS);
    }

    private double xOf(double value) {
        return PAD + (value - histogram.valueMin()) / (histogram.valueMax() - histogram.valueMin()) * plotWidth();
    }

    private double yOf(double gradient) {
        return PAD + (1 - gradient / Math.max(histogram.maxGradient(), 1e-12)) * plotHeight();
    }

    private double valueAt(int x) {
        double t = Math.max(0, Math.min(1, (x - PAD) / (double) plotWidth()));
        return histogram.valueMin() + t * (histogram.valueMax() - histogram.valueMin());
    }

    private double gradientAt(int y) {
        double t = Math.max(0, Math.min(1, 1 - (y - PAD) / (double) plotHeight()));
        return t * histogram.maxGradient();
    }

    /** The value and gradient magnitude under the mouse; empty when it is not over the plot. */
    public String readout() {
        if (hover == null || histogram == null || hover.x < PAD || hover.x > PAD + plotWidth() || hover.y < PAD
                || hover.y > PAD + plotHeight()) {
            return "";
        }
        return "value " + AxisTicks.plain(valueAt(hover.x), 2) + "  |gradient| " + AxisTicks.plain(gradientAt(hover.y), 2);
    }

    private void paintAxes(Graphics2D g) {
        g.setFont(g.getFont().deriveFont(10f));
        java.awt.FontMetrics fm = g.getFontMetrics();
        g.setColor(Color.LIGHT_GRAY);
        int below = PAD + plotHeight();
        int lastRight = Integer.MIN_VALUE;
        for (double t : AxisTicks.ticks(histogram.valueMin(), histogram.valueMax(), Math.max(2, plotWidth() / 70))) {
            int x = (int) Math.round(xOf(t));
            g.drawLine(x, below, x, below + 3);
            String label = AxisTicks.plain(t, 3);
            int left = Math.max(0, Math.min(getWidth() - fm.stringWidth(label), x - fm.stringWidth(label) / 2));
            if (left > lastRight + 4) {
                g.drawString(label, left, below + 3 + fm.getAscent());
                lastRight = left + fm.stringWidth(label);
            }
        }
        for (double t : AxisTicks.ticks(0, histogram.maxGradient(), Math.max(2, plotHeight() / 50))) {
            int y = (int) Math.round(yOf(t));
            g.drawLine(PAD - 4, y, PAD + 3, y);
            g.drawString(AxisTicks.plain(t, 3), PAD + 5, Math.max(fm.getAscent(), y + fm.getAscent() / 2));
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

    private static BufferedImage toImage(GradientHistogram h) {
        BufferedImage img = new BufferedImage(h.valueBins(), h.gradientBins(), BufferedImage.TYPE_INT_RGB);
        double max = 0;
        for (long c : h.counts()) {
            max = Math.max(max, Math.log1p(c));
        }
        for (int row = 0; row < h.gradientBins(); row++) {
            for (int col = 0; col < h.valueBins(); col++) {
                int grey = max == 0 ? 0 : (int) Math.round(255 * Math.log1p(h.count(col, row)) / max);
                img.setRGB(col, h.gradientBins() - 1 - row, grey * 0x010101);
            }
        }
        return img;
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setColor(Color.BLACK);
        g.fillRect(0, 0, getWidth(), getHeight());
        if (histogram == null) {
            g.setColor(Color.LIGHT_GRAY);
            g.drawString(state.hasVolume() ? "computing gradients…" : "no volume", PAD + 4, PAD + 16);
            g.dispose();
            return;
        }
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(picture, PAD, PAD, plotWidth(), plotHeight(), null);
        KnissSettings k = state.scene().kniss();
        if (k != null) {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            double top = yOf(histogram.maxGradient());
            Polygon tri = new Polygon(new int[] {(int) xOf(k.value()), (int) xOf(k.value() + k.radius()),
                (int) xOf(k.value() - k.radius())}, new int[] {(int) yOf(0), (int) top, (int) top}, 3);
            Color c = ColorButton.toAwt(k.color());
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), (int) (40 + 120 * k.opacity())));
            g.fillPolygon(tri);
            g.setStroke(new BasicStroke(1.5f));
            g.setColor(Color.WHITE);
            g.drawPolygon(tri);
            g.setColor(Color.CYAN);
            int yMin = (int) yOf(k.gradientMin());
            int yMax = (int) yOf(Math.min(k.gradientMax(), histogram.maxGradient()));
            g.drawLine(PAD, yMin, PAD + plotWidth(), yMin);
            g.drawLine(PAD, yMax, PAD + plotWidth(), yMax);
            g.fillOval((int) xOf(k.value()) - 4, (int) yOf(0) - 4, 8, 8);
        }
        paintAxes(g);
        paintReadout(g);
        g.dispose();
    }
}
