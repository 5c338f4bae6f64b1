package volvis.volume;

import java.nio.file.Path;

/** A volume file whose voxels would not fit the memory the JVM may use; the message says what it needs. */
public class VolumeTooLargeException extends VolumeFormatException {
    private static final long serialVersionUID = 1L;

    public VolumeTooLargeException(Path file, String problem) {
        super(file, problem);
    }
}
