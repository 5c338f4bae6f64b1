package volvis.volume;

/** The file formats {@link VolumeIO} reads. */
public enum VolumeFormat {
    FLD("fld"),
    RAW("raw"),
    DAT("dat"),
    METAIMAGE("mhd"),
    NRRD("nrrd");

    private final String key;

    VolumeFormat(String key) {
        this.key = key;
    }

    /** The short name reported by {@code volvis info}. */
    public String key() {
        return key;
    }
}
