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
import javax.imageio.ImageIO;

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
        Path partial = folder.resolve("." + target.getFileName() + ".part");
        try {
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(partial))) {
                write(image, out);
            }
            Files.move(partial, target, StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            Files.deleteIfExists(partial);
            throw new IOException(file + ": cannot be written: " + reason(e), e);
        }
    }

    private static void write(BufferedImage image, OutputStream out) throws IOException {
        if (!ImageIO.write(image, "png", out)) {
            throw new IOException("no PNG writer available in this Java runtime");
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
