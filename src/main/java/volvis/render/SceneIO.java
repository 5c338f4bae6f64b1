package volvis.render;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Reads and writes SCENE.md scene files (JSON), strictly: unknown keys, duplicate keys, wrong types
 * and out-of-range values are {@link SceneFormatException}s naming the file, the key and the problem.
 * A known key the scene's mode does not read is still checked, then kept in the scene.
 */
public final class SceneIO {
    private SceneIO() {
    }

    /** Reads a scene file; a relative volume path is resolved against the file's folder. */
    public static Scene read(Path file) throws IOException {
        JsonSource source = new JsonSource(file.toString());
        Path folder = file.toAbsolutePath().normalize().getParent();
        return SceneReader.read(JsonSource.readObject(file, source), source, folder);
    }

    /**
     * Parses scene JSON that does not come from a file (tests, the GUI's clipboard): a relative volume
     * path is resolved against {@code baseDir} (left relative when null), {@code sourceName} names the
     * text in messages.
     */
    public static Scene read(String json, Path baseDir, String sourceName) throws SceneFormatException {
        JsonSource source = new JsonSource(sourceName);
        return SceneReader.read(source.parseObject(json), source, baseDir);
    }

    /** Writes only the keys the scene's mode reads; the volume path relative to the file where SCENE.md says so. */
    public static void write(Scene scene, Path file) throws IOException {
        Files.writeString(file, toJson(scene, file), StandardCharsets.UTF_8);
    }

    /**
     * The JSON text {@link #write} would put in {@code sceneFile} (which decides whether the volume
     * path is relative; null writes it absolute).
     */
    public static String toJson(Scene scene, Path sceneFile) {
        return SceneWriter.toJson(scene, sceneFile);
    }
}
