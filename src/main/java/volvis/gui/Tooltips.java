package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.util.Map;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JSpinner;
import javax.swing.border.TitledBorder;
import static java.util.Map.entry;

/**
 * What every control does and its unit, shown as its tooltip. A control is found by its own text (buttons,
 * check boxes) or by the label in front of it, qualified by the titled section it sits in where the same
 * label means different things ("Iso-surface/value", "Selected point/value").
 */
public final class Tooltips {
    private static final Map<String, String> TEXTS = Map.ofEntries(
            // Load
            entry("Open volume…", "Open a volume file (.fld, .nrrd/.nhdr, .mhd/.mha, .dat, .raw); Ctrl+O"),
            entry("Open scene…", "Open a saved scene (.json): volume, view, mode and all settings; Ctrl+Shift+O"),
            entry("File", "The file the volume was read from (full path in its tooltip)"),
            entry("Format", "The file format the volume was read as"),
            entry("Dimensions", "Voxels along x, y and z"),
            entry("Voxel type", "How each voxel is stored (8- or 16-bit, signed or unsigned)"),
            entry("Value range", "The smallest and largest voxel value"),
            entry("Spacing x", "Voxel size along x, in physical units (mm for most medical data); saved in the scene"),
            entry("Spacing y", "Voxel size along y, in physical units (mm for most medical data); saved in the scene"),
            entry("Spacing z", "Voxel size along z, in physical units (mm for most medical data); saved in the scene"),
            entry("Extent", "The volume's size in physical units: (voxels − 1) × spacing per axis"),
            // Raycaster: modes
            entry("slicer", "Slicer: the values on one plane through the volume"),
            entry("mip", "Maximum intensity projection: the largest value along each ray"),
            entry("lmip", "Local MIP: the first local maximum above the LMIP threshold along each ray"),
            entry("minip", "Minimum intensity projection: the smallest value along each ray"),
            entry("average", "Average: the mean value along each ray (an X-ray-like projection)"),
            entry("composite", "Compositing: emission and absorption through the 1-D transfer function"),
            entry("isosurface", "Iso-surface: the first point along each ray at or above the iso value"),
            entry("levoy", "Levoy's iso-contour opacity (value, thickness, opacity on the 2D transfer function tab)"),
            entry("kniss", "Kniss's triangle widget over value × gradient magnitude (2D transfer function tab)"),
            // Raycaster: shading and sampling
            entry("model", "Shading model: none, Phong, Blinn-Phong, Schlick or Gooch (one white light along the view)"),
            entry("ka", "Ambient coefficient: the share of the colour shown unlit (0 and up, no unit)"),
            entry("kd", "Diffuse coefficient: the share of the colour lit by the light, times N·L (0 and up, no unit)"),
            entry("ks", "Specular coefficient: the strength of the white highlight (0 and up, no unit)"),
            entry("shininess", "Specular exponent: larger values give a smaller, sharper highlight (> 0, no unit)"),
            entry("interpolation", "How values between voxels are reconstructed: nearest, trilinear, tricubic, B-spline…"),
            entry("step", "Distance between samples along a ray, in physical units (as the spacing); smaller is finer and slower"),
            entry("smallest spacing", "Use the smallest voxel spacing as the step (the scene then sets none)"),
            entry("Iso-surface/value", "Iso value, in voxel values: the surface is where the data crosses it"),
            entry("Iso-surface/colour", "Colour of the iso-surface before shading"),
            entry("bisection refinement", "Refine each hit by bisection between samples (smoother surface, a little slower)"),
            entry("mapping", "Grey values (value / maximum) or the 1-D transfer function's colours"),
            entry("gray", "Grey level = value / the volume's maximum"),
            entry("transfer function", "Colour and opacity from the 1-D transfer function"),
            entry("LMIP threshold", "LMIP: a local maximum counts from this fraction of the volume's maximum (0 to 1)"),
            entry("background", "The colour behind the volume (the scene's background); also in saved scenes and PNGs"),
            // Raycaster: slice and window (SlicerControls; the sliders share their field's text)
            entry("Slice/axis", "The slice plane: the view plane, or the plane normal to the volume's x, y or z axis"
                    + " (the view turns to look along that axis)"),
            entry("Slice/position", "Where the plane lies: the physical coordinate along x, y or z, or the distance from"
                    + " the centre along the view direction (towards the viewer), in physical units (as the spacing)"),
            entry("Window (gray mapping)/level", "Window level, in voxel values: the value shown as middle grey"),
            entry("Window (gray mapping)/width", "Window width, in voxel values: the range spread from black to white;"
                    + " values outside it are black or white (> 0)"),
            entry("Window (gray mapping)/Reset", "Back to the default window: level = max / 2, width = max"
                    + " (grey = value / max); the saved scene then has no window"),
            // Raycaster: interaction
            entry("interactive frames while dragging", "While dragging, draw quick coarse frames; a full frame follows the release"),
            entry("step ×", "Interactive frames sample with this multiple of the step (1 to 16, no unit)"),
            entry("block k×k", "Interactive frames trace one ray per k × k block of pixels (1 to 16 pixels)"),
            entry("adapt block to target", "Choose the block size of each drag frame so it takes about the target time"),
            entry("target ms", "Wanted time of one interactive frame, in milliseconds"),
            entry("last frame", "Time of the last frame in milliseconds and frames per second"),
            // Transfer function
            entry("Selected point/value", "Value of the selected control point, in voxel values"),
            entry("Selected point/opacity", "Opacity of the selected control point (0 to 1), per smallest spacing"),
            entry("Selected point/colour", "Colour of the selected control point"),
            entry("log histogram", "Draw the histogram's counts on a log scale (else linear)"),
            entry("Preset", "A built-in transfer function, fitted to the value range; applied as soon as it is picked"),
            entry("Save…", "Save the transfer function as a preset file (.json)"),
            entry("Load…", "Load a transfer-function preset file (.json)"),
            entry("editor", "Opacity (up) over value (across), on the value histogram; click adds a point, drag moves it,"
                    + " right-click or Delete removes it"),
            // 2D transfer function
            entry("2D editor", "Gradient magnitude (up) over value (across); drag the apex, a top corner or a cyan line to"
                    + " change Kniss's triangle"),
            entry("base value", "Kniss: the value at the triangle's apex (gradient 0), in voxel values"),
            entry("radius at top", "Kniss: the triangle's half-width at the largest gradient, in voxel values"),
            entry("gradient min", "Kniss: no opacity below this gradient magnitude (value units per physical unit)"),
            entry("gradient max", "Kniss: no opacity above this gradient magnitude (value units per physical unit)"),
            entry("Kniss triangle (mode kniss)/opacity", "Kniss: the opacity at the triangle's centre line (0 to 1)"),
            entry("Kniss triangle (mode kniss)/colour", "Kniss: the colour of the classified material"),
            entry("Levoy iso-contour (mode levoy)/value", "Levoy: the iso value fv, in voxel values"),
            entry("thickness r", "Levoy: the contour's thickness r, in voxels of value change over |gradient|"),
            entry("Levoy iso-contour (mode levoy)/opacity", "Levoy: the opacity av at the iso value (0 to 1)"),
            entry("Levoy iso-contour (mode levoy)/colour", "Levoy: the colour of the contour"));

