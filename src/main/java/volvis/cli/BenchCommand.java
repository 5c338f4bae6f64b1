package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import volvis.bench.BenchPlan;
import volvis.bench.BenchPlots;
import volvis.bench.BenchReport;
import volvis.bench.ResultCache;
import volvis.bench.SpeedVsError;

/**
 * {@code volvis bench [--quick] [--out DIR] [--threads T] [--cache DIR] [--data DIR]}: runs the
 * speed-against-error matrix and writes DIR/speed-vs-error.csv, DIR/speed-vs-error.md and the plots
 * (default DIR docs/bench). References are cached under target/bench-cache unless --cache says otherwise.
 */
public final class BenchCommand implements Command {
    static final String USAGE = "usage: volvis bench [--quick] [--out DIR] [--threads T] [--cache DIR] [--data DIR]";

    @Override
    public String name() {
        return "bench";
    }

    @Override
    public String usage() {
        return USAGE.substring("usage: volvis ".length());
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) {
        return run(args.toArray(new String[0]), out, err);
    }

    /** Runs the bench; returns 0 on success, 2 on bad arguments, 1 when the bench fails. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        boolean quick = false;
        Path home = AppLauncher.home();
        Path dir = home.resolve(Path.of("docs", "bench"));
        Path cache = home.resolve(Path.of("target", "bench-cache"));
        Path data = home.resolve(Path.of("..", "shared", "datasets", "real"));
        int threads = Runtime.getRuntime().availableProcessors();
        try {
            for (int i = 0; i < args.length; i++) {
                switch (args[i]) {
                    case "--quick" -> quick = true;
                    case "--out" -> dir = Path.of(value(args, ++i, "--out"));
                    case "--cache" -> cache = Path.of(value(args, ++i, "--cache"));
                    case "--data" -> data = Path.of(value(args, ++i, "--data"));
                    case "--threads" -> {
                        String t = value(args, ++i, "--threads");
                        try {
                            threads = Integer.parseInt(t);
                        } catch (NumberFormatException e) {
                            throw new IllegalArgumentException("--threads needs a whole number, got '" + t + "'");
                        }
                        if (threads < 1) {
                            throw new IllegalArgumentException("--threads must be at least 1, got " + threads);
                        }
                    }
                    case "-h", "--help" -> {
                        out.println(USAGE);
                        return 0;
                    }
                    default -> throw new IllegalArgumentException("unknown bench option '" + args[i] + "'");
                }
            }
        } catch (IllegalArgumentException e) {
            err.println("bench: " + e.getMessage());
            err.println(USAGE);
            return 2;
        }
        BenchPlan plan = quick ? BenchPlan.quick() : BenchPlan.full();
        try {
            SpeedVsError.Result result = new SpeedVsError(plan, threads, new ResultCache(cache), out).run(data);
            java.nio.file.Files.createDirectories(dir);
            List<String> plots = BenchPlots.write(result.rows(), dir);
            BenchReport.write(result, dir, plots);
            out.printf(Locale.ROOT, "bench: %d rows in %.0f s, written to %s%n", result.rows().size(), result.seconds(),
                    dir.resolve("speed-vs-error.md"));
            return 0;
        } catch (IOException | UncheckedIOException | IllegalStateException e) {
            err.println("bench: " + e.getMessage());
            return 1;
        }
    }

    private static String value(String[] args, int i, String option) {
        if (i >= args.length) {
            throw new IllegalArgumentException(option + " needs a value");
        }
        return args[i];
    }
}
