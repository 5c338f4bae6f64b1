package volvis.volume;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Headerless voxel files: the layout is given by the caller or by the file name
 * ({@code carp_256x256x512_uint16.raw}, see {@link RawNames}). The file must hold exactly the
 * header offset plus the voxels; any other size means the layout is wrong and is refused.
 */
final class RawReader {
    private RawReader() {
    }

    static Volume read(Path file, RawLayout layout) throws IOException {
        long size = Files.size(file);
        if (layout.headerBytes() > size) {
            throw new VolumeFormatException(file, "the header offset of " + HeaderFields.bytes(layout.headerBytes())
                    + " lies beyond the end of the file (" + HeaderFields.bytes(size) + ")");
        }
        long payload = layout.payloadBytes();
        long expected = layout.headerBytes() + payload; // both below 2^62: no overflow
        String what = HeaderFields.dimsText(layout.dims()) + " " + layout.type().key()
                + (layout.headerBytes() > 0 ? " after a " + layout.headerBytes() + "-byte header" : "");
        if (size < expected) {
            throw new VolumeFormatException(file, "truncated: " + what + " needs " + expected + " bytes, the file holds " + size);
        }
        if (size > expected) {
            throw new VolumeFormatException(file, "size mismatch: " + what + " needs " + expected + " bytes, the file holds "
                    + size + " (" + HeaderFields.bytes(size - expected) + " too many: wrong dims, type or header offset?)");
        }
        ElementType type = layout.type() == VoxelType.UINT8 ? ElementType.UINT8 : ElementType.UINT16;
        VoxelPayload data = VoxelPayload.stored(file, layout.headerBytes(), payload, layout.byteOrder());
        return VoxelDecoder.decode(file.getFileName().toString(), layout.dims(), new double[] {1, 1, 1}, type, data);
    }

    /** Reads a raw file whose name carries its dims (and perhaps its type and byte order). */
    static Volume readByName(Path file) throws IOException {
        RawNames.Parsed p = RawNames.parse(file.getFileName().toString());
        if (p.dims() == null) {
            throw new VolumeFormatException(file, "a .raw file has no header: expected its dims in the name, like "
                    + "'name_256x256x128_uint8.raw', or give the layout (VolumeIO.readRaw)" + siblingHint(file));
        }
        if (p.problem() != null) {
            throw new VolumeFormatException(file, "file name: " + p.problem());
        }
        long size = Files.size(file);
        VoxelType type = p.type();
        if (type == null) {
            type = RawNames.typeFromSize(p.dims(), size);
            if (type == null) {
                long n = HeaderFields.voxelCount(file, p.dims());
                throw new VolumeFormatException(file, "the name gives dims " + HeaderFields.dimsText(p.dims())
                        + " but no type, and the size does not decide it: " + n + " bytes for uint8 or " + (2 * n)
                        + " bytes for uint16 expected, the file holds " + size);
            }
        }
        HeaderFields.voxelCount(file, p.dims());
        return read(file, new RawLayout(p.dims(), type, p.order(), 0));
    }

    /** Points at a MetaImage or NRRD header beside a data file, which is what should have been opened. */
    private static String siblingHint(Path file) {
        String name = file.getFileName().toString();
        String stem = name.contains(".") ? name.substring(0, name.lastIndexOf('.')) : name;
        Path dir = file.toAbsolutePath().getParent();
        for (String ext : List.of(".mhd", ".nhdr")) {
            if (dir != null && Files.isRegularFile(dir.resolve(stem + ext))) {
                return "; " + stem + ext + " beside it looks like its header: open that instead";
            }
        }
        return "";
    }
}
