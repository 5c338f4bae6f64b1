package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A space direction at 45 degrees between two space axes is near neither: with the other directions along those
 * axes it is no permutation of them, so the NRRD reader states no orientation.
 */
class NrrdDirectionTieTest {
    @TempDir
    Path dir;

    private Path nrrd(String directions) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 3 4\nencoding: raw\nspace: RAS\nspace directions: "
                + directions + "\n\n").getBytes(StandardCharsets.US_ASCII));
        out.write(new byte[24]);
        return Files.write(dir.resolve("v.nrrd"), out.toByteArray());
    }

    @Test
    void aDirectionHalfWayBetweenTwoAxesGivesNoOrientation() throws Exception {
        assertNull(VolumeIO.read(nrrd("(1,0,0) (1,1,0) (0,0,1)")).orientation());
        assertNull(VolumeIO.read(nrrd("(1,0,0) (0,1,0) (0,-1,1)")).orientation());
        // just off 45 degrees the larger component decides
        assertEquals(VolumeIO.read(nrrd("(1,0,0) (0,1,0) (0,0,1)")).orientation(),
                VolumeIO.read(nrrd("(1,0,0) (0.9,1,0) (0,0,1)")).orientation());
    }
}
