package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Opening the desktop application, with fake application classes and a fake display check, so that
 * this runs headless and without the GUI.
 */
class AppLauncherTest {
    /** Stands in for VolVisApplication: records the arguments it was started with. */
    public static final class RecordingApplication {
        static volatile String[] received;

        public static void main(String[] args) {
            received = args.clone();
        }
    }

    /** An application whose start fails with a bug. */
    public static final class ThrowingApplication {
        static final String MESSAGE = "simulated failure inside the application";

        public static void main(String[] args) {
            throw new IllegalStateException(MESSAGE);
        }
    }

    @TempDir
    Path dir;

    private String savedHome;

    @BeforeEach
    void reset() {
        RecordingApplication.received = null;
        savedHome = System.getProperty("volvis.home");
    }

    @AfterEach
    void restoreHome() {
        if (savedHome == null) {
            System.clearProperty("volvis.home");
        } else {
            System.setProperty("volvis.home", savedHome);
        }
    }

    private static AppLauncher recording(boolean headless) {
        return new AppLauncher(RecordingApplication.class.getName(), () -> headless);
    }

    @Test
    void opensTheGivenFileAsAnAbsolutePath() throws Exception {
        Path file = Files.createFile(dir.resolve("scene.json"));
        CliResult r = MainTest.capture(recording(false), file.toString());
        assertEquals(Main.OK, r.status(), r.toString());
        assertArrayEquals(new String[] {file.toAbsolutePath().normalize().toString()}, RecordingApplication.received);
    }

    @Test
    void theGuiKeepsTheJvmAliveAndCommandsDoNot() throws Exception {
        Path file = Files.createFile(dir.resolve("v.fld"));
        assertTrue(Main.execute(new String[] {file.toString()}, sink(), sink(), recording(false)).started());
        assertFalse(Main.execute(new String[] {"help"}, sink(), sink(), recording(false)).started());
    }

    @Test
    void withoutArgumentsOpensTheBundledDatasetUnderVolvisHome() throws Exception {
        Path dataset = dir.resolve(AppLauncher.DEFAULT_DATASET);
        Files.createDirectories(dataset.getParent());
        Files.createFile(dataset);
        System.setProperty("volvis.home", dir.toString());
        CliResult r = MainTest.capture(recording(false));
        assertEquals(Main.OK, r.status(), r.toString());
        assertArrayEquals(new String[] {dataset.toAbsolutePath().normalize().toString()}, RecordingApplication.received);
    }

    @Test
    void aMissingDefaultDatasetIsBadInput() {
        System.setProperty("volvis.home", dir.toString());
        CliResult r = MainTest.capture(recording(false));
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertTrue(r.err().contains("default dataset is missing"), r.toString());
        assertNull(RecordingApplication.received);
    }

    @Test
    void withoutTheApplicationClassPrintsUsageAndSaysSo() throws Exception {
        Path file = Files.createFile(dir.resolve("v.fld"));
        AppLauncher absent = new AppLauncher("volvis.gui.NoSuchApplication", () -> false);
        for (List<String> args : List.of(List.<String>of(), List.of(file.toString()))) {
            CliResult r = MainTest.capture(absent, args.toArray(String[]::new));
            assertEquals(Main.BAD_INPUT, r.status(), r.toString());
            assertTrue(r.err().contains("usage:"), r.toString());
            assertTrue(r.err().contains("not available in this build"), r.toString());
        }
    }

    @Test
    void withoutADisplaySaysSoAndStartsNothing() throws Exception {
        Path file = Files.createFile(dir.resolve("v.fld"));
        CliResult r = MainTest.capture(recording(true), file.toString());
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertTrue(r.err().contains("no display"), r.toString());
        assertNull(RecordingApplication.received);
    }

    @Test
    void moreThanOneFileIsBadInput() throws Exception {
        Path a = Files.createFile(dir.resolve("a.fld"));
        Path b = Files.createFile(dir.resolve("b.fld"));
        CliResult r = MainTest.capture(recording(false), a.toString(), b.toString());
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertTrue(r.err().contains("at most one FILE"), r.toString());
        assertNull(RecordingApplication.received);
    }

    private static PrintStream sink() {
        return new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
    }
}
