package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.Phantoms;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/** {@code volvis generate}: the written file holds the phantom voxel for voxel. */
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

    @Test
    void writesNonCubicSizes() throws Exception {
        Path file = dir.resolve("ct.fld");
        CliResult r = CliResult.run("generate", "ct-phantom", "--size", "12x10x7", "-o", file.toString());
        assertEquals(Main.OK, r.status(), r.toString());
        Volume written = VolumeIO.read(file);
        assertArrayEquals(new int[] {12, 10, 7}, written.dims());
        assertArrayEquals(Phantoms.create("ct-phantom", 12, 10, 7).toIntArray(), written.toIntArray());
    }

    @Test
    void rejectsASideBelowTwo() {
        CliResult r = CliResult.run("generate", "sphere", "--size", "8x1x8", "-o", dir.resolve("s.fld").toString());
        assertEquals(2, r.status(), r.toString());
        assertTrue(r.err().contains("--size"), r.toString());
    }
}
