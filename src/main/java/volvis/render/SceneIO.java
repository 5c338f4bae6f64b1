package volvis.render;

import java.io.IOException;
import java.nio.file.Path;

/** Reads and writes SCENE.md scene files (JSON), strictly: unknown keys and bad values are errors. */
public final class SceneIO {
    private SceneIO() {
    }

    /** Reads a scene file; the volume path is resolved against the file's folder. */
    public static Scene read(Path file) throws IOException {
        throw new SceneFormatException(file, "scene reading is not built yet");
    }

    /** Writes only the keys the scene's mode reads; the volume path relative to the file where SCENE.md says so. */
    public static void write(Scene scene, Path file) throws IOException {
        throw new IOException("scene writing is not built yet");
    }
}
