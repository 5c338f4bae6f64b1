package volvis.render;

import java.awt.image.BufferedImage;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import javax.imageio.ImageIO;
import javax.imageio.stream.ImageOutputStream;
import javax.imageio.stream.MemoryCacheImageOutputStream;

/**
 * Writes the renderer's ARGB frames as 8-bit RGB PNG files (SCENE.md's output; alpha dropped: a frame is
 * opaque over its background). Shared by the command line and the application's export. The image is
 * written beside the target and moved over it when complete, so a failed or interrupted write (a full
 * disk, Ctrl+C) leaves no truncated PNG and keeps an earlier file of that name.
 */
public final class ImageFiles {
    private ImageFiles() {
    }

    public static void writePng(int[] argb, int width, int height, Path file) throws IOException {
        if (width < 1 || height < 1 || (long) width * height != argb.length) {
            throw new IllegalArgumentException("a " + width + "x" + height + " image needs " + (long) width * height
                    + " pixels, got " + argb.length);
        }
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, width, height, argb, 0, width);
        Path target = Files.isSymbolicLink(file) && Files.exists(file) ? file.toRealPath() : file;
        if (Files.exists(target) && !Files.isRegularFile(target)) { // a device or a FIFO: no file to replace
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(target))) {
                write(image, out);
            } catch (IOException e) {
                throw new IOException(file + ": cannot be written: " + reason(e), e);
            }
            return;
        }
        Path folder = target.toAbsolutePath().getParent();
        if (!Files.isDirectory(folder)) {
            throw new NoSuchFileException(file.toString(), null, "the folder does not exist");
        }
        // a new name, created exclusively (never an existing file or link), with the permissions a plain new
        // file gets; removed at exit if the JVM stops in the middle of the write
        Path partial = folder.resolve("." + target.getFileName() + "." + Long.toHexString(System.nanoTime()) + ".part");
        partial.toFile().deleteOnExit();
        boolean created = false;
        boolean moved = false;
        try {
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(partial, StandardOpenOption.CREATE_NEW,
                    StandardOpenOption.WRITE))) {
                created = true;
                write(image, out);
            }
            Files.move(partial, target, StandardCopyOption.REPLACE_EXISTING);
            moved = true;
        } catch (IOException e) {
            throw new IOException(file + ": cannot be written: " + reason(e), e);
        } finally {
            if (created && !moved) {
                Files.deleteIfExists(partial);
            }
        }
    }

    /** PNG through an in-memory cache: ImageIO's default file cache registers a shutdown hook per stream. */
    private static void write(BufferedImage image, OutputStream out) throws IOException {
        try (ImageOutputStream stream = new MemoryCacheImageOutputStream(out)) {
            if (!ImageIO.write(image, "png", stream)) {
                throw new IOException("no PNG writer available in this Java runtime");
            }
        }
    }

    /** What went wrong, without the path (the message names the file already) or a stack trace. */
    private static String reason(IOException e) {
        Throwable t = e;
        while (t.getCause() instanceof IOException && t.getMessage() != null && t.getMessage().startsWith("Error writing")) {
            t = t.getCause(); // ImageIO wraps the stream's own failure ("No space left on device")
        }
        if (t instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return t.getMessage() != null ? t.getMessage() : t.getClass().getSimpleName();
    }
}
