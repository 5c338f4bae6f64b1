package volvis.gui;

import java.awt.GraphicsConfiguration;
import java.awt.GraphicsEnvironment;
import java.awt.Insets;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.Window;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import javax.swing.JSplitPane;

/**
 * Keeps the window usable at any size: the render view (the split's left side) never gets less than half
 * the split's width, the controls scroll instead; and a window never opens larger than the usable part of
 * its screen (at 2× HiDPI scale a packed window would).
 */
public final class WindowFit {
    /** The share of the split's width the render view keeps when the window shrinks. */
    public static final double VIEW_SHARE = 0.5;

    /** Below this width (pixels) the control tabs stop narrowing and scroll sideways. */
    public static final int NARROWEST_CONTROLS = 300;

    private WindowFit() {
    }

    /** After every resize of {@code split}, moves its divider right where the view would get under half the window. */
    public static void keepViewAtLeastHalf(JSplitPane split) {
        // by minimum sizes, which the split honours when it lays out, so the divider stays its own otherwise
        split.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                Window w = javax.swing.SwingUtilities.getWindowAncestor(split);
                java.awt.Component view = split.getLeftComponent();
                if (w == null || view == null) {
                    return;
                }
                int half = (int) Math.ceil(w.getWidth() * VIEW_SHARE);
                view.setMinimumSize(new java.awt.Dimension(Math.min(half, view.getPreferredSize().width), 0));
                if (split.getRightComponent() != null) {
                    split.getRightComponent().setMinimumSize(new java.awt.Dimension(0, 0));
                }
                if (view.getWidth() < view.getMinimumSize().width) {
                    split.setDividerLocation(view.getMinimumSize().width + split.getInsets().left);
                }
            }
        });
    }

    /** The screen area a window may use (without task bars), in the same user-space units as window bounds. */
    public static Rectangle usableBounds(Window w) {
        GraphicsConfiguration gc = w.getGraphicsConfiguration() != null ? w.getGraphicsConfiguration()
                : GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice().getDefaultConfiguration();
        Rectangle screen = gc.getBounds();
        Insets in = Toolkit.getDefaultToolkit().getScreenInsets(gc);
        return new Rectangle(screen.x + in.left, screen.y + in.top, screen.width - in.left - in.right,
                screen.height - in.top - in.bottom);
    }

    /** Shrinks {@code w} to the usable screen where it is larger, and moves it back onto the screen. */
    public static void fitToScreen(Window w) {
        Rectangle usable = usableBounds(w);
        Rectangle b = w.getBounds();
        int width = Math.min(b.width, usable.width);
        int height = Math.min(b.height, usable.height);
        if (width != b.width || height != b.height) {
            w.setSize(width, height);
        }
        int x = Math.max(usable.x, Math.min(b.x, usable.x + usable.width - width));
        int y = Math.max(usable.y, Math.min(b.y, usable.y + usable.height - height));
        if (x != b.x || y != b.y) {
            w.setLocation(x, y);
        }
    }

    /**
     * Wraps the control tabs for a scroll pane: they take the viewport's width while it is at least
     * {@link #NARROWEST_CONTROLS} (fields narrow instead of running off the edge) and scroll sideways below.
     */
    public static javax.swing.JPanel controlsFollowingWidth(java.awt.Component tabs) {
        return new ViewportWidthPanel(tabs);
    }

    private static final class ViewportWidthPanel extends javax.swing.JPanel implements javax.swing.Scrollable {
        private static final long serialVersionUID = 1L;

        ViewportWidthPanel(java.awt.Component content) {
            super(new java.awt.BorderLayout());
            add(content, java.awt.BorderLayout.CENTER);
        }

        @Override
        public java.awt.Dimension getPreferredScrollableViewportSize() {
            return getPreferredSize();
        }

        @Override
        public int getScrollableUnitIncrement(Rectangle visible, int orientation, int direction) {
            return 16;
        }

        @Override
        public int getScrollableBlockIncrement(Rectangle visible, int orientation, int direction) {
            return orientation == javax.swing.SwingConstants.VERTICAL ? visible.height : visible.width;
        }

        @Override
        public boolean getScrollableTracksViewportWidth() {
            return getParent() instanceof javax.swing.JViewport v && v.getWidth() >= NARROWEST_CONTROLS;
        }

        @Override
        public boolean getScrollableTracksViewportHeight() {
            return getParent() instanceof javax.swing.JViewport v && v.getHeight() >= getPreferredSize().height;
        }
    }
}
