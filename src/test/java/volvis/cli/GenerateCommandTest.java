package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.Phantoms;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/** {@code volvis generate}: waits on the phantoms and on the .fld reader (to read the file back). */
@Tag("needs-phantoms")
@Tag("needs-volume-readers")
class GenerateCommandTest {
    @TempDir
    Path dir;

    static java.util.List<String> kinds() {
        return Phantoms.kinds();
    }

    @ParameterizedTest
    @MethodSource("kinds")
    void writesThePhantomVoxelForVoxel(String kind) throws Exception {
        int n = 9;
        Path file = dir.resolve(kind + ".fld");
        CliResult r = CliResult.run("generate", kind, "--size", Integer.toString(n), "-o", file.toString());
        assertEquals(Main.OK, r.status(), r.toString());
        assertTrue(r.out().contains(file.toString()), r.toString());

        Volume expected = Phantoms.create(kind, n);
        Volume written = VolumeIO.read(file);
        assertArrayEquals(new int[] {n, n, n}, written.dims());
        assertEquals(expected.type(), written.type());
        assertArrayEquals(expected.spacing(), written.spacing(), 1e-9);
        assertArrayEquals(expected.toIntArray(), written.toIntArray());
    }
}
