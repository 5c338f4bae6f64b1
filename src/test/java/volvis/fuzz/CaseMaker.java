package volvis.fuzz;

import java.io.IOException;
import java.nio.file.Path;

/** Builds one case's files in its own folder; null when the case cannot be set up here (no mkfifo, say). */
@FunctionalInterface
interface CaseMaker {
    CliCase make(Path dir, String tag) throws IOException;
}
