package volvis.volume;

import java.util.List;
import java.util.Locale;
import java.util.Optional;

/** The file formats {@link VolumeIO} reads. */
public enum VolumeFormat {
    FLD("fld", "AVS field file", "fld"),
    RAW("raw", "headerless raw voxels", "raw"),
    DAT("dat", "TU Wien .dat volume", "dat"),
    METAIMAGE("mhd", "MetaImage", "mhd", "mha"),
    NRRD("nrrd", "NRRD", "nrrd", "nhdr");

    private final String key;
    private final String description;
    private final List<String> extensions;

    VolumeFormat(String key, String description, String... extensions) {
        this.key = key;
        this.description = description;
        this.extensions = List.of(extensions);
    }

    /** The short name reported by {@code volvis info}. */
    public String key() {
        return key;
    }

    /** A human-readable name, e.g. for a file chooser's filter. */
    public String description() {
        return description;
    }

    /** The file extensions of this format, lower case, without the dot. */
    public List<String> extensions() {
        return extensions;
    }

    /** The format a file name's extension suggests (case-insensitive), if any. */
    public static Optional<VolumeFormat> fromFileName(String fileName) {
        int dot = fileName.lastIndexOf('.');
        String ext = dot < 0 ? "" : fileName.substring(dot + 1).toLowerCase(Locale.ROOT);
        for (VolumeFormat f : values()) {
            if (f.extensions.contains(ext)) {
                return Optional.of(f);
            }
        }
        return Optional.empty();
    }
}
