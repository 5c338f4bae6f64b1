package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Exit codes and messages of the command line for bad input; none of this needs another component. */
class MainTest {
    @TempDir
    Path dir;

    private static void assertBadInput(CliResult r, String... messageParts) {
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        for (String part : messageParts) {
            assertTrue(r.err().contains(part), "stderr should mention '" + part + "'\n" + r);
        }
        assertFalse(r.hasStackTrace(), r.toString());
        assertEquals("", r.out(), "errors go to stderr only\n" + r);
    }

    @Test
    void anEmptyArgumentOrAFolderOpensNothing() {
        assertBadInput(CliResult.run(""), "an empty argument is neither a command nor a file");
        assertBadInput(CliResult.run(dir.toString()), dir + "' is a folder");
    }

    @Test
    void aMessageFarTooLongIsCutToOneLine() {
        String cut = Main.oneLine("x: " + "y".repeat(2_000) + "\nsecond line");
        assertEquals(Main.MAX_MESSAGE, cut.length());
        assertTrue(cut.startsWith("x: yyy") && cut.contains("y…y") && cut.endsWith("y second line"), cut);
        assertEquals("a b", Main.oneLine("a\n\tb"));
    }

    @Test
    void helpListsEveryCommandOnStdout() {
        CliResult r = CliResult.run("help");
        assertEquals(Main.OK, r.status(), r.toString());
        for (String command : new String[] {"volvis info", "volvis generate", "volvis render"}) {
            assertTrue(r.out().contains(command), r.toString());
        }
        assertEquals(Main.OK, CliResult.run("--help").status());
        CliResult one = CliResult.run("render", "--help");
        assertEquals(Main.OK, one.status());
        assertTrue(one.out().contains(RenderCommand.USAGE), one.toString());
    }

    @Test
    void anUnknownCommandThatIsNoFileIsBadInput() {
        assertBadInput(CliResult.run("frobnicate"), "frobnicate", "neither a command", "info, generate, render");
    }

    @Test
    void anUnknownTopLevelOptionIsBadInput() {
        CliResult r = CliResult.run("--frobnicate");
        assertEquals(Main.BAD_INPUT, r.status(), r.toString());
        assertTrue(r.err().contains("unknown option --frobnicate"), r.toString());
        assertTrue(r.err().contains("usage:"), r.toString());
    }

    @Test
    void infoOnAMissingFileNamesIt() {
        String missing = dir.resolve("nothing-here.fld").toString();
        assertBadInput(CliResult.run("info", missing), "no such file", missing);
    }

    @Test
    void infoOnAFolderSaysSo() {
        assertBadInput(CliResult.run("info", dir.toString()), dir.toString(), "folder");
    }

    @Test
    void infoOnACorruptFileNamesTheFile() throws Exception {
        Path junk = dir.resolve("junk.fld");
        Files.write(junk, "this is not a volume\n".getBytes(StandardCharsets.US_ASCII));
        assertBadInput(CliResult.run("info", junk.toString()), junk.toString());
    }

    @Test
    void infoOnATruncatedFieldFileNamesTheFile() throws Exception {
        // A valid header that promises 10*10*10 shorts, followed by only 6 bytes.
        String header = "# AVS field file\nndim=3\ndim1=10\ndim2=10\ndim3=10\nnspace=3\nveclen=1\n"
                + "data=short\nfield=uniform\n";
        byte[] h = header.getBytes(StandardCharsets.US_ASCII);
        byte[] bytes = new byte[h.length + 2 + 6];
        System.arraycopy(h, 0, bytes, 0, h.length);
        bytes[h.length] = 0x0C;
        bytes[h.length + 1] = 0x0C;
        Path truncated = dir.resolve("truncated.fld");
        Files.write(truncated, bytes);
        assertBadInput(CliResult.run("info", truncated.toString(), "--json"), truncated.toString());
    }

    @Test
    void badArgumentsForEachCommandAreBadInputWithUsage() {
        assertBadInput(CliResult.run("info"), "missing FILE", "usage: volvis info");
        assertBadInput(CliResult.run("info", "a.fld", "b.fld"), "expected one FILE", "usage: volvis info");
        assertBadInput(CliResult.run("info", "a.fld", "--jsn"), "unknown option --jsn");
        assertBadInput(CliResult.run("info", "a.raw", "--type", "uint16"), "need --dims");
        assertBadInput(CliResult.run("info", "a.raw", "--dims", "4,4"), "--dims");
        assertBadInput(CliResult.run("info", "a.raw", "--dims", "4,4,4", "--type", "float"), "--type", "float");
        assertBadInput(CliResult.run("info", "a.raw", "--dims", "4,4,4", "--endian", "middle"), "--endian");
        assertBadInput(CliResult.run("info", "a.raw", "--dims", "4,4,4", "--offset", "-3"), "--offset");

        String out = dir.resolve("out.fld").toString();
        assertBadInput(CliResult.run("generate", "cube", "--size", "8", "-o", out), "unknown kind 'cube'", "sphere");
        assertBadInput(CliResult.run("generate", "sphere", "-o", out), "missing --size");
        assertBadInput(CliResult.run("generate", "sphere", "--size", "1", "-o", out), "--size must be at least 2");
        assertBadInput(CliResult.run("generate", "sphere", "--size", "8"), "missing --output");
        assertBadInput(CliResult.run("generate", "sphere", "--size", "8", "-o", "x.raw"), "must end in .fld");

        assertBadInput(CliResult.run("render"), "missing SCENE.json");
        assertBadInput(CliResult.run("render", "scene.json"), "missing -o");
        assertBadInput(CliResult.run("render", "scene.json", "-o", "a.png", "--threads", "0"), "--threads");
        assertBadInput(CliResult.run("render", "scene.json", "-o", "a.png", "--repeat", "many"), "--repeat");
    }

    @Test
    void anInternalFailureIsExitOneWithoutAStackTrace() throws Exception {
        AppLauncher failing = new AppLauncher(AppLauncherTest.ThrowingApplication.class.getName(), () -> false);
        // any existing file will do: the fake application fails before reading it
        Path file = java.nio.file.Files.writeString(dir.resolve("any.fld"), "");
        CliResult r = capture(failing, file.toString());
        assertEquals(Main.INTERNAL_ERROR, r.status(), r.toString());
        assertTrue(r.err().contains("internal error"), r.toString());
        assertTrue(r.err().contains(AppLauncherTest.ThrowingApplication.MESSAGE), r.toString());
        if (System.getenv("VOLVIS_DEBUG") == null) {
            assertFalse(r.hasStackTrace(), r.toString());
        }
    }

    static CliResult capture(AppLauncher launcher, String... args) {
        var out = new java.io.ByteArrayOutputStream();
        var err = new java.io.ByteArrayOutputStream();
        AppLauncher.Outcome o;
        try (var po = new java.io.PrintStream(out, true, StandardCharsets.UTF_8);
             var pe = new java.io.PrintStream(err, true, StandardCharsets.UTF_8)) {
            o = Main.execute(args, po, pe, launcher);
        }
        return new CliResult(o.status(), out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }
}
