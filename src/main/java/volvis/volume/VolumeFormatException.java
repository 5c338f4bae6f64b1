package volvis.volume;

import java.io.IOException;
import java.nio.file.Path;

/** A volume file that cannot be read as what it claims to be. The message names the file and the problem. */
public class VolumeFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    private final Path file;

    public VolumeFormatException(Path file, String problem) {
        super(file + ": " + problem);
        this.file = file;
    }

    public VolumeFormatException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
        this.file = file;
    }

    public Path file() {
        return file;
    }
}
