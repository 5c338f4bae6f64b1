package volvis.scene;

import volvis.volume.UserText;

/** The render modes of the scene's {@code mode} key. */
public enum Mode {
    SLICER("slicer"),
    MIP("mip"),
    LMIP("lmip"),
    COMPOSITE("composite"),
    ISOSURFACE("isosurface"),
    LEVOY("levoy"),
    KNISS("kniss");

    private final String key;

    Mode(String key) {
        this.key = key;
    }

    public String key() {
        return key;
    }

    /** Whether this mode samples along rays and so reads the scene's {@code step} (the slicer samples a plane). */
    public boolean readsStep() {
        return this != SLICER;
    }

    /** Whether this mode colours one value per pixel and so reads {@code mapping} (slicer, MIP, LMIP). */
    public boolean readsMapping() {
        return this == SLICER || this == MIP || this == LMIP;
    }

    /** Whether this mode reads the 1-D {@code transferFunction} (composite; the value modes when so mapped). */
    public boolean readsTransferFunction(Mapping mapping) {
        return this == COMPOSITE || (readsMapping() && mapping == Mapping.TRANSFER_FUNCTION);
    }

    /** Whether this mode reads the scene's {@code slice} (the slicer). */
    public boolean readsSlice() {
        return this == SLICER;
    }

    /** Whether this mode reads the scene's {@code window}: every mode that reads mapping, when it is gray. */
    public boolean readsWindow(Mapping mapping) {
        return readsMapping() && mapping == Mapping.GRAY;
    }

    /** Whether this mode reads the scene's shading (all but slicer, MIP and LMIP). */
    public boolean readsShading() {
        return this == COMPOSITE || this == ISOSURFACE || this == LEVOY || this == KNISS;
    }

    public static Mode fromKey(String key) {
        for (Mode m : values()) {
            if (m.key.equals(key)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown mode " + UserText.quote(key)
                + " (expected slicer, mip, lmip, composite, isosurface, levoy or kniss)");
    }
}
