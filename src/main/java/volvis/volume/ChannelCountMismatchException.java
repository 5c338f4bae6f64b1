package volvis.volume;

import java.nio.file.Path;

/**
 * A header that claims several channels per voxel over data that holds exactly one (seen in course
 * copies of MetaImage files). Callers may offer to read the file as one channel with
 * {@link VolumeIO.ReadOptions#singleChannel()}.
 */
public class ChannelCountMismatchException extends VolumeFormatException {
    private static final long serialVersionUID = 1L;

    public ChannelCountMismatchException(Path file, String problem) {
        super(file, problem);
    }
}
