package volvis.scene;

import java.io.File;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Writes a scene as SCENE.md JSON, in the table's order, with numbers that read back exactly: the keys its
 * mode reads, and with {@link SceneIO.Keys#EVERY_MODE} also every other mode's settings the scene holds.
 */
final class SceneWriter {
    private SceneWriter() {
    }

    /** {@code sceneFile} decides whether the volume path is written relative; null: always absolute. */
    static String toJson(Scene s, Path sceneFile, SceneIO.Keys keys) {
        if (s.volume() == null) {
            throw new IllegalArgumentException("a scene without a volume cannot be written");
        }
        Map<String, String> top = new LinkedHashMap<>();
        top.put("volume", JsonText.string(volumePath(s.volume(), sceneFile)));
        if (s.spacing() != null) {
            top.put("spacing", JsonText.numbers(s.spacing()));
        }
        top.put("image", "[" + s.width() + ", " + s.height() + "]");
        top.put("view", view(s.view()));
        top.put("background", JsonText.color(s.background()));
        Mode mode = s.mode();
        boolean every = keys == SceneIO.Keys.EVERY_MODE;
        top.put("mode", JsonText.string(mode.key()));
        top.put("interpolation", JsonText.string(s.interpolation().key()));
        if ((every || mode.readsStep()) && s.step() != null) {
            top.put("step", JsonText.number(s.step()));
        }
        if ((every || mode.readsTransferFunction(s.mapping())) && s.transferFunction() != null) {
            top.put("transferFunction", TransferFunctionIO.pointsJson(s.transferFunction(), "  "));
        }
        if (every || mode.readsMapping()) {
            top.put("mapping", JsonText.string(s.mapping().key()));
        }
        if ((every || mode.readsSlice()) && !s.slice().isDefault()) {
            top.put("slice", slice(s.slice()));
        }
        if ((every || mode.readsWindow(s.mapping())) && s.window() != null) {
            top.put("window", window(s.window()));
        }
        if (every || mode == Mode.LMIP) {
            top.put("lmip", JsonText.inlineObject(Map.of("threshold", JsonText.number(s.lmipThreshold()))));
        }
        if (every || mode == Mode.ISOSURFACE) {
            top.put("iso", iso(s.iso()));
        }
        if ((every && s.levoy() != null) || mode == Mode.LEVOY) {
            top.put("levoy", levoy(s.levoy()));
        }
        if ((every && s.kniss() != null) || mode == Mode.KNISS) {
            top.put("kniss", kniss(s.kniss()));
        }
        if (every || mode.readsShading()) {
            top.put("shading", shading(s.shading()));
        }
        return JsonText.blockObject(top, "") + "\n";
    }

    /**
     * Relative to the scene file's folder when the volume lies below that folder's parent (so a
     * project folder can move as a whole), else absolute; '/' separates folders on every system.
     * A relative volume path in the scene is taken relative to the working directory.
     */
    static String volumePath(Path volume, Path sceneFile) {
        Path target = volume.toAbsolutePath().normalize();
        if (sceneFile == null) {
            return target.toString();
        }
        Path folder = sceneFile.toAbsolutePath().normalize().getParent();
        Path anchor = folder == null ? null : folder.getParent();
        if (anchor == null || !target.startsWith(anchor)) {
            return target.toString();
        }
        return folder.relativize(target).toString().replace(File.separatorChar, '/');
    }

    private static String view(View v) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("azimuth", JsonText.number(v.azimuth()));
        f.put("elevation", JsonText.number(v.elevation()));
        f.put("roll", JsonText.number(v.roll()));
        f.put("zoom", JsonText.number(v.zoom()));
        f.put("pan", JsonText.numbers(v.panX(), v.panY()));
        return JsonText.inlineObject(f);
    }

    private static String slice(Slice slice) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("axis", JsonText.string(slice.axis().key()));
        f.put("position", JsonText.number(slice.position()));
        return JsonText.inlineObject(f);
    }

    private static String window(GrayWindow w) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("level", JsonText.number(w.level()));
        f.put("width", JsonText.number(w.width()));
        return JsonText.inlineObject(f);
    }

    private static String iso(IsoSettings iso) {
        Map<String, String> f = new LinkedHashMap<>();
        if (iso.value() != null) {
            f.put("value", JsonText.number(iso.value()));
        }
        f.put("color", JsonText.color(iso.color()));
        f.put("refine", Boolean.toString(iso.refine()));
        return JsonText.inlineObject(f);
    }

    private static String levoy(LevoySettings l) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("value", JsonText.number(l.value()));
        f.put("radius", JsonText.number(l.radius()));
        f.put("opacity", JsonText.number(l.opacity()));
        f.put("color", JsonText.color(l.color()));
        return JsonText.inlineObject(f);
    }

    private static String kniss(KnissSettings k) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("value", JsonText.number(k.value()));
        f.put("radius", JsonText.number(k.radius()));
        f.put("gradientMin", JsonText.number(k.gradientMin()));
        f.put("gradientMax", JsonText.number(k.gradientMax()));
        f.put("opacity", JsonText.number(k.opacity()));
        f.put("color", JsonText.color(k.color()));
        return JsonText.inlineObject(f);
    }

    private static String shading(Shading s) {
        Map<String, String> f = new LinkedHashMap<>();
        f.put("model", JsonText.string(s.model().key()));
        f.put("ka", JsonText.number(s.ka()));
        f.put("kd", JsonText.number(s.kd()));
        f.put("ks", JsonText.number(s.ks()));
        f.put("shininess", JsonText.number(s.shininess()));
        return JsonText.inlineObject(f);
    }
}
