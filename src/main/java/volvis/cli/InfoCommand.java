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
import volvis.volume.RankedLayout;
import volvis.volume.RawLayout;
import volvis.volume.ValueMapping;
import volvis.volume.Volume;
import volvis.volume.VolumeFormat;
import volvis.volume.VolumeIO;
import volvis.volume.VoxelType;

/**
 * {@code volvis info FILE [--json]}: what a volume file holds, as text or as one JSON object; for a headerless
 * file that nothing describes, its likeliest layouts.
 */
final class InfoCommand implements Command {
    static final String USAGE = "info FILE [--json] [--single-channel] " + RawLayoutOptions.USAGE;
    /** How many candidate layouts a headerless file without a layout gets listed. */
    static final int LISTED = 20;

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
        Args args = Args.parse(tokens, RawLayoutOptions.OPTIONS, Set.of("--json", "--single-channel"), Map.of(), USAGE);
        Path file = Path.of(args.onlyPositional("FILE"));
        RawLayout layout = RawLayoutOptions.from(args, file);
        Command.requireFile(file, "the volume to inspect");
        if (layout == null && RawLayoutOptions.layoutUnknown(file)) {
            return listLayouts(file, args.has("--json"), out, err);
        }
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

    /**
     * A headerless file that nothing describes: the likeliest layouts on stdout, best first, one per line (or as
     * one JSON object), and status 2 with how to pick one.
     */
    private static int listLayouts(Path file, boolean asJson, PrintStream out, PrintStream err) throws IOException {
        List<RankedLayout> ranked = VolumeIO.guessRawLayouts(file);
        List<RankedLayout> shown = ranked.subList(0, Math.min(LISTED, ranked.size()));
        if (asJson) {
            out.println(layoutsJson(file, ranked.size(), shown));
        } else {
            for (RankedLayout r : shown) {
                out.println(RawLayoutOptions.describe(r.layout())
                        + String.format(Locale.ROOT, "  roughness %.3f", r.roughness()));
            }
        }
        String listed = ranked.size() + " layouts fit its size, "
                + (shown.size() < ranked.size() ? "the " + shown.size() + " likeliest" : "all") + " are listed on stdout, best first";
        err.println(Main.oneLine("volvis info: " + RawLayoutOptions.unknownLayoutMessage(file, ranked, listed)));
        return Main.BAD_INPUT;
    }

    private static String layoutsJson(Path file, int count, List<RankedLayout> shown) {
        JsonObject o = new JsonObject();
        o.addProperty("file", file.toString());
        o.addProperty("format", VolumeFormat.RAW.key());
        o.addProperty("layouts", count);
        JsonArray candidates = new JsonArray();
        for (RankedLayout r : shown) {
            JsonObject c = new JsonObject();
            JsonArray dims = new JsonArray();
            for (int d : r.layout().dims()) {
                dims.add(d);
            }
            c.add("dims", dims);
            c.addProperty("type", r.layout().type().key());
            c.addProperty("endian", r.layout().byteOrder() == ByteOrder.BIG_ENDIAN ? "big" : "little");
            c.addProperty("offset", r.layout().headerBytes());
            c.addProperty("roughness", r.roughness());
            candidates.add(c);
        }
        o.add("candidates", candidates);
        return new Gson().toJson(o);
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
