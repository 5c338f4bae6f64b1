package volvis.gui;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import volvis.render.RaycastRenderer;
import volvis.render.RenderLimits;
import volvis.render.RenderOptions;
import volvis.scene.SceneFormatException;
import volvis.scene.SceneIO;
import volvis.render.UnrenderableSceneException;
import volvis.scene.Scene;
import volvis.volume.RawLayout;
import volvis.volume.ChannelCountMismatchException;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * Reads volumes and scenes off the event thread (also the value range and histogram, so the
 * panels open at once) and hands the result to the model; a failure leaves the model untouched
 * and its message goes to the error consumer.
 */
public final class VolumeLoader {
    /** What a successful load produces. */
    public record Loaded(Volume volume, Path file, String format, Scene scene) {
    }

    private final Consumer<String> onError;
    private final Consumer<Boolean> onBusy;

    public VolumeLoader(Consumer<String> onError, Consumer<Boolean> onBusy) {
        this.onError = onError;
        this.onBusy = onBusy;
    }

    /** Whether opening this file needs the raw layout dialog first: neither its name nor a sidecar describes it. */
    public static boolean needsLayout(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".raw") && !VolumeIO.rawLayoutKnown(file)
                && !Files.exists(file.resolveSibling(stripExtension(file.getFileName().toString()) + ".mhd"));
    }

    /**
     * Loads a volume; {@code layout} for a headerless file the user described, else empty.
     * {@code sceneFor} makes the scene for the new volume. The future completes (on the event thread)
     * after the model was updated, or exceptionally after the error was reported.
     */
    public CompletableFuture<Loaded> loadVolume(Path file, Optional<RawLayout> layout,
                                                java.util.function.Function<Volume, Scene> sceneFor) {
        return loadVolume(file, layout, VolumeIO.ReadOptions.DEFAULT, sceneFor);
    }

    /**
     * As {@link #loadVolume(Path, Optional, java.util.function.Function)} with reader options. A
     * {@link ChannelCountMismatchException} is not reported here: the caller offers the one-channel reading.
     */
    public CompletableFuture<Loaded> loadVolume(Path file, Optional<RawLayout> layout, VolumeIO.ReadOptions options,
                                                java.util.function.Function<Volume, Scene> sceneFor) {
        return run(() -> {
            Volume v = layout.isPresent() ? VolumeIO.readRaw(file, layout.get()) : VolumeIO.read(file, options);
            Scene s = sceneFor.apply(v);
            requireRenderable(s, v, file);
            prepare(v);
            return new Loaded(v, file, formatName(file, layout.isPresent()), s);
        });
    }

    /** Loads a scene file and the volume it names. */
    public CompletableFuture<Loaded> loadScene(Path sceneFile) {
        return run(() -> {
            Scene s = SceneIO.read(sceneFile);
            Volume v = VolumeIO.read(s.volume());
            requireRenderable(s, v, sceneFile);
            prepare(v);
            return new Loaded(v, s.volume(), formatName(s.volume(), false), s);
        });
    }

    /**
     * Refuses, before it replaces what is shown, a scene whose rays would take more samples than the renderer
     * allows (a step far too small, or a spacing so uneven that the default step is); {@code file} is what the
     * user opened.
     */
    private static void requireRenderable(Scene scene, Volume volume, Path file) throws SceneFormatException {
        try {
            RenderLimits.checkRayWork(scene, volume, RenderOptions.full());
        } catch (UnrenderableSceneException e) {
            throw new SceneFormatException(file, e.getMessage(), e);
        }
    }

    private interface Job {
        Loaded call() throws IOException;
    }

    private CompletableFuture<Loaded> run(Job job) {
        CompletableFuture<Loaded> result = new CompletableFuture<>();
        onBusy.accept(true);
        new SwingWorker<Loaded, Void>() {
            @Override
            protected Loaded doInBackground() throws IOException {
                return job.call();
            }

            @Override
            protected void done() {
                onBusy.accept(false);
                try {
                    result.complete(get());
                } catch (ExecutionException e) {
                    Throwable cause = e.getCause() != null ? e.getCause() : e;
                    if (!(cause instanceof ChannelCountMismatchException)) {
                        onError.accept(message(cause));
                    }
                    result.completeExceptionally(cause);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    result.completeExceptionally(e);
                }
            }
        }.execute();
        return result;
    }

    /** What the user reads for a failed load: the reader's own message. */
    static String message(Throwable t) {
        if (t instanceof OutOfMemoryError) {
            return "Not enough memory to load this volume.";
        }
        if (t instanceof java.nio.file.NoSuchFileException e) {
            return "Cannot open " + e.getFile() + ": the file does not exist.";
        }
        if (t instanceof java.nio.file.AccessDeniedException e) {
            return "Cannot open " + e.getFile() + ": permission denied.";
        }
        String m = t.getMessage();
        return m == null || m.isBlank() ? t.getClass().getSimpleName() : m;
    }

    private static void prepare(Volume v) {
        v.min();
        v.histogram();
    }

    private static String formatName(Path file, boolean raw) {
        if (raw) {
            return "raw";
        }
        try {
            return VolumeIO.detectFormat(file).key();
        } catch (IOException | RuntimeException e) {
            String name = file.getFileName().toString();
            int dot = name.lastIndexOf('.');
            return dot < 0 ? "" : name.substring(dot + 1).toLowerCase(Locale.ROOT);
        }
    }

    private static String stripExtension(String name) {
        int dot = name.lastIndexOf('.');
        return dot < 0 ? name : name.substring(0, dot);
    }
}
