package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CancellationException;
import volvis.bench.FrameTiming;
import volvis.render.ImageFiles;
import volvis.render.RaycastRenderer;
import volvis.render.GradientStorage;
import volvis.render.RenderOptions;
import volvis.render.RenderProgress;
import volvis.scene.Scene;
import volvis.scene.SceneFormatException;
import volvis.scene.SceneIO;
import volvis.render.UnrenderableSceneException;
import volvis.volume.MemoryCheck;
import volvis.volume.RawLayout;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * {@code volvis render SCENE.json -o OUT.png [--threads T] [--repeat N] [--early-termination A] [--gradients G]}: renders a
 * scene file (SCENE.md) at full quality. With {@code --repeat N} it renders once to warm up, then N timed
 * frames, and prints one summary line; {@code -o} is then optional. {@code --early-termination} moves the
 * accumulated opacity at which composite rays stop (for comparisons with renderers that stop earlier);
 * {@code --gradients stored|per-sample} fixes where gradients come from (for measurements: the pixels are the same);
 * {@code --dims} and the other raw options give the layout of a headerless volume whose name does not.
 * A long frame shows its progress on stderr ({@link ProgressLine}); Ctrl+C stops it without writing a file.
 */
final class RenderCommand implements Command {
    static final String USAGE = "render SCENE.json -o OUT.png [--threads T] [--repeat N] [--early-termination A]"
            + " [--gradients auto|stored|per-sample] " + RawLayoutOptions.USAGE;

    @Override
    public String name() {
        return "render";
    }

    @Override
    public String usage() {
        return USAGE;
    }

    @Override
    public int run(List<String> tokens, PrintStream out, PrintStream err) throws IOException {
        Set<String> declared = new java.util.HashSet<>(Set.of("--output", "--threads", "--repeat", "--early-termination",
                "--gradients"));
        declared.addAll(RawLayoutOptions.OPTIONS);
        Args args = Args.parse(tokens, declared, Set.of(), Map.of("-o", "--output"), USAGE);
        Path sceneFile = Path.of(args.onlyPositional("SCENE.json"));
        int threads = args.intValue("--threads", Runtime.getRuntime().availableProcessors(), 1);
        int repeat = args.intValue("--repeat", 0, 1);
        double earlyTermination = args.doubleValue("--early-termination", RenderOptions.DEFAULT_EARLY_TERMINATION, 0, 1);
        GradientStorage gradients = gradientStorage(args);
        Path output = args.value("--output") == null ? null : Path.of(args.value("--output"));
        if (output == null && repeat == 0) {
            throw args.problem("missing -o OUT.png");
        }
        if (output != null) {
            checkOutput(output, args);
        }

        Scene scene = SceneIO.read(Command.requireFile(sceneFile, "the scene file"));
        checkImageMemory(scene, sceneFile);
        Volume volume = readVolume(scene.volume(), sceneFile, args);
        RaycastRenderer renderer = new RaycastRenderer(volume);
        RenderOptions options = RenderOptions.full().withThreads(threads).withEarlyTermination(earlyTermination)
                .withGradientStorage(gradients);
        if (earlyTermination < RenderOptions.DEFAULT_EARLY_TERMINATION) {
            err.println(String.format(Locale.ROOT, "volvis render: rays stop at opacity %s, before SCENE.md's 1 - 1/512: "
                    + "pixels may differ from the scene's image by up to %.4f", args.value("--early-termination").trim(),
                    1 - earlyTermination));
        }

        int[] frame;
        Interruptible interruptible = new Interruptible();
        try {
            RenderProgress progress = new RenderProgress();
            try (ProgressLine line = new ProgressLine(progress::fraction, err, ProgressLine.Timing.DEFAULT)) {
                frame = renderer.render(scene, options, interruptible::requested, progress);
            }
            if (repeat > 0) {
                FrameTiming.Timed<int[]> timed = FrameTiming.measure(
                        () -> renderer.render(scene, options, interruptible::requested), 0, repeat, repeat, 0);
                frame = timed.frame();
                FrameTiming t = timed.timing();
                out.println(String.format(Locale.ROOT, "frames=%d median_ms=%.2f min_ms=%.2f max_ms=%.2f",
                        t.repeats(), t.medianMs(), t.minMs(), t.maxMs()));
            }
            if (output != null) {
                ImageFiles.writePng(frame, scene.width(), scene.height(), output);
            }
        } catch (UnrenderableSceneException e) { // the renderer refused the scene with this volume
            throw new SceneFormatException(sceneFile, e.getMessage(), e);
        } catch (OutOfMemoryError e) { // what the checks before the volume and the image did not foresee (gradients)
            throw new IOException(sceneFile + ": out of memory rendering " + volume.name() + " ("
                    + volume.dimX() + "x" + volume.dimY() + "x" + volume.dimZ() + "); the Java heap holds at most "
                    + (Runtime.getRuntime().maxMemory() >> 20) + " MiB: give Java more memory, e.g. JAVA_OPTS=-Xmx8g", e);
        } catch (IOException | RuntimeException e) { // a cancelled render, or a write the shutdown broke
            if (!(e instanceof CancellationException) && !interruptible.requested()) {
                throw e;
            }
            // said before the shutdown that waits for this command goes on and ends the JVM
            err.println("volvis render: interrupted: the render of " + sceneFile + " stopped"
                    + (output == null ? "" : "; " + output + " was not written"));
            return Main.INTERRUPTED;
        } finally {
            interruptible.close();
        }
        return 0;
    }

