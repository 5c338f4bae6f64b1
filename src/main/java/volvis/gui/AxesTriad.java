package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Comparator;
import org.apache.commons.math3.geometry.euclidean.threed.Vector3D;
import volvis.scene.View;

/**
 * The orientation cue in a corner of the render view: the data's x (red), y (green) and z (blue) axes as the camera
 * sees them, labelled, drawn as a small image with transparent surround. An axis pointing at the viewer is short
 * and drawn last; one pointing away is drawn first.
 */
final class AxesTriad {
    /** Side of the triad image in pixels (at scale 1). */
    static final int SIDE = 72;
    static final Color[] COLORS = {new Color(235, 60, 50), new Color(60, 200, 70), new Color(70, 120, 255)};
    private static final String[] NAMES = {"x", "y", "z"};

    private AxesTriad() {
    }

    /** The triad for {@code view}, ARGB with straight alpha, {@code side × side}, top row first. */
    static int[] draw(View view, int side) {
        OrthoCamera cam = new OrthoCamera(view, new double[] {1, 1, 1}, 1, 1);
        Vector3D u = cam.u();
        Vector3D v = cam.v();
        Vector3D w = cam.w();
        BufferedImage img = new BufferedImage(side, side, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, Math.max(9, side / 6)));
        double centre = side / 2.0;
        double length = side * 0.32;
        Integer[] order = {0, 1, 2};
        Vector3D[] axes = {Vector3D.PLUS_I, Vector3D.PLUS_J, Vector3D.PLUS_K};
        // farthest first: the axis with the smallest component towards the viewer
        Arrays.sort(order, Comparator.comparingDouble(a -> axes[a].dotProduct(w)));
        g.setStroke(new BasicStroke(Math.max(2f, side / 30f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (int a : order) {
            double dx = axes[a].dotProduct(u) * length;
            double dy = -axes[a].dotProduct(v) * length; // image y runs down
            g.setColor(COLORS[a]);
            g.drawLine((int) Math.round(centre), (int) Math.round(centre), (int) Math.round(centre + dx),
                    (int) Math.round(centre + dy));
            double norm = Math.hypot(dx, dy);
            double lx = centre + (norm > 1e-6 ? dx * (1 + 9 / norm) : 6);
            double ly = centre + (norm > 1e-6 ? dy * (1 + 9 / norm) : -6);
            int tw = g.getFontMetrics().stringWidth(NAMES[a]);
            int th = g.getFontMetrics().getAscent();
            g.drawString(NAMES[a], (int) Math.round(lx - tw / 2.0), (int) Math.round(ly + th / 2.0 - 1));
        }
        g.dispose();
        return img.getRGB(0, 0, side, side, null, 0, side);
    }
}
