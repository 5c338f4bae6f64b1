package volvis.cli;

/** A command line that does not fit the command's usage; {@link Main} prints the message and the usage (exit 2). */
final class UsageException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    private final String usage;

    UsageException(String problem, String usage) {
        super(problem);
        this.usage = usage;
    }

    /** The usage line of the command that rejected the arguments. */
    String usage() {
        return usage;
    }
}
