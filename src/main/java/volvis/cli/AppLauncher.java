package volvis.cli;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.BooleanSupplier;

/**
 * {@code volvis [FILE]}: opens the desktop application on FILE (a volume or a .json scene), or on the
 * bundled default dataset. The application is found by reflection, so that the command line builds and
 * runs without the GUI classes and without a display.
 */
final class AppLauncher {
    static final String APPLICATION_CLASS = "volvis.gui.VolVisApplication";
    static final String DEFAULT_DATASET = "datasets/ct_phantom_96x96x72_uint16.fld";

    /** What happened: the exit status, and whether the application now runs (then the JVM must not exit). */
    record Outcome(int status, boolean started) {
    }

    private final String applicationClass;
    private final BooleanSupplier headless;

    AppLauncher() {
        this(APPLICATION_CLASS, GraphicsEnvironment::isHeadless);
    }

    /** For tests: another application class and display check. */
    AppLauncher(String applicationClass, BooleanSupplier headless) {
        this.applicationClass = applicationClass;
        this.headless = headless;
    }

    /** The folder VolVis is installed in: the launcher sets {@code volvis.home}; else the current folder. */
    static Path home() {
        return Path.of(System.getProperty("volvis.home", ""));
    }

    Outcome open(List<String> files, PrintStream out, PrintStream err) throws IOException {
        if (files.size() > 1) {
            throw new UsageException("expected at most one FILE, got " + files.size() + ": " + String.join(" ", files),
                    "[FILE]");
        }
        Method main = findMain();
        if (main == null) {
            err.print(Main.usage());
            err.println();
            err.println("volvis: the desktop application (" + applicationClass + ") is not available in this build;"
                    + " the commands above work without it.");
            return new Outcome(2, false);
        }
        if (headless.getAsBoolean()) {
            err.println("volvis: no display: the desktop application needs one (is DISPLAY set? on a server use"
                    + " xvfb-run); info, generate and render work without a display.");
            return new Outcome(2, false);
        }
        Path file = files.isEmpty() ? home().resolve(DEFAULT_DATASET) : Path.of(files.get(0));
        if (!Files.exists(file)) {
            throw new NoSuchFileException(file.toString(), null,
                    files.isEmpty() ? "the bundled default dataset is missing" : null);
        }
        invoke(main, file.toAbsolutePath().normalize().toString());
        return new Outcome(0, true);
    }

    /** The application's {@code public static void main(String[])}, or null when the class is not there. */
    private Method findMain() {
        try {
            Method m = Class.forName(applicationClass).getMethod("main", String[].class);
            return Modifier.isStatic(m.getModifiers()) ? m : null;
        } catch (ClassNotFoundException | NoSuchMethodException e) {
            return null;
        }
    }

    private static void invoke(Method main, String file) throws IOException {
        try {
            main.invoke(null, (Object) new String[] {file});
        } catch (IllegalAccessException e) {
            throw new IllegalStateException("cannot call " + main, e);
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof IOException io) {
                throw io;
            } else if (cause instanceof RuntimeException re) {
                throw re;
            } else if (cause instanceof Error error) {
                throw error;
            }
            throw new IllegalStateException("the desktop application failed", cause);
        }
    }
}