    private Tooltips() {
    }

    /** The tooltip for a control labelled {@code label} inside a section titled {@code section} (or null). */
    public static String text(String section, String label) {
        if (label == null) {
            return null;
        }
        String qualified = section == null ? null : TEXTS.get(section + "/" + label);
        return qualified != null ? qualified : TEXTS.get(label);
    }

    /** Whether {@code tip} is one of the table's texts (for the tests: no control makes up its own). */
    static boolean inTable(String tip) {
        return TEXTS.containsValue(tip);
    }

    /** Gives every labelled control inside {@code root} its tooltip; returns {@code root}. */
    public static <C extends Container> C install(C root) {
        install(root, null);
        return root;
    }

    private static void install(Container parent, String section) {
        if (parent instanceof JComponent jc && jc.getBorder() instanceof TitledBorder tb) {
            section = tb.getTitle();
        }
        Component[] children = parent.getComponents();
        for (int i = 0; i < children.length; i++) {
            Component c = children[i];
            if (c instanceof TransferFunctionEditor ed) {
                ed.setToolTipText(text(null, "editor"));
            } else if (c instanceof TransferFunction2DEditor ed) {
                ed.setToolTipText(text(null, "2D editor"));
            } else if (c instanceof AbstractButton b) {
                set(b, text(section, b.getText()));
            } else if (c instanceof JLabel l && !l.getText().isBlank()) {
                String tip = text(section, l.getText());
                set(l, tip);
                if (i + 1 < children.length && !(children[i + 1] instanceof JLabel)
                        && children[i + 1] instanceof JComponent next) {
                    set(next, tip);
                }
            }
            if (c instanceof Container inner && !(c instanceof JSpinner)) {
                install(inner, section);
            }
        }
    }

    private static void set(JComponent c, String tip) {
        if (tip == null) {
            return;
        }
        c.setToolTipText(tip);
        if (c instanceof JSpinner s && s.getEditor() instanceof JSpinner.DefaultEditor e) {
            e.getTextField().setToolTipText(tip);
        }
    }
}
