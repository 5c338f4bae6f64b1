package volvis.scene;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Reads and writes SCENE.md scene files (JSON), strictly: unknown keys, duplicate keys, wrong types
 * and out-of-range values are {@link SceneFormatException}s naming the file, the key and the problem.
 * A known key the scene's mode does not read is still checked, then kept in the scene.
 *
 * <p>Choices where SCENE.md is silent:
 * <ul>
 * <li>Strict RFC 8259 JSON: no comments, trailing commas, NaN or text after the object; a key given
 *     twice in one object is an error (plain JSON parsers keep the last one silently).</li>
 * <li>Every number must be finite as a double (1e400 is an error, so is a non-zero number that
 *     underflows to 0); {@code image} sides are whole numbers 1..16384 (512.0 is accepted).</li>
 * <li>Transfer-function points out of order are an error, like points with the same value.</li>
 * <li>{@code view}, {@code iso}, {@code lmip} and {@code shading} fields are each optional with the
 *     SCENE.md defaults ({@code {"model": "phong"}} alone means phong with 0.1, 0.7, 0.2, 10);
 *     {@code levoy} and {@code kniss} need every field whenever they appear, whatever the mode.</li>
 * <li>Ranges: spacing, step, zoom and shininess &gt; 0; ka, kd, ks and the levoy/kniss radius and
 *     gradient bounds &gt;= 0 (no upper bound); gradientMin &lt;= gradientMax; colours, opacities and
 *     the lmip threshold in 0..1; angles and pan any finite number.</li>
 * <li>The volume file need not exist to read the scene; loading it reports a missing file.</li>
 * <li>Writing: keys in SCENE.md's table order, one per line, small objects and arrays inline, one
 *     transfer-function point per line; each number the shortest decimal that reads back exactly.</li>
 * </ul>
 */
public final class SceneIO {
    /**
     * The largest scene or preset file read (8 MiB): a scene the application writes is a few KB, one with a
     * control point for every 16-bit value 4.2 MB.
     */
    public static final int MAX_FILE_BYTES = 8 << 20;

    /** Which keys a written scene holds. */
    public enum Keys {
        /** Only the keys the scene's mode reads (SCENE.md's table): what the command line writes. */
        MODE,
        /** Those and every other mode's settings the scene holds (read and ignored), so switching mode after opening it keeps them. */
        EVERY_MODE
    }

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
        write(scene, file, Keys.MODE);
    }

    /** Writes the keys {@code keys} asks for; the volume path relative to the file where SCENE.md says so. */
    public static void write(Scene scene, Path file, Keys keys) throws IOException {
        Files.writeString(file, toJson(scene, file, keys), StandardCharsets.UTF_8);
    }

    /**
     * The JSON text {@link #write} would put in {@code sceneFile} (which decides whether the volume
     * path is relative; null writes it absolute).
     */
    public static String toJson(Scene scene, Path sceneFile) {
        return toJson(scene, sceneFile, Keys.MODE);
    }

    /** The JSON text {@link #write(Scene, Path, Keys)} would put in {@code sceneFile}. */
    public static String toJson(Scene scene, Path sceneFile, Keys keys) {
        return SceneWriter.toJson(scene, sceneFile, keys);
    }
}
