package volvis.cli;

/** A command stopped by Ctrl+C; it wrote nothing. Exit status 130, as shells report SIGINT. */
final class InterruptedByUser extends RuntimeException {
    private static final long serialVersionUID = 1L;

    InterruptedByUser(String what) {
        super("interrupted: " + what);
    }
}