    /**
     * The scene's volume: with the layout the raw options give, if any (the scene's spacing, else 1, 1, 1); a
     * headerless file that nothing describes is refused with the likeliest layout to give.
     */
    private static Volume readVolume(Path file, Path sceneFile, Args args) throws IOException {
        Command.requireFile(file, "the volume named by " + sceneFile);
        RawLayout layout = RawLayoutOptions.from(args, file);
        if (layout != null) {
            return VolumeIO.readRaw(file, layout);
        }
        if (RawLayoutOptions.layoutUnknown(file)) {
            List<volvis.volume.RankedLayout> ranked = VolumeIO.guessRawLayouts(file);
            throw new IOException(RawLayoutOptions.unknownLayoutMessage(file, ranked, "'volvis info " + file
                    + "' lists the likeliest of its " + ranked.size() + " layouts"));
        }
        return VolumeIO.read(file);
    }

    /** Fails before the (possibly long) render when the PNG could not be written anyway. */
    private static void checkOutput(Path output, Args args) throws IOException {
        Path name = output.getFileName();
        if (name == null || !name.toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw args.problem("render writes PNG files: the output name must end in .png, got " + output);
        }
        if (Files.isDirectory(output)) {
            throw args.problem("the output " + output + " is a folder, not a file name");
        }
        Path folder = output.toAbsolutePath().getParent();
        if (folder != null && !Files.isDirectory(folder)) {
            throw new NoSuchFileException(folder.toString(), null, "the output folder does not exist");
        }
    }

    /** The frame's pixels and the PNG's copy of them must fit the heap beside the volume (checked before reading it). */
    private static void checkImageMemory(Scene scene, Path sceneFile) throws SceneFormatException {
        long bytes = 8L * scene.width() * scene.height();
        if (!MemoryCheck.fits(bytes)) {
            throw new SceneFormatException(sceneFile, "'image' " + scene.width() + "x" + scene.height()
                    + " is too large for this Java heap: its pixels " + MemoryCheck.shortfall(bytes));
        }
    }

    private static GradientStorage gradientStorage(Args args) {
        String given = args.value("--gradients");
        if (given == null) {
            return GradientStorage.AUTO;
        }
        return switch (given.trim()) {
            case "auto" -> GradientStorage.AUTO;
            case "stored" -> GradientStorage.STORED;
            case "per-sample" -> GradientStorage.PER_SAMPLE;
            default -> throw args.problem("--gradients " + volvis.volume.UserText.quote(given)
                    + ": expected auto, stored or per-sample");
        };
    }
}
