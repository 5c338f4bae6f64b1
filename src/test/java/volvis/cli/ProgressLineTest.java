package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

/** The progress line of a long render: what it says, and that a short frame says nothing. */
class ProgressLineTest {
    private static final ProgressLine.Timing QUICK = new ProgressLine.Timing(20, 100, 40);

    @Test
    void aSlowFrameReportsItsShareAndTheTimeLeftThenItsEnd() throws Exception {
        AtomicReference<Double> done = new AtomicReference<>(0.0);
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream err = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        try (ProgressLine line = new ProgressLine(done::get, err, QUICK)) {
            waitFor(bytes, "no ray finished yet");
            done.set(0.25);
            waitFor(bytes, "25% of the frame");
            done.set(1.0);
        }
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("left (Ctrl+C stops it)"), text);
        assertTrue(text.lines().reduce((a, b) -> b).orElse("").startsWith("volvis render: frame done in"), text);
    }

    @Test
    void aFrameThatWillBeQuickPrintsNothing() throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream err = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        // 90 % done after 20 ms or more: the whole frame takes well under the 100 ms of a long one
        try (ProgressLine line = new ProgressLine(() -> 0.9, err, new ProgressLine.Timing(20, 10_000, 40))) {
            Thread.sleep(200);
        }
        assertEquals("", bytes.toString(StandardCharsets.UTF_8));
    }

    @Test
    void durationsReadAsAPersonWritesThem() {
        assertEquals("4 s", ProgressLine.duration(4_200));
        assertEquals("2 min 05 s", ProgressLine.duration(125_000));
        assertEquals("1 h 03 min", ProgressLine.duration(3_780_000));
    }

    private static void waitFor(ByteArrayOutputStream bytes, String text) throws InterruptedException {
        long deadline = System.nanoTime() + 10_000_000_000L;
        while (!bytes.toString(StandardCharsets.UTF_8).contains(text)) {
            assertTrue(System.nanoTime() < deadline, "no line with '" + text + "' in 10 s: " + bytes);
            Thread.sleep(10);
        }
    }
}
