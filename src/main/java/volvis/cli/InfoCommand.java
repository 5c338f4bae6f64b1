package volvis.cli;

import com.google.gson.Gson;
import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.io.IOException;
import java.math.BigDecimal;
import java.io.PrintStream;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import volvis.volume.ChannelCountMismatchException;
import volvis.volume.RawLayout;
import volvis.volume.ValueMapping;
import volvis.volume.Volume;
import volvis.volume.VolumeFormat;
import volvis.volume.VolumeIO;
import volvis.volume.VoxelType;

/** {@code volvis info FILE [--json]}: what a volume file holds, as text or as one JSON object. */
final class InfoCommand implements Command {
    static final String USAGE = "info FILE [--json] [--single-channel] [--dims X,Y,Z [--type uint8|uint16] [--endian little|big] [--offset N]]";

    private static final Set<String> RAW_OPTIONS = Set.of("--dims", "--type", "--endian", "--offset");

    @Override
    public String name() {
        return "info";
    }

    @Override
    public String usage() {
        return USAGE;
    }

    @Override
    public int run(List<String> tokens, PrintStream out, PrintStream err) throws IOException {
        Args args = Args.parse(tokens, RAW_OPTIONS, Set.of("--json", "--single-channel"), Map.of(), USAGE);
        Path file = Path.of(args.onlyPositional("FILE"));
        RawLayout layout = rawLayout(args, file);
        Command.requireFile(file, "the volume to inspect");
        Volume volume;
        try {
            volume = layout != null ? VolumeIO.readRaw(file, layout)
                    : VolumeIO.read(file, args.has("--single-channel") ? VolumeIO.ReadOptions.singleChannel()
                            : VolumeIO.ReadOptions.DEFAULT);
        } catch (ChannelCountMismatchException e) {
            throw new IOException(e.getMessage() + " (add --single-channel)", e);
        }
        String format = layout != null ? VolumeFormat.RAW.key() : VolumeIO.detectFormat(file).key();
        out.println(args.has("--json") ? json(file, format, volume) : text(file, format, volume));
        return 0;
    }

    /** The layout the raw options give, or null when none is given (the reader then works it out). */
    private static RawLayout rawLayout(Args args, Path file) {
        boolean anyRaw = RAW_OPTIONS.stream().anyMatch(args::has);
        if (!anyRaw) {
            return null;
        }
        if (!args.has("--dims")) {
            throw args.problem("--type, --endian and --offset describe a headerless file and need --dims");
        }
        int[] dims = args.dimsValue("--dims");
        VoxelType type;
        try {
            type = VoxelType.fromKey(args.value("--type") == null ? "uint8" : args.value("--type"));
        } catch (IllegalArgumentException e) {
            throw args.problem("--type: " + e.getMessage());
        }
        String endian = args.value("--endian") == null ? "little" : args.value("--endian");
        ByteOrder order = switch (endian) {
            case "little" -> ByteOrder.LITTLE_ENDIAN;
            case "big" -> ByteOrder.BIG_ENDIAN;
            default -> throw args.problem("--endian must be little or big, got '" + endian + "'");
        };
        long offset;
        try {
            offset = args.value("--offset") == null ? 0 : Long.parseLong(args.value("--offset").trim());
        } catch (NumberFormatException e) {
            throw args.problem("--offset must be an integer number of bytes, got '" + args.value("--offset") + "'");
        }
        if (offset < 0) {
            throw args.problem("--offset must be >= 0, got " + offset);
        }
        try {
            return new RawLayout(dims, type, order, offset);
        } catch (IllegalArgumentException e) {
            throw args.problem("--dims " + args.value("--dims").trim() + " for " + file + ": " + e.getMessage());
        }
    }

    static String json(Path file, String format, Volume v) {
        JsonObject o = new JsonObject();
        o.addProperty("file", file.toString());
        o.addProperty("format", format);
        JsonArray dims = new JsonArray();
        for (int d : v.dims()) {
            dims.add(d);
        }
        o.add("dims", dims);
        o.addProperty("type", v.type().key());
        JsonArray spacing = new JsonArray();
        for (double s : v.spacing()) {
            spacing.add(s);
        }
        o.add("spacing", spacing);
        o.addProperty("min", v.min());
        o.addProperty("max", v.max());
        return new Gson().toJson(o);
    }

    static String text(Path file, String format, Volume v) {
        StringBuilder s = new StringBuilder();
        line(s, "file", file.toString());
        line(s, "format", format);
        line(s, "dims", v.dimX() + " x " + v.dimY() + " x " + v.dimZ() + "  (" + v.voxelCount() + " voxels)");
        line(s, "type", v.type().key());
        line(s, "spacing", number(v.spacing(0)) + " x " + number(v.spacing(1)) + " x " + number(v.spacing(2)));
        line(s, "extent", number(v.extent(0)) + " x " + number(v.extent(1)) + " x " + number(v.extent(2)));
        line(s, "values", v.min() + " .. " + v.max());
        ValueMapping m = v.mapping();
        if (!m.isIdentity()) {
            line(s, "original", number(m.toOriginal(v.min())) + " .. " + number(m.toOriginal(v.max()))
                    + "  (original = stored * " + number(m.scale()) + " + " + number(m.offset()) + ")");
        }
        s.setLength(s.length() - 1);
        return s.toString();
    }

    private static void line(StringBuilder s, String key, String value) {
        s.append(String.format(Locale.ROOT, "%-9s%s%n", key, value).replace(System.lineSeparator(), "\n"));
    }

    private static String number(double d) {
        if (!Double.isFinite(d)) {
            return Double.toString(d);
        }
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return new BigDecimal(String.format(Locale.ROOT, "%.6g", d)).stripTrailingZeros().toPlainString();
    }
}
