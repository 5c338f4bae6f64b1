package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The {@code volvis} command line. {@link #run} does the work and returns the exit status, so that tests
 * run commands in-process: 0 success, 2 bad input (arguments, missing or unreadable files, bad volumes or
 * scenes), 1 internal failure.
 */
public final class Main {
    static final int OK = 0;
    static final int INTERNAL_ERROR = 1;
    static final int BAD_INPUT = 2;
    /** A command stopped by Ctrl+C, as shells report SIGINT; it wrote nothing. */
    static final int INTERRUPTED = 130;
    /**
     * The longest message printed: a guard, since messages are written short (about 300 characters besides
     * the paths they name); a longer one is cut in the middle ({@link #oneLine}).
     */
    static final int MAX_MESSAGE = 500;

    private static final Set<String> HELP = Set.of("help", "-h", "--help");
    private static final Map<String, Command> COMMANDS = new LinkedHashMap<>();

    static {
        for (Command c : List.of(new InfoCommand(), new GenerateCommand(), new RenderCommand(), new BenchCommand())) {
            COMMANDS.put(c.name(), c);
        }
    }

    private Main() {
    }

    public static void main(String[] args) {
        AppLauncher.Outcome outcome = execute(args, System.out, System.err, new AppLauncher());
        if (!outcome.started()) {
            System.exit(outcome.status());
        }
        // The desktop application runs on its own threads and exits when its window closes.
    }

    /** Runs one command line; returns the exit status. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        return execute(args, out, err, new AppLauncher()).status();
    }

    static AppLauncher.Outcome execute(String[] args, PrintStream out, PrintStream err, AppLauncher launcher) {
        List<String> tokens = Arrays.asList(args);
        String commandName = null;
        try {
            if (tokens.isEmpty()) {
                return launcher.open(tokens, out, err);
            }
            String first = tokens.get(0);
            List<String> rest = tokens.subList(1, tokens.size());
            if (HELP.contains(first)) {
                out.print(usage());
                return done(OK);
            }
            Command command = COMMANDS.get(first);
            if (command != null) {
                commandName = command.name();
                if (rest.contains("-h") || rest.contains("--help")) {
                    out.println("usage: volvis " + command.usage());
                    return done(OK);
                }
                return done(command.run(rest, out, err));
            }
            if (first.isBlank()) {
                err.println("volvis: an empty argument is neither a command nor a file; run 'volvis help' for usage");
                return done(BAD_INPUT);
            }
            if (first.startsWith("-")) {
                err.println("volvis: unknown option " + first);
                err.print(usage());
                return done(BAD_INPUT);
            }
            if (!Files.exists(Path.of(first))) {
                err.println("volvis: '" + first + "' is neither a command (" + String.join(", ", COMMANDS.keySet())
                        + ") nor an existing file; run 'volvis help' for usage");
                return done(BAD_INPUT);
            }
            if (Files.isDirectory(Path.of(first))) {
                err.println("volvis: '" + first + "' is a folder; give a volume or a .json scene file");
                return done(BAD_INPUT);
            }
            return launcher.open(tokens, out, err);
        } catch (UsageException e) {
            err.println(oneLine("volvis" + (commandName == null ? "" : " " + commandName) + ": " + e.getMessage()));
            err.println("usage: volvis " + e.usage());
            return done(BAD_INPUT);
        } catch (IllegalArgumentException e) {
            err.println(oneLine("volvis: " + e.getMessage()));
            return done(BAD_INPUT);
        } catch (IOException e) {
            err.println(oneLine("volvis: " + describe(e)));
            return done(BAD_INPUT);
        } catch (UncheckedIOException e) {
            err.println(oneLine("volvis: " + describe(e.getCause())));
            return done(BAD_INPUT);
        } catch (OutOfMemoryError e) {
            // not a bug but a limit: the checks before each large allocation did not foresee this one
            err.println("volvis" + (commandName == null ? "" : " " + commandName) + ": out of memory (the Java heap"
                    + " holds at most " + (Runtime.getRuntime().maxMemory() >> 20) + " MiB); give Java more memory,"
                    + " e.g. JAVA_OPTS=-Xmx8g");
            return done(BAD_INPUT);
        } catch (RuntimeException e) {
            err.println(oneLine("volvis: internal error: " + e));
            if (debug()) {
                e.printStackTrace(err);
            } else {
                err.println("(set VOLVIS_DEBUG=1 for the stack trace)");
            }
            return done(INTERNAL_ERROR);
        }
    }

    /** The usage of every command. */
    static String usage() {
        StringBuilder s = new StringBuilder();
        s.append("VolVis: volume rendering (desktop application and command line)\n\n");
        s.append("usage:\n");
        s.append("  volvis                open the desktop application on the bundled default dataset\n");
        s.append("  volvis FILE           open a volume or a .json scene in the desktop application\n");
        for (Command c : COMMANDS.values()) {
            s.append("  volvis ").append(c.usage()).append('\n');
        }
        s.append("  volvis help           this text; 'volvis COMMAND --help' for one command\n\n");
        s.append("exit status: 0 success, 1 internal error, 2 bad input (arguments, files, volumes, scenes)\n");
        return s.toString();
    }

    /**
     * {@code message} on one line of at most {@link #MAX_MESSAGE} characters: a longer one keeps its start
     * (the file) and its end (the problem) around a "…".
     */
    static String oneLine(String message) {
        String line = message.replaceAll("[\\r\\n\\t]+", " ");
        if (line.length() <= MAX_MESSAGE) {
            return line;
        }
        int tail = MAX_MESSAGE / 2;
        return line.substring(0, MAX_MESSAGE - tail - 1) + "…" + line.substring(line.length() - tail);
    }

    /** A one-line message for a failed file operation, naming the file. */
    private static String describe(IOException e) {
        if (e instanceof NoSuchFileException n) {
            return "no such file: " + n.getFile() + (n.getReason() == null ? "" : " (" + n.getReason() + ")");
        }
        if (e instanceof AccessDeniedException a) {
            return "permission denied: " + a.getFile();
        }
        return e.getMessage() != null ? e.getMessage() : e.toString();
    }

    private static boolean debug() {
        String v = System.getenv("VOLVIS_DEBUG");
        return v != null && !v.isEmpty() && !v.equals("0");
    }

    private static AppLauncher.Outcome done(int status) {
        return new AppLauncher.Outcome(status, false);
    }
}
