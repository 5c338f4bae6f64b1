package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static volvis.volume.AnatomicalOrientation.Direction.ANTERIOR;
import static volvis.volume.AnatomicalOrientation.Direction.INFERIOR;
import static volvis.volume.AnatomicalOrientation.Direction.LEFT;
import static volvis.volume.AnatomicalOrientation.Direction.POSTERIOR;
import static volvis.volume.AnatomicalOrientation.Direction.RIGHT;
import static volvis.volume.AnatomicalOrientation.Direction.SUPERIOR;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The readers keep the patient orientation their header states: NRRD {@code space}, MetaImage {@code AnatomicalOrientation}. */
class AnatomicalOrientationReadTest {
    @TempDir
    Path dir;

    private Path nrrd(String extraHeader) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n" + extraHeader + "\n\n")
                .getBytes(StandardCharsets.US_ASCII));
        out.write(new byte[24]);
        Path f = dir.resolve("v.nrrd");
        Files.write(f, out.toByteArray());
        return f;
    }

    private Path mha(String extraHeader) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(("ObjectType = Image\nNDims = 3\nDimSize = 2 3 4\nElementType = MET_UCHAR\n" + extraHeader
                + "ElementDataFile = LOCAL\n").getBytes(StandardCharsets.US_ASCII));
        out.write(new byte[24]);
        Path f = dir.resolve("v.mha");
        Files.write(f, out.toByteArray());
        return f;
    }

    @Test
    void nrrdSpaceNamesWherePositiveAxesPoint() throws Exception {
        assertEquals(new AnatomicalOrientation(LEFT, POSTERIOR, SUPERIOR),
                VolumeIO.read(nrrd("space: left-posterior-superior")).orientation());
        assertEquals(new AnatomicalOrientation(RIGHT, ANTERIOR, SUPERIOR), VolumeIO.read(nrrd("space: RAS")).orientation());
        assertEquals(new AnatomicalOrientation(LEFT, ANTERIOR, SUPERIOR),
                VolumeIO.read(nrrd("space: left-anterior-superior")).orientation());
    }

    @Test
    void nrrdSpaceDirectionsPermuteAndFlipTheDataAxes() throws Exception {
        // data x along -S (inferior), data y along +L, data z along -P (anterior)
        Path f = nrrd("space: left-posterior-superior\nspace directions: (0,0,-2) (1.5,0,0) (0,-3,0)");
        assertEquals(new AnatomicalOrientation(INFERIOR, LEFT, ANTERIOR), VolumeIO.read(f).orientation());
        // an oblique grid still reads along the nearest axes
        Path g = nrrd("space: RAS\nspace directions: (0.9,0.1,0) (-0.1,0.9,0) (0,0,1)");
        assertEquals(new AnatomicalOrientation(RIGHT, ANTERIOR, SUPERIOR), VolumeIO.read(g).orientation());
    }

    @Test
    void nrrdWithoutAnatomicalSpaceHasNone() throws Exception {
        assertNull(VolumeIO.read(nrrd("spacings: 1 1 1")).orientation());
        assertNull(VolumeIO.read(nrrd("space: scanner-xyz")).orientation());
        assertNull(VolumeIO.read(nrrd("space: 3D-right-handed")).orientation());
    }

    @Test
    void metaImageCodeNamesTheSideEachAxisStartsFrom() throws Exception {
        assertEquals(new AnatomicalOrientation(LEFT, POSTERIOR, SUPERIOR),
                VolumeIO.read(mha("AnatomicalOrientation = RAI\n")).orientation());
        assertEquals(new AnatomicalOrientation(RIGHT, ANTERIOR, SUPERIOR),
                VolumeIO.read(mha("AnatomicalOrientation = LPI\n")).orientation());
        assertNull(VolumeIO.read(mha("AnatomicalOrientation = ???\n")).orientation());
        assertNull(VolumeIO.read(mha("AnatomicalOrientation = RLI\n")).orientation(), "two letters on one body axis");
        assertNull(VolumeIO.read(mha("")).orientation());
    }

    @Test
    void aVolumeWithOtherSpacingKeepsItsOrientation() throws Exception {
        Volume v = VolumeIO.read(nrrd("space: RAS"));
        assertEquals(v.orientation(), v.withSpacing(new double[] {2, 2, 2}).orientation());
    }
}
