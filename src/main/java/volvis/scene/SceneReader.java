package volvis.scene;

import com.google.gson.JsonObject;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;
import volvis.volume.Filter;
import volvis.volume.Volume;

/** Turns the JSON object of a scene file into a {@link Scene}, checking every key and value (SCENE.md). */
final class SceneReader {
    /** The largest image side a scene may ask for; anything larger is surely a typo. */
    static final int MAX_IMAGE_SIDE = 16384;

    static final List<String> TOP_KEYS = List.of("volume", "spacing", "image", "view", "background", "mode",
            "interpolation", "step", "transferFunction", "mapping", "slice", "window", "lmip", "iso", "levoy", "kniss", "shading");
    static final List<String> VIEW_KEYS = List.of("azimuth", "elevation", "roll", "zoom", "pan");
    static final List<String> SLICE_KEYS = List.of("axis", "position");
    static final List<String> WINDOW_KEYS = List.of("level", "width");
    static final List<String> LMIP_KEYS = List.of("threshold");
    static final List<String> ISO_KEYS = List.of("value", "color", "refine");
    static final List<String> LEVOY_KEYS = List.of("value", "radius", "opacity", "color");
    static final List<String> KNISS_KEYS = List.of("value", "radius", "gradientMin", "gradientMax", "opacity", "color");
    static final List<String> SHADING_KEYS = List.of("model", "ka", "kd", "ks", "shininess");

    private SceneReader() {
    }

    /** {@code baseDir} resolves a relative volume path; null leaves it relative. */
    static Scene read(JsonObject root, JsonSource source, Path baseDir) throws SceneFormatException {
        JsonFields f = JsonFields.top(source, root, TOP_KEYS);
        Scene.Builder b = Scene.builder(volume(f, baseDir));
        if (f.has("spacing")) {
            double[] s = f.numbers("spacing", 3);
            for (int i = 0; i < 3; i++) {
                if (!(s[i] > 0)) {
                    throw source.error("'spacing[" + i + "]' must be > 0, got " + JsonText.number(s[i]));
                }
                String problem = Volume.spacingProblem(s[i]);
                if (problem != null) {
                    throw source.error("'spacing[" + i + "]': " + problem);
                }
            }
            b.spacing(s);
        }
        if (f.has("image")) {
            int[] wh = f.integers("image", 2, 1, MAX_IMAGE_SIDE);
            b.image(wh[0], wh[1]);
        }
        if (f.has("view")) {
            b.view(view(f.object("view", VIEW_KEYS)));
        }
        b.background(f.color("background", Color3.BLACK));
        String modeKey = f.string("mode", "slicer");
        Mode mode = f.build("mode", () -> Mode.fromKey(modeKey));
        b.mode(mode);
        String filterKey = f.string("interpolation", "trilinear");
        b.interpolation(f.build("interpolation", () -> Filter.fromKey(filterKey)));
        if (f.has("step")) {
            b.step(f.positive("step", false));
        }
        if (f.has("transferFunction")) {
            b.transferFunction(TransferFunctionIO.parsePoints(f, "transferFunction"));
        }
        String mappingKey = f.string("mapping", "gray");
        b.mapping(f.build("mapping", () -> Mapping.fromKey(mappingKey)));
        if (f.has("slice")) {
            b.slice(slice(f.object("slice", SLICE_KEYS)));
        }
        if (f.has("window")) {
            b.window(window(f.object("window", WINDOW_KEYS)));
        }
        if (f.has("lmip")) {
            b.lmipThreshold(f.object("lmip", LMIP_KEYS).unit("threshold", Scene.DEFAULT_LMIP_THRESHOLD));
        }
        if (f.has("iso")) {
            b.iso(iso(f.object("iso", ISO_KEYS)));
        }
        if (f.has("levoy")) {
            b.levoy(levoy(f.object("levoy", LEVOY_KEYS)));
        } else if (mode == Mode.LEVOY) {
            throw source.error("mode 'levoy' needs a 'levoy' object {value, radius, opacity, color}");
        }
        if (f.has("kniss")) {
            b.kniss(kniss(f.object("kniss", KNISS_KEYS)));
        } else if (mode == Mode.KNISS) {
            throw source.error("mode 'kniss' needs a 'kniss' object {value, radius, gradientMin, gradientMax, opacity, color}");
        }
        if (f.has("shading")) {
            b.shading(shading(f.object("shading", SHADING_KEYS)));
        }
        try {
            return b.build();
        } catch (IllegalArgumentException e) { // every value was checked above; this is a last guard
            throw source.error("invalid scene: " + e.getMessage());
        }
    }

