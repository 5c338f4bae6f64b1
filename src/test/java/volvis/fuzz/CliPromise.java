package volvis.fuzz;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;

/**
 * The command line's promise on bad input (README, docs/cli.md): status 0 or 2, never 1, never an
 * exception or a hang; on status 2 one short message on stderr naming the file (and the key, where the
 * mutation targeted one), no stack trace, nothing on stdout.
 */
final class CliPromise {
    /** The longest acceptable error message, without its usage lines. */
    static final int MAX_MESSAGE_CHARS = 300;

    private static final Pattern EXCEPTION_NAME = Pattern.compile(
            "\\b(java|javax|sun|jdk|com\\.google)\\.[\\w.$]+|\\b\\w+(Exception|Error)\\b");

    private CliPromise() {
    }

    /** Every way {@code run} breaks the promise for {@code c}; empty when it keeps it. */
    static List<String> violations(CliCase c, CliRun run) {
        List<String> v = new ArrayList<>();
        if (run.timedOut()) {
            v.add("no answer within the time limit (hang or far too slow), after " + run.millis() + " ms");
            return v;
        }
        if (run.thrown() != null) {
            v.add("an exception escaped Main.run: " + run.thrown());
            return v;
        }
        if (run.status() != 0 && run.status() != 2) {
            v.add("exit status " + run.status() + " (expected 0 or 2)");
        }
        if (run.err().contains("\tat ") || run.out().contains("\tat ")) {
            v.add("a stack trace reached the user");
        }
        if (run.status() == 0) {
            if (c.expectError()) {
                v.add("bad input accepted (exit 0)");
            }
            return v;
        }
        String message = message(run.err());
        if (message.isBlank()) {
            v.add("no error message on stderr");
        }
        if (!run.out().isEmpty()) {
            v.add("stdout is not empty on error (" + run.out().length() + " chars)");
        }
        if (message.length() > MAX_MESSAGE_CHARS) {
            v.add("the message is " + message.length() + " chars long (at most " + MAX_MESSAGE_CHARS + ")");
        }
        if (EXCEPTION_NAME.matcher(message).find()) {
            v.add("the message shows a Java class or exception name");
        }
        if (!c.fileNames().isEmpty() && c.fileNames().stream().noneMatch(message::contains)) {
            v.add("the message does not name the file (" + String.join(" or ", c.fileNames()) + ")");
        }
        if (c.key() != null && !c.key().isBlank() && !message.contains(c.key())) {
            v.add("the message does not name the key '" + c.key() + "'");
        }
        return v;
    }

    /**
     * stderr without the usage block that may follow a message: a line starting {@code usage:} and the
     * indented or blank lines after it.
     */
    static String message(String err) {
        StringBuilder s = new StringBuilder();
        boolean inUsage = false;
        for (String line : err.split("\\R", -1)) {
            if (line.startsWith("usage:")) {
                inUsage = true;
                continue;
            }
            if (inUsage && (line.isBlank() || Character.isWhitespace(line.charAt(0)))) {
                continue;
            }
            inUsage = false;
            if (!line.isEmpty()) {
                s.append(s.length() == 0 ? "" : "\n").append(line);
            }
        }
        return s.toString();
    }
}
