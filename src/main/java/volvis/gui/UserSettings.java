package volvis.gui;

import java.awt.Dimension;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.prefs.Preferences;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.SceneFormatException;
import volvis.scene.TransferFunction;
import volvis.scene.TransferFunctionIO;

/**
 * What the application remembers between launches, in the user's Java preferences: the window size, the
 * last folder a file was opened from or saved to, the mode, and the transfer function with the volume it
 * was made for (its values are that volume's, so it is restored only when the same file opens first).
 */
public final class UserSettings {
    private static final String WIDTH = "windowWidth";
    private static final String HEIGHT = "windowHeight";
    private static final String FOLDER = "lastFolder";
    private static final String MODE = "mode";
    private static final String TF = "transferFunction";
    private static final String TF_VOLUME = "transferFunctionVolume";
    private final Preferences prefs;

    public UserSettings(Preferences prefs) {
        this.prefs = prefs;
    }

    /** The settings of the user running the application. */
    public static UserSettings forUser() {
        return new UserSettings(Preferences.userRoot().node("volvis/gui/settings"));
    }

    public Optional<Dimension> windowSize() {
        int w = prefs.getInt(WIDTH, -1);
        int h = prefs.getInt(HEIGHT, -1);
        return w > 0 && h > 0 ? Optional.of(new Dimension(w, h)) : Optional.empty();
    }

    /** The last folder used, if it still exists. */
    public Optional<Path> lastFolder() {
        String s = prefs.get(FOLDER, null);
        return s != null && Files.isDirectory(Path.of(s)) ? Optional.of(Path.of(s)) : Optional.empty();
    }

    public Optional<Mode> mode() {
        try {
            String key = prefs.get(MODE, null);
            return key == null ? Optional.empty() : Optional.of(Mode.fromKey(key));
        } catch (IllegalArgumentException e) {
            return Optional.empty(); // written by another version: the default mode
        }
    }

    /** The remembered transfer function, when it was made for {@code volume}. */
    public Optional<TransferFunction> transferFunctionFor(Path volume) {
        String json = prefs.get(TF, null);
        String madeFor = prefs.get(TF_VOLUME, null);
        if (json == null || madeFor == null || !madeFor.equals(key(volume))) {
            return Optional.empty();
        }
        try {
            return Optional.of(TransferFunctionIO.read(json, "the remembered transfer function").function());
        } catch (SceneFormatException e) {
            return Optional.empty();
        }
    }

    /** A first scene with the remembered mode and, for the same volume, the remembered transfer function. */
    public Scene restore(Scene start) {
        Scene.Builder b = start.toBuilder();
        mode().filter(m -> (m != Mode.LEVOY || start.levoy() != null) && (m != Mode.KNISS || start.kniss() != null))
                .ifPresent(b::mode);
        transferFunctionFor(start.volume()).ifPresent(b::transferFunction);
        return b.build();
    }

    public void rememberWindowSize(Dimension d) {
        prefs.putInt(WIDTH, d.width);
        prefs.putInt(HEIGHT, d.height);
    }

    public void rememberFolder(Path folder) {
        prefs.put(FOLDER, folder.toAbsolutePath().normalize().toString());
    }

    /** The mode and the transfer function of the scene shown (at quit). */
    public void rememberScene(Scene s) {
        prefs.put(MODE, s.mode().key());
        if (s.transferFunction() != null && s.volume() != null) {
            String json = TransferFunctionIO.toJson(new TransferFunctionIO.Preset("remembered", s.transferFunction()));
            if (json.length() < Preferences.MAX_VALUE_LENGTH) {
                prefs.put(TF, json);
                prefs.put(TF_VOLUME, key(s.volume()));
                return;
            }
        }
        prefs.remove(TF);
        prefs.remove(TF_VOLUME);
    }

    private static String key(Path volume) {
        return volume.toAbsolutePath().normalize().toString();
    }
}
