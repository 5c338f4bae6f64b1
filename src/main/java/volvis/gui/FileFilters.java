package volvis.gui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.JFileChooser;
import javax.swing.filechooser.FileNameExtensionFilter;
import volvis.volume.VolumeFormat;

/** The file choosers' filters: the volume formats the readers know, and scenes. */
public final class FileFilters {
    private FileFilters() {
    }

    /** Every extension {@link VolumeFormat} lists, lower case. */
    public static List<String> volumeExtensions() {
        List<String> out = new ArrayList<>();
        for (VolumeFormat f : VolumeFormat.values()) {
            out.addAll(f.extensions());
        }
        return out;
    }

    /** A chooser for volumes: all readable formats first, one filter per format, and all files. */
    public static JFileChooser volumeChooser(Path folder) {
        JFileChooser fc = new JFileChooser(folder.toFile());
        FileNameExtensionFilter all = new FileNameExtensionFilter(
                "Volumes (" + String.join(", ", volumeExtensions().stream().map(e -> "." + e).toList()) + ")",
                volumeExtensions().toArray(new String[0]));
        fc.addChoosableFileFilter(all);
        for (VolumeFormat f : VolumeFormat.values()) {
            fc.addChoosableFileFilter(new FileNameExtensionFilter(f.description() + " ("
                    + String.join(", ", f.extensions().stream().map(e -> "." + e).toList()) + ")",
                    f.extensions().toArray(new String[0])));
        }
        fc.setFileFilter(all);
        return fc;
    }

    /** A chooser for scene files (.json) and all files. */
    public static JFileChooser sceneChooser(Path folder) {
        JFileChooser fc = new JFileChooser(folder.toFile());
        FileNameExtensionFilter scenes = new FileNameExtensionFilter("Scenes (.json)", "json");
        fc.addChoosableFileFilter(scenes);
        fc.setFileFilter(scenes);
        return fc;
    }

    /** Whether a dropped or chosen file is one the application opens: a scene or a volume format. */
    public static boolean opens(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        int dot = name.lastIndexOf('.');
        String ext = dot < 0 ? "" : name.substring(dot + 1);
        return ext.equals("json") || volumeExtensions().contains(ext);
    }
}
