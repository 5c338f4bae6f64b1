package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A headerless file's layout is unknown exactly when neither its name nor a sidecar says anything about it. */
class RawLayoutUnknownTest {
    @TempDir
    Path dir;

    @Test
    void onlyAFileThatNothingDescribesIsUnknown() throws Exception {
        Path plain = Files.write(dir.resolve("scan.raw"), new byte[24]);
        assertTrue(VolumeIO.rawLayoutUnknown(plain), "nothing names its dims");
        assertFalse(VolumeIO.rawLayoutUnknown(Files.write(dir.resolve("ct_4x3x2_uint8.raw"), new byte[24])), "dims in the name");
        assertFalse(VolumeIO.rawLayoutUnknown(Files.write(dir.resolve("v_2x3x2x2.raw"), new byte[24])),
                "four sizes in the name: read refuses it rather than guessing");
        Files.writeString(dir.resolve("scan.json"), "{\"dims\": [4, 3, 2], \"type\": \"uint8\"}");
        assertFalse(VolumeIO.rawLayoutUnknown(plain), "a sidecar describes it");
    }
}
