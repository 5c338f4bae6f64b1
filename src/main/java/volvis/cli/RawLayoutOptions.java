package volvis.cli;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import volvis.volume.RankedLayout;
import volvis.volume.RawLayout;
import volvis.volume.VolumeIO;
import volvis.volume.VoxelType;

/**
 * The options that describe a headerless file ({@code --dims X,Y,Z [--type uint8|uint16] [--endian little|big]
 * [--offset N]}), the same for every command that reads a volume, and what a command says when a headerless
 * file's layout is known from nothing.
 */
final class RawLayoutOptions {
    static final Set<String> OPTIONS = Set.of("--dims", "--type", "--endian", "--offset");
    static final String USAGE = "[--dims X,Y,Z [--type uint8|uint16] [--endian little|big] [--offset N]]";
    static final String PICK = "--dims X,Y,Z --type uint8|uint16 [--endian little|big] [--offset N]";

    private RawLayoutOptions() {
    }

    /** The layout the options give for {@code file}, or null when none of them is given. */
    static RawLayout from(Args args, Path file) {
        if (OPTIONS.stream().noneMatch(args::has)) {
            return null;
        }
        if (!args.has("--dims")) {
            throw args.problem("--type, --endian and --offset describe a headerless file and need --dims");
        }
        int[] dims = args.dimsValue("--dims");
        VoxelType type;
        try {
            type = VoxelType.fromKey(args.value("--type") == null ? "uint8" : args.value("--type").trim());
        } catch (IllegalArgumentException e) {
            throw args.problem("--type: " + e.getMessage());
        }
        String endian = args.value("--endian") == null ? "little" : args.value("--endian").trim();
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

    /**
     * Whether {@code file} is a headerless {@code .raw} that nothing describes: its name names no dims (a name
     * that names bad ones gets the reader's message), no sidecar is beside it, and no MetaImage or NRRD header
     * of the same name is beside it.
     */
    static boolean layoutUnknown(Path file) {
        String name = file.getFileName().toString();
        if (!name.toLowerCase(Locale.ROOT).endsWith(".raw") || !Files.isRegularFile(file) || !VolumeIO.rawLayoutUnknown(file)) {
            return false;
        }
        String stem = name.substring(0, name.length() - 4);
        return !Files.exists(file.resolveSibling(stem + ".mhd")) && !Files.exists(file.resolveSibling(stem + ".nhdr"));
    }

    /** One candidate as the options would give it back: {@code 64x64x93 uint16 little-endian offset 0}. */
    static String describe(RawLayout l) {
        int[] d = l.dims();
        String order = l.type() == VoxelType.UINT8 ? ""
                : l.byteOrder() == ByteOrder.BIG_ENDIAN ? " big-endian" : " little-endian";
        return d[0] + "x" + d[1] + "x" + d[2] + " " + l.type().key() + order + " offset " + l.headerBytes();
    }

    /** The options that pick {@code l}: {@code --dims 64,64,93 --type uint16 --endian little}. */
    static String options(RawLayout l) {
        int[] d = l.dims();
        return "--dims " + d[0] + "," + d[1] + "," + d[2] + " --type " + l.type().key()
                + (l.type() == VoxelType.UINT16 ? " --endian " + (l.byteOrder() == ByteOrder.BIG_ENDIAN ? "big" : "little") : "")
                + (l.headerBytes() > 0 ? " --offset " + l.headerBytes() : "");
    }

    /** What a command says about a headerless file it cannot read without a layout; names the best guess. */
    static String unknownLayoutMessage(Path file, List<RankedLayout> ranked, String listed) {
        String base = file + ": no layout in its name and no sidecar " + stemOf(file) + ".json beside it";
        if (ranked.isEmpty()) {
            return base + "; no layout of at least 2x2x2 voxels fits its " + sizeOf(file) + " bytes";
        }
        return base + "; " + listed + ". Pick one with " + PICK + ", e.g. " + options(ranked.get(0).layout());
    }

    private static String stemOf(Path file) {
        String name = file.getFileName().toString();
        return name.contains(".") ? name.substring(0, name.lastIndexOf('.')) : name;
    }

    private static long sizeOf(Path file) {
        try {
            return Files.size(file);
        } catch (IOException e) {
            return -1;
        }
    }
}
