package volvis.cli;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;
import volvis.volume.UserText;

/**
 * The parsed arguments of one command: positionals, options with a value ({@code --threads 4} or
 * {@code --threads=4}) and flags ({@code --json}). Anything the command did not declare is an error,
 * so a misspelled option never passes silently.
 */
final class Args {
    private final List<String> positionals;
    private final Map<String, String> values;
    private final Set<String> flags;
    private final String usage;

    private Args(List<String> positionals, Map<String, String> values, Set<String> flags, String usage) {
        this.positionals = positionals;
        this.values = values;
        this.flags = flags;
        this.usage = usage;
    }

    /**
     * Parses {@code tokens}. {@code valueOptions} and {@code flagOptions} name the declared options
     * (with their dashes); {@code aliases} maps short spellings such as {@code -o} to the long ones.
     */
    static Args parse(List<String> tokens, Set<String> valueOptions, Set<String> flagOptions,
                      Map<String, String> aliases, String usage) {
        List<String> positionals = new ArrayList<>();
        Map<String, String> values = new HashMap<>();
        Set<String> flags = new HashSet<>();
        for (int i = 0; i < tokens.size(); i++) {
            String token = tokens.get(i);
            if (!token.startsWith("-") || token.equals("-")) {
                positionals.add(token);
                continue;
            }
            String name = token;
            String inlineValue = null;
            int eq = token.indexOf('=');
            if (token.startsWith("--") && eq > 2) {
                name = token.substring(0, eq);
                inlineValue = token.substring(eq + 1);
            }
            name = aliases.getOrDefault(name, name);
            if (flagOptions.contains(name)) {
                if (inlineValue != null) {
                    throw new UsageException(name + " takes no value", usage);
                }
                flags.add(name);
            } else if (valueOptions.contains(name)) {
                String value = inlineValue;
                if (value == null) {
                    if (i + 1 >= tokens.size()) {
                        throw new UsageException(name + " needs a value", usage);
                    }
                    value = tokens.get(++i);
                }
                if (values.put(name, value) != null) {
                    throw new UsageException(name + " is given twice", usage);
                }
            } else {
                throw new UsageException("unknown option " + token, usage);
            }
        }
        return new Args(positionals, values, flags, usage);
    }

    List<String> positionals() {
        return positionals;
    }

    /** The single positional argument the command requires, named {@code what} in the message. */
    String onlyPositional(String what) {
        if (positionals.isEmpty()) {
            throw new UsageException("missing " + what, usage);
        }
        if (positionals.size() > 1) {
            throw new UsageException("expected one " + what + ", got " + positionals.size() + ": "
                    + String.join(" ", positionals), usage);
        }
        return positionals.get(0);
    }

    boolean has(String option) {
        return flags.contains(option) || values.containsKey(option);
    }

    String value(String option) {
        return values.get(option);
    }

    String required(String option) {
        String v = values.get(option);
        if (v == null) {
            throw new UsageException("missing " + option, usage);
        }
        return v;
    }

    /** The integer value of {@code option}, {@code fallback} when absent; it must be at least {@code min}. */
    int intValue(String option, int fallback, int min) {
        Integer n = parsed(option, Integer::parseInt, "an integer");
        if (n == null) {
            return fallback;
        }
        if (n < min) {
            throw new UsageException(option + " must be at least " + min + ", got " + n, usage);
        }
        return n;
    }

    /** The number value of {@code option}, {@code fallback} when absent; it must lie in (lo, hi]. */
    double doubleValue(String option, double fallback, double lo, double hi) {
        Double x = parsed(option, Args::decimal, "a number in (" + fmt(lo) + ", " + fmt(hi) + "]");
        if (x == null) {
            return fallback;
        }
        if (!(x > lo && x <= hi)) {
            throw new UsageException(option + " must lie in (" + fmt(lo) + ", " + fmt(hi) + "], got " + values.get(option).trim(), usage);
        }
        return x;
    }

    /** The value of {@code option} parsed (trimmed), or null when absent; a value that does not parse is a usage error. */
    private <T> T parsed(String option, Function<String, T> parse, String kind) {
        String v = values.get(option);
        if (v == null) {
            return null;
        }
        try {
            return parse.apply(v.trim());
        } catch (NumberFormatException e) {
            throw new UsageException(option + " must be " + kind + ", got " + UserText.quote(v), usage);
        }
    }

    /** A plain finite decimal, as the volume readers take them (no hex floats, NaN or Infinity). */
    private static double decimal(String text) {
        double d = UserText.parseDecimal(text);
        if (Double.isNaN(d)) {
            throw new NumberFormatException(text);
        }
        return d;
    }

    private static String fmt(double x) {
        return x == Math.rint(x) ? Long.toString((long) x) : Double.toString(x);
    }

    /** Three positive integers written {@code X,Y,Z} (or {@code XxYxZ}). */
    int[] dimsValue(String option) {
        String v = required(option);
        String[] parts = v.trim().split("\\s*[,x]\\s*");
        if (parts.length != 3) {
            throw new UsageException(option + " must be three integers X,Y,Z, got '" + v + "'", usage);
        }
        int[] dims = new int[3];
        for (int i = 0; i < 3; i++) {
            try {
                dims[i] = Integer.parseInt(parts[i]);
            } catch (NumberFormatException e) {
                throw new UsageException(option + " must be three integers X,Y,Z, got '" + v + "'", usage);
            }
            if (dims[i] < 1) {
                throw new UsageException(option + " entries must be at least 1, got '" + v + "'", usage);
            }
        }
        return dims;
    }

    UsageException problem(String message) {
        return new UsageException(message, usage);
    }
}
