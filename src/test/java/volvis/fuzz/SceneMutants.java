package volvis.fuzz;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonNull;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import com.google.gson.JsonPrimitive;
import com.google.gson.internal.LazilyParsedNumber;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.stream.Stream;

/**
 * Mutant scene files for {@code volvis render}: one of docs/scenes/*.json, pointed at a small volume of its
 * own and shrunk to a 32×32 image, then one mutation of a key, a value or the file's bytes.
 */
final class SceneMutants {
    static final int SIDE = 16;

    private static final List<String> NUMBERS = List.of("0", "-1", "-0", "1e308", "-1e308", "1e-300", "1e-320",
            "4.9e-324", "1e400", "-1e400", "123456789012345678901234567890", "0.5", "2", "1e-7", "16384", "16385",
            "-16384", "2147483648", "1.0000000000000002", "1.5");
    private static final List<String> NOT_JSON_NUMBERS = List.of("NaN", "Infinity", "-Infinity", "01", "-", ".5",
            "1.", "+1", "0x10", "1e", "--1");
    private static final List<JsonElement> OTHER_TYPES = List.of(new JsonPrimitive("text"), new JsonPrimitive(true),
            JsonNull.INSTANCE, new JsonArray(), new JsonObject(), JsonParser.parseString("[1, 2, 3]"),
            new JsonPrimitive(1), JsonParser.parseString("{\"a\": 1}"), new JsonPrimitive("NaN"), new JsonPrimitive(""));
    private static final List<String> UNKNOWN_KEYS = List.of("colour", "Volume", "volume ", "stepp", "__proto__",
            "view.zoom", "\u00e9t\u00e9", "transfer_function", "x".repeat(5000));
    private static final List<String> ODD_WORDS = List.of("", "COMPOSITE", "composite ", "\u0000", "mip\u0000",
            "Slicer", "phong\n", "\u202etrilinear");
    private static final Set<String> UNIT_RANGE = Set.of("color", "opacity", "background", "threshold");
    private static final Set<String> POSITIVE = Set.of("step", "zoom", "shininess", "spacing");
    private static final Set<String> NON_NEGATIVE = Set.of("ka", "kd", "ks", "radius", "gradientMin", "gradientMax");
    private static final Set<String> FIXED_LENGTH = Set.of("spacing", "image", "color", "background", "pan", "light");

    private final Random random;
    private final Path dir;
    private final String tag;

    SceneMutants(Random random, Path dir, String tag) {
        this.random = random;
        this.dir = dir;
        this.tag = tag;
    }

    private static List<JsonObject> bases;

