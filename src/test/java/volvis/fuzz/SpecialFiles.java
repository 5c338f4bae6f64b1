package volvis.fuzz;

import java.io.FileOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/** FIFOs and links to devices, for the odd-path cases. */
final class SpecialFiles {
    private SpecialFiles() {
    }

    /** Makes a FIFO with mkfifo; false when that is not possible here. */
    static boolean mkfifo(Path path) {
        try {
            Process p = new ProcessBuilder("mkfifo", path.toString()).redirectErrorStream(true).start();
            return p.waitFor(10, TimeUnit.SECONDS) && p.exitValue() == 0 && Files.exists(path);
        } catch (IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    /** Releases a reader blocked opening {@code fifo}: opens it for writing and closes it at once (reader sees EOF). */
    static Runnable unblockReader(Path fifo) {
        return () -> {
            Thread t = new Thread(() -> {
                try (FileOutputStream out = new FileOutputStream(fifo.toFile())) {
                    out.flush();
                } catch (IOException ignored) {
                    // nobody is waiting any more
                }
            }, "fuzz-fifo-unblock");
            t.setDaemon(true);
            t.start();
        };
    }

    /** A symbolic link {@code link} → {@code target}; false where links cannot be made. */
    static boolean symlink(Path link, Path target) {
        try {
            Files.createSymbolicLink(link, target);
            return true;
        } catch (IOException | UnsupportedOperationException e) {
            return false;
        }
    }
}