    private static Path volume(JsonFields f, Path baseDir) throws SceneFormatException {
        String text = f.string("volume");
        if (text.isBlank()) {
            throw f.error("volume", "must name the dataset file, got an empty string");
        }
        Path p;
        try {
            p = Path.of(text);
        } catch (InvalidPathException e) {
            throw f.error("volume", "is not a valid path: " + e.getMessage());
        }
        return p.isAbsolute() || baseDir == null ? p.normalize() : baseDir.resolve(p).normalize();
    }

    private static View view(JsonFields v) throws SceneFormatException {
        double zoom = v.has("zoom") ? v.positive("zoom", false) : 1;
        double[] pan = v.has("pan") ? v.numbers("pan", 2) : new double[2];
        return new View(v.number("azimuth", 0), v.number("elevation", 0), v.number("roll", 0), zoom, pan[0], pan[1]);
    }

    private static Slice slice(JsonFields s) throws SceneFormatException {
        String axisKey = s.string("axis", "view");
        SliceAxis axis = s.build("axis", () -> SliceAxis.fromKey(axisKey));
        return new Slice(axis, s.number("position", 0));
    }

    private static GrayWindow window(JsonFields w) throws SceneFormatException {
        for (String key : WINDOW_KEYS) {
            if (!w.has(key)) {
                throw w.missing(key);
            }
        }
        return new GrayWindow(w.number("level"), w.positive("width", false));
    }

    private static IsoSettings iso(JsonFields i) throws SceneFormatException {
        Double value = i.has("value") ? i.number("value") : null;
        return new IsoSettings(value, i.color("color", Color3.WHITE), i.bool("refine", true));
    }

    private static LevoySettings levoy(JsonFields l) throws SceneFormatException {
        for (String key : LEVOY_KEYS) {
            if (!l.has(key)) {
                throw l.missing(key);
            }
        }
        double value = l.number("value");
        double radius = l.positive("radius", true);
        double opacity = l.unit("opacity");
        Color3 color = l.color("color");
        return new LevoySettings(value, radius, opacity, color);
    }

    private static KnissSettings kniss(JsonFields k) throws SceneFormatException {
        for (String key : KNISS_KEYS) {
            if (!k.has(key)) {
                throw k.missing(key);
            }
        }
        double value = k.number("value");
        double radius = k.positive("radius", true);
        double gMin = k.positive("gradientMin", true);
        double gMax = k.positive("gradientMax", true);
        if (gMin > gMax) {
            throw k.error("gradientMin", "(" + JsonText.number(gMin) + ") must not exceed '" + k.name("gradientMax")
                    + "' (" + JsonText.number(gMax) + ")");
        }
        double opacity = k.unit("opacity");
        Color3 color = k.color("color");
        return new KnissSettings(value, radius, gMin, gMax, opacity, color);
    }

    private static Shading shading(JsonFields s) throws SceneFormatException {
        String modelKey = s.string("model", "none");
        ShadingModel model = s.build("model", () -> ShadingModel.fromKey(modelKey));
        double ka = s.has("ka") ? s.positive("ka", true) : Shading.NONE.ka();
        double kd = s.has("kd") ? s.positive("kd", true) : Shading.NONE.kd();
        double ks = s.has("ks") ? s.positive("ks", true) : Shading.NONE.ks();
        double n = s.has("shininess") ? s.positive("shininess", false) : Shading.NONE.shininess();
        return new Shading(model, ka, kd, ks, n);
    }
}
