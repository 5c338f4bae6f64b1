package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

/** One sub-command of {@code volvis}. Bad arguments throw {@link UsageException}; bad input files throw IOException. */
interface Command {
    /** The word that selects this command, e.g. {@code info}. */
    String name();

    /** One usage line, without the leading {@code volvis}. */
    String usage();

    /** Runs the command on the arguments after its name; returns the exit status. */
    int run(List<String> args, PrintStream out, PrintStream err) throws IOException;

    /**
     * {@code file} when it is an existing regular file; else the exception the user should see, so that a
     * missing input reads the same whichever reader would have met it. {@code role} says what the file is for.
     */
    static Path requireFile(Path file, String role) throws IOException {
        if (!Files.exists(file)) {
            throw new NoSuchFileException(file.toString(), null, role);
        }
        if (Files.isDirectory(file)) {
            throw new FileSystemException(file.toString(), null, "is a folder, not a file (" + role + ")");
        }
        return file;
    }
}
