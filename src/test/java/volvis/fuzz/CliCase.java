package volvis.fuzz;

import java.util.List;

/**
 * One mutant command line and what its error message must mention.
 *
 * @param family     the input family, for the per-family counts (fld, nrrd, scene, cli, ...)
 * @param description what was mutated, in words, for the failure report
 * @param args       the command line after {@code volvis}
 * @param fileNames  names of the files involved: an error message must contain at least one (empty: no file)
 * @param key        a key or option the error message must name when the status is 2 (null: none known)
 * @param expectError whether the input is surely bad, so that status 0 means it was wrongly accepted
 * @param onTimeout  called when the case hangs, to unblock it (e.g. opening a FIFO it waits on)
 */
record CliCase(String family, String description, List<String> args, List<String> fileNames, String key,
               boolean expectError, Runnable onTimeout) {

    CliCase {
        args = List.copyOf(args);
        fileNames = List.copyOf(fileNames);
        onTimeout = onTimeout == null ? () -> { } : onTimeout;
    }

    CliCase(String family, String description, List<String> args, List<String> fileNames, String key) {
        this(family, description, args, fileNames, key, false, null);
    }

    CliCase expectingError(boolean expect) {
        return new CliCase(family, description, args, fileNames, key, expect, onTimeout);
    }

    CliCase withOnTimeout(Runnable action) {
        return new CliCase(family, description, args, fileNames, key, expectError, action);
    }

    /** The command line as one could type it (arguments with spaces or odd characters quoted). */
    String commandLine() {
        StringBuilder s = new StringBuilder("volvis");
        for (String a : args) {
            String shown = a.length() > 120 ? a.substring(0, 120) + "...(" + a.length() + " chars)" : a;
            s.append(' ').append(shown.matches("[A-Za-z0-9_./=,:+-]+") ? shown : "'" + shown + "'");
        }
        return s.toString();
    }
}
