package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.GraphicsConfiguration;
import java.awt.GraphicsEnvironment;
import java.awt.Insets;
import java.awt.LayoutManager2;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.Window;

/**
 * Keeps the window usable at any size: the render view (on the left) keeps at least half the window's width
 * (or its preferred width, where that is less), the controls narrow and scroll instead; and a window never opens
 * larger than the usable part of its screen (at 2× HiDPI scale a packed window would).
 */
public final class WindowFit {
    /** The share of the split's width the render view keeps when the window shrinks. */
    public static final double VIEW_SHARE = 0.5;

    /** Below this width (pixels) the control tabs stop narrowing and scroll sideways. */
    public static final int NARROWEST_CONTROLS = 300;

    private WindowFit() {
    }

    /**
     * The render view on the left and the controls on the right, laid out by {@link ViewBesideControls}: the
     * controls keep their preferred width while the view can keep at least half the window, extra width goes
     * to the view, and a shrinking window first narrows the view down to half its width, then the controls.
     */
    public static javax.swing.JPanel viewBesideControls(Component view, Component controls) {
        javax.swing.JPanel p = new javax.swing.JPanel(new ViewBesideControls());
        p.add(view, ViewBesideControls.VIEW);
        p.add(controls, ViewBesideControls.CONTROLS);
        return p;
    }

    /**
     * The layout of {@link #viewBesideControls}: a pure function of the container's width, the window's width and
     * the two preferred widths, so that {@code pack()} after the view's preferred size changed (opening a scene)
     * gives the view exactly that size, and any later resize gives the same split for the same window.
     */
    static final class ViewBesideControls implements LayoutManager2 {
        static final String VIEW = "view";
        static final String CONTROLS = "controls";
        /** Pixels between the view and the controls. */
        static final int GAP = 6;

        private Component view;
        private Component controls;

        /** The widths of view and controls in {@code available} pixels for a window {@code windowWidth} wide. */
        static int[] widths(int available, int windowWidth, int viewPreferred, int controlsPreferred) {
            int room = Math.max(0, available - GAP);
            int viewLeast = Math.min(room, Math.min(viewPreferred, (int) Math.ceil(windowWidth * VIEW_SHARE)));
            int controlsWidth = Math.min(controlsPreferred, room - viewLeast);
            return new int[] {room - controlsWidth, controlsWidth};
        }

        @Override
        public void addLayoutComponent(Component comp, Object constraints) {
            if (VIEW.equals(constraints)) {
                view = comp;
            } else if (CONTROLS.equals(constraints)) {
                controls = comp;
            } else {
                throw new IllegalArgumentException("view or controls, not " + constraints);
            }
        }

        @Override
        public void addLayoutComponent(String name, Component comp) {
            addLayoutComponent(comp, name);
        }

        @Override
        public void removeLayoutComponent(Component comp) {
            if (comp == view) {
                view = null;
            } else if (comp == controls) {
                controls = null;
            }
        }

        @Override
        public Dimension preferredLayoutSize(Container parent) {
            return size(parent, view == null ? null : view.getPreferredSize(),
                    controls == null ? null : controls.getPreferredSize());
        }

        @Override
        public Dimension minimumLayoutSize(Container parent) {
            // the controls scroll, so they need no width of their own
            return size(parent, view == null ? null : view.getMinimumSize(), new Dimension(0, 0));
        }

        @Override
        public Dimension maximumLayoutSize(Container target) {
            return new Dimension(Integer.MAX_VALUE, Integer.MAX_VALUE);
        }

        private static Dimension size(Container parent, Dimension v, Dimension c) {
            Insets in = parent.getInsets();
            int w = GAP + (v == null ? 0 : v.width) + (c == null ? 0 : c.width);
            int h = Math.max(v == null ? 0 : v.height, c == null ? 0 : c.height);
            return new Dimension(w + in.left + in.right, h + in.top + in.bottom);
        }

        @Override
        public void layoutContainer(Container parent) {
            Insets in = parent.getInsets();
            int available = parent.getWidth() - in.left - in.right;
            int height = Math.max(0, parent.getHeight() - in.top - in.bottom);
            Window w = javax.swing.SwingUtilities.getWindowAncestor(parent);
            int[] widths = widths(available, w == null ? available : w.getWidth(),
                    view == null ? 0 : view.getPreferredSize().width,
                    controls == null ? 0 : controls.getPreferredSize().width);
            if (view != null) {
                view.setBounds(in.left, in.top, widths[0], height);
            }
            if (controls != null) {
                controls.setBounds(in.left + widths[0] + GAP, in.top, widths[1], height);
            }
        }

        @Override
        public float getLayoutAlignmentX(Container target) {
            return 0;
        }

        @Override
        public float getLayoutAlignmentY(Container target) {
            return 0;
        }

        @Override
        public void invalidateLayout(Container target) {
            // nothing cached
        }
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