    /** The scenes under docs/scenes, parsed (once). */
    static synchronized List<JsonObject> baseScenes() {
        if (bases == null) {
            Path folder = Path.of(System.getProperty("basedir", "."), "docs", "scenes");
            try (Stream<Path> files = Files.list(folder)) {
                bases = files.filter(p -> p.toString().endsWith(".json")).sorted()
                        .map(p -> JsonParser.parseString(read(p)).getAsJsonObject()).toList();
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return bases;
    }

    /** A base scene made small: its own 16³ volume (absolute path) and a 32×32 image. */
    JsonObject smallScene() {
        List<JsonObject> bases = baseScenes();
        JsonObject scene = bases.get(random.nextInt(bases.size())).deepCopy();
        Path volume = Voxels.writeFld(dir.resolve(tag + "_vol.fld"), SIDE, SIDE, SIDE);
        scene.addProperty("volume", volume.toString());
        scene.add("image", JsonParser.parseString("[32, 32]"));
        return scene;
    }

    Path sceneFile() {
        return dir.resolve(tag + ".json");
    }

    /** A render of {@code text} written as this case's scene file. */
    CliCase render(String description, String text, String key, boolean expectError) {
        Voxels.write(sceneFile(), text);
        return renderCase(description, key, expectError);
    }

    CliCase renderCase(String description, String key, boolean expectError) {
        List<String> args = List.of("render", sceneFile().toString(), "-o", dir.resolve(tag + ".png").toString());
        return new CliCase("scene", description, args, List.of(tag + ".json", tag + "_vol.fld"), key)
                .expectingError(expectError);
    }

    /** One random mutant scene. */
    CliCase next() {
        JsonObject scene = smallScene();
        List<List<Object>> paths = JsonTree.paths(scene);
        String op = pick(List.of("wrong-type", "wrong-type", "number", "number", "number", "not-json-number", "remove",
                "remove", "duplicate", "unknown-key", "truncate", "flip-bytes", "deep-nesting", "long-string", "odd-word",
                "big-array"));
        switch (op) {
            case "wrong-type" -> {
                List<Object> path = pick(paths);
                JsonElement old = JsonTree.get(scene, path);
                JsonElement value = pick(OTHER_TYPES.stream().filter(v -> !sameType(v, old)).toList());
                JsonTree.set(scene, path, value.deepCopy());
                return render(JsonTree.show(path) + " = " + value + " (was " + abbreviate(old) + ")",
                        JsonTree.text(scene, null), JsonTree.key(path), !value.isJsonNull());
            }
            case "number", "not-json-number" -> {
                List<List<Object>> numbers = paths.stream().filter(p -> isNumber(JsonTree.get(scene, p))).toList();
                List<Object> path = pick(numbers);
                boolean json = op.equals("number");
                String value = pick(json ? NUMBERS : NOT_JSON_NUMBERS);
                JsonTree.set(scene, path, json ? new JsonPrimitive(new LazilyParsedNumber(value)) : new JsonPrimitive(JsonTree.RAW));
                String text = JsonTree.text(scene, json ? null : value);
                boolean bad = !json || outOfRange(path, value);
                return render(JsonTree.show(path) + " = " + value, text, json ? JsonTree.key(path) : null, bad);
            }
            case "remove" -> {
                List<Object> path = pick(paths);
                JsonTree.remove(scene, path);
                String parent = JsonTree.parentKey(path);
                boolean bad = path.equals(List.of("volume")) || "levoy".equals(parent) || "kniss".equals(parent)
                        || path.get(path.size() - 1) instanceof Integer && FIXED_LENGTH.contains(JsonTree.key(path));
                return render("removed " + JsonTree.show(path), JsonTree.text(scene, null), JsonTree.key(path), bad);
            }
            case "duplicate" -> {
                List<List<Object>> members = paths.stream().filter(p -> p.get(p.size() - 1) instanceof String).toList();
                List<Object> path = pick(members);
                List<Object> parentPath = path.subList(0, path.size() - 1);
                JsonObject parent = JsonTree.get(scene, parentPath).getAsJsonObject();
                String key = (String) path.get(path.size() - 1);
                JsonElement again = random.nextBoolean() ? parent.get(key) : new JsonPrimitive(1);
                String text = JsonTree.withDuplicate(parent, key, again);
                if (parentPath.isEmpty()) {
                    return render(JsonTree.show(path) + " given twice", text, key, true);
                }
                JsonTree.set(scene, parentPath, new JsonPrimitive(JsonTree.RAW));
                return render(JsonTree.show(path) + " given twice", JsonTree.text(scene, text), key, true);
            }
            case "unknown-key" -> {
                List<List<Object>> objects = new ArrayList<>(List.of(List.of()));
                paths.stream().filter(p -> JsonTree.get(scene, p).isJsonObject()).forEach(objects::add);
                List<Object> path = pick(objects);
                String key = pick(UNKNOWN_KEYS);
                JsonTree.get(scene, path).getAsJsonObject().addProperty(key, 1);
                String where = path.isEmpty() ? "the top level" : JsonTree.show(path);
                return render("unknown key '" + abbreviate(key) + "' in " + where, JsonTree.text(scene, null),
                        key.length() > 100 ? null : key, true);
            }
            case "truncate" -> {
                String text = JsonTree.text(scene, null);
                int cut = random.nextInt(text.length());
                return render("scene truncated to " + cut + " of " + text.length() + " chars", text.substring(0, cut), null, true);
            }
            case "flip-bytes" -> {
                byte[] b = JsonTree.text(scene, null).getBytes(StandardCharsets.UTF_8);
                int flips = 1 + random.nextInt(4);
                for (int i = 0; i < flips; i++) {
                    b[random.nextInt(b.length)] = (byte) random.nextInt(256);
                }
                Voxels.write(sceneFile(), b);
                return renderCase(flips + " random bytes of the scene changed", null, false);
            }
            case "deep-nesting" -> {
                List<Object> path = pick(paths);
                int depth = pick(List.of(100, 1000, 10_000, 100_000));
                boolean arrays = random.nextBoolean();
                String nested = arrays ? "[".repeat(depth) + "1" + "]".repeat(depth)
                        : "{\"a\": ".repeat(depth) + "1" + "}".repeat(depth);
                JsonTree.set(scene, path, new JsonPrimitive(JsonTree.RAW));
                return render(JsonTree.show(path) + " = " + (arrays ? "arrays" : "objects") + " nested " + depth + " deep",
                        JsonTree.text(scene, nested), null, true);
            }
            case "long-string", "odd-word" -> {
                List<List<Object>> strings = paths.stream().filter(p -> !p.equals(List.of("volume")))
                        .filter(p -> isString(JsonTree.get(scene, p))).toList();
                List<Object> path = pick(strings);
                boolean longOne = op.equals("long-string");
                String value = longOne ? "composite".repeat(12_000) : pick(ODD_WORDS);
                JsonTree.set(scene, path, new JsonPrimitive(value));
                return render(JsonTree.show(path) + " = " + (longOne ? "a 108000-char string" : JsonTree.quote(value)),
                        JsonTree.text(scene, null), JsonTree.key(path), longOne);
            }
            case "big-array" -> {
                String key = pick(List.of("spacing", "image", "background", "pan"));
                JsonArray big = new JsonArray();
                for (int i = 0; i < 100_000; i++) {
                    big.add(1);
                }
                if (key.equals("pan")) {
                    scene.getAsJsonObject("view").add("pan", big);
                } else {
                    scene.add(key, big);
                }
                return render(key + " = an array of 100000 ones", JsonTree.text(scene, null), key, true);
            }
            default -> throw new IllegalStateException(op);
        }
    }

    /** Whether SCENE.md (and SceneIO's documented choices) make {@code value} an error at {@code path}. */
    private static boolean outOfRange(List<Object> path, String value) {
        double v = Double.parseDouble(value);
        String key = JsonTree.key(path);
        if (!Double.isFinite(v)) {
            return true;
        }
        if (UNIT_RANGE.contains(key) && (v < 0 || v > 1)) {
            return !(key.equals("color") && JsonTree.parentKey(path) == null); // no top-level "color" key anyway
        }
        if (POSITIVE.contains(key) && !(v > 0)) {
            return true;
        }
        if (NON_NEGATIVE.contains(key) && v < 0) {
            return true;
        }
        return key.equals("image") && (v < 1 || v > 16384 || v != Math.rint(v));
    }

    private static boolean sameType(JsonElement a, JsonElement b) {
        if (a.isJsonPrimitive() && b.isJsonPrimitive()) {
            JsonPrimitive p = a.getAsJsonPrimitive();
            JsonPrimitive q = b.getAsJsonPrimitive();
            return p.isNumber() == q.isNumber() && p.isString() == q.isString() && p.isBoolean() == q.isBoolean();
        }
        return a.isJsonArray() == b.isJsonArray() && a.isJsonObject() == b.isJsonObject() && a.isJsonNull() == b.isJsonNull();
    }

    private static boolean isNumber(JsonElement e) {
        return e.isJsonPrimitive() && e.getAsJsonPrimitive().isNumber();
    }

    private static boolean isString(JsonElement e) {
        return e.isJsonPrimitive() && e.getAsJsonPrimitive().isString();
    }

    private static String abbreviate(Object o) {
        String s = String.valueOf(o);
        return s.length() > 40 ? s.substring(0, 30) + "...(" + s.length() + " chars)" : s;
    }

    private static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private <T> T pick(List<T> list) {
        return list.get(random.nextInt(list.size()));
    }
}
