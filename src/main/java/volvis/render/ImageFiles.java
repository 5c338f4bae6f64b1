package volvis.render;

import java.awt.image.BufferedImage;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * Writes the renderer's ARGB frames as 8-bit RGB PNG files (SCENE.md's output; alpha dropped: a frame is
 * opaque over its background). Shared by the command line and the application's export.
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
        // Files.newOutputStream gives a clear NoSuchFileException/AccessDeniedException for a bad path.
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file))) {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException(file + ": no PNG writer available in this Java runtime");
            }
        }
    }
}
