package volvis.volume;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Layouts from file names, as public volume collections name them: {@code carp_256x256x512_uint16.raw},
 * {@code head_128x128x112.raw}, optionally with a byte-order token ({@code _be}, {@code _le}).
 */
final class RawNames {
    private static final Pattern DIMS = Pattern.compile("(?<![0-9])([0-9]{1,10})[xX]([0-9]{1,10})[xX]([0-9]{1,10})(?![0-9])");
    /** A run of sizes joined by x, however many: a name with four or more is not a 3-D layout. */
    private static final Pattern SIZE_RUN = Pattern.compile("(?<![0-9])[0-9]+(?:[xX][0-9]+)+(?![0-9])");
    private static final Set<String> UINT8 = Set.of("uint8", "u8", "ubyte", "uchar", "8bit");
    private static final Set<String> UINT16 = Set.of("uint16", "u16", "ushort", "16bit");
    private static final Set<String> OTHER_TYPES = Set.of("int8", "int16", "int32", "uint32", "int64", "uint64",
            "float", "float32", "float64", "double", "f32", "f64");
    private static final Set<String> BIG = Set.of("be", "msb", "big", "bigendian");
    private static final Set<String> LITTLE = Set.of("le", "lsb", "little", "littleendian");

    /** What a name says: dims, type and order (each null where the name says nothing), and a problem (null: none). */
    record Parsed(int[] dims, VoxelType type, ByteOrder order, String problem) {
        /** The byte order to read with: the named one, else little-endian. */
        ByteOrder orderOrDefault() {
            return order != null ? order : ByteOrder.LITTLE_ENDIAN;
        }
    }

    private RawNames() {
    }

    static Parsed parse(String fileName) {
        String stem = fileName.contains(".") ? fileName.substring(0, fileName.lastIndexOf('.')) : fileName;
        Matcher run = SIZE_RUN.matcher(stem);
        while (run.find()) {
            int sizes = run.group().split("[xX]").length;
            if (sizes > 3) {
                return new Parsed(new int[] {1, 1, 1}, null, null, "it names " + sizes + " dimensions ("
                        + UserText.quote(run.group()) + "), but VolVis reads 3-D volumes of one value per voxel");
            }
        }
        Matcher m = DIMS.matcher(stem);
        if (!m.find()) {
            return new Parsed(null, null, null, null);
        }
        int[] dims = new int[3];
        String problem = null;
        for (int i = 0; i < 3; i++) {
            long d = Long.parseLong(m.group(i + 1));
            if (d < 1 || d > Integer.MAX_VALUE) {
                problem = "dimension " + m.group(i + 1) + " in " + UserText.quote(m.group()) + " is out of range (expected 1.."
                        + Integer.MAX_VALUE + ")";
            }
            dims[i] = (int) Math.max(1, Math.min(d, Integer.MAX_VALUE));
        }
        VoxelType type = null;
        ByteOrder order = null;
        for (String token : stem.toLowerCase(Locale.ROOT).split("[_\\-.]+")) {
            if (UINT8.contains(token)) {
                type = VoxelType.UINT8;
            } else if (UINT16.contains(token)) {
                type = VoxelType.UINT16;
            } else if (OTHER_TYPES.contains(token) && problem == null) {
                problem = "it names the type '" + token + "', but .raw files are read as uint8 or uint16 only"
                        + " (convert the data, or describe it with a MetaImage or NRRD header)";
            } else if (BIG.contains(token)) {
                order = ByteOrder.BIG_ENDIAN;
            } else if (LITTLE.contains(token)) {
                order = ByteOrder.LITTLE_ENDIAN;
            }
        }
        return new Parsed(dims, type, order, problem);
    }

    /** uint8 or uint16 when the size holds exactly that many voxels of one of them, else null. */
    static VoxelType typeFromSize(int[] dims, long size) {
        long n = (long) dims[0] * dims[1] * (long) dims[2];
        if (dims[0] > 0 && n / dims[0] != (long) dims[1] * dims[2]) {
            return null; // overflow
        }
        return size == n ? VoxelType.UINT8 : size == 2 * n ? VoxelType.UINT16 : null;
    }

    /** The full layout a name gives (inferring the type from the size when needed), else null. */
    static RawLayout layout(Path file) {
        Parsed p = parse(file.getFileName().toString());
        if (p.dims() == null || p.problem() != null) {
            return null;
        }
        try {
            VoxelType type = p.type() != null ? p.type() : typeFromSize(p.dims(), Files.size(file));
            return type == null ? null : new RawLayout(p.dims(), type, p.orderOrDefault(), 0);
        } catch (IOException | IllegalArgumentException e) {
            return null;
        }
    }
}
