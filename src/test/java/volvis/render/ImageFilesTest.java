package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ImageFilesTest {
    @TempDir
    Path dir;

    @Test
    void writesEveryPixelAsEightBitRgbTopRowFirst() throws Exception {
        int w = 7;
        int h = 5;
        int[] argb = new int[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                // distinct channels per pixel; a translucent alpha that the PNG must drop
                argb[x + w * y] = (0x80 << 24) | ((x * 36) << 16) | ((y * 50) << 8) | ((x * y * 7) & 0xFF);
            }
        }
        Path file = dir.resolve("frame.png");
        ImageFiles.writePng(argb, w, h, file);

        BufferedImage read = ImageIO.read(file.toFile());
        assertEquals(w, read.getWidth());
        assertEquals(h, read.getHeight());
        assertFalse(read.getColorModel().hasAlpha());
        assertEquals(3, read.getColorModel().getNumComponents());
        assertEquals(8, read.getColorModel().getComponentSize(0));
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                assertEquals(argb[x + w * y] & 0xFFFFFF, read.getRGB(x, y) & 0xFFFFFF, "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void rejectsAPixelCountThatDoesNotMatchTheSize() {
        assertThrows(IllegalArgumentException.class, () -> ImageFiles.writePng(new int[11], 3, 4, dir.resolve("a.png")));
    }

    @Test
    void aMissingFolderIsNamed() {
        Path file = dir.resolve("no-such-folder").resolve("a.png");
        NoSuchFileException e = assertThrows(NoSuchFileException.class,
                () -> ImageFiles.writePng(new int[4], 2, 2, file));
        assertEquals(file.toString(), e.getFile());
    }
}
