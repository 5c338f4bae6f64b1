package volvis.render;

import java.io.IOException;
import java.nio.file.Path;

/** A scene file that breaks SCENE.md; the message names the file, the key and what was expected. */
public class SceneFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    public SceneFormatException(Path file, String problem) {
        super(file + ": " + problem);
    }

    public SceneFormatException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
    }
}
