package volvis.gui;

import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import volvis.render.Color3;
import volvis.render.ControlPoint;
import volvis.render.TransferFunction;

/**
 * Transfer-function presets on disk: {@code {"transferFunction": [ {value, color, opacity}, … ]}},
 * the scene file's own form of the key. (A stand-in until the shared TransferFunctionIO exists.)
 */
public final class TransferFunctionFiles {
    private TransferFunctionFiles() {
    }

    public static void write(TransferFunction tf, Path file) throws IOException {
        JsonArray points = new JsonArray();
        for (ControlPoint p : tf.points()) {
            JsonObject o = new JsonObject();
            o.addProperty("value", p.value());
            JsonArray c = new JsonArray();
            c.add(p.color().r());
            c.add(p.color().g());
            c.add(p.color().b());
            o.add("color", c);
            o.addProperty("opacity", p.opacity());
            points.add(o);
        }
        JsonObject root = new JsonObject();
        root.add("transferFunction", points);
        Files.writeString(file, new GsonBuilder().setPrettyPrinting().create().toJson(root), StandardCharsets.UTF_8);
    }

    public static TransferFunction read(Path file) throws IOException {
        try {
            JsonElement root = JsonParser.parseString(Files.readString(file, StandardCharsets.UTF_8));
            JsonArray arr = root.isJsonArray() ? root.getAsJsonArray()
                    : root.getAsJsonObject().getAsJsonArray("transferFunction");
            if (arr == null) {
                throw new IOException(file + ": no \"transferFunction\" array");
            }
            List<ControlPoint> pts = new ArrayList<>();
            for (JsonElement e : arr) {
                JsonObject o = e.getAsJsonObject();
                for (String key : o.keySet()) {
                    if (!key.equals("value") && !key.equals("color") && !key.equals("opacity")) {
                        throw new IOException(file + ": unknown key \"" + key + "\" in a control point");
                    }
                }
                JsonArray c = o.getAsJsonArray("color");
                if (c == null || c.size() != 3 || !o.has("value") || !o.has("opacity")) {
                    throw new IOException(file + ": a control point needs value, color [r, g, b] and opacity");
                }
                pts.add(new ControlPoint(o.get("value").getAsDouble(),
                        Color3.unit(c.get(0).getAsDouble(), c.get(1).getAsDouble(), c.get(2).getAsDouble()),
                        o.get("opacity").getAsDouble()));
            }
            return new TransferFunction(pts);
        } catch (JsonParseException | IllegalStateException | ClassCastException | UnsupportedOperationException e) {
            throw new IOException(file + ": not a transfer-function file (" + e.getMessage() + ")", e);
        } catch (IllegalArgumentException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
    }

    /** Built-in starts, spread over a value range [lo, hi]. */
    public static List<String> presetNames() {
        return List.of("Default ramp", "Soft tissue and bone", "Bone", "Hot metal", "Cool-warm", "Gray fog");
    }

    public static TransferFunction preset(String name, double lo, double hi) {
        double r = hi - lo;
        return switch (name) {
            case "Default ramp" -> TransferFunction.defaultRamp(lo, hi);
            case "Soft tissue and bone" -> SceneDefaults.startTransferFunction(lo, hi);
            case "Bone" -> tf(lo, r, new double[][] {{0, 0, 0, 0, 0}, {0.55, 0.8, 0.75, 0.6, 0}, {0.7, 1, 0.95, 0.85, 0.5},
                {1, 1, 1, 1, 0.9}});
            case "Hot metal" -> tf(lo, r, new double[][] {{0, 0, 0, 0, 0}, {0.3, 0.6, 0, 0, 0.02}, {0.6, 1, 0.6, 0, 0.2},
                {1, 1, 1, 0.8, 0.7}});
            case "Cool-warm" -> tf(lo, r, new double[][] {{0, 0.2, 0.3, 0.9, 0}, {0.5, 0.85, 0.85, 0.85, 0.08},
                {1, 0.8, 0.1, 0.1, 0.6}});
            case "Gray fog" -> tf(lo, r, new double[][] {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 0.1}});
            default -> throw new IllegalArgumentException("unknown preset " + name);
        };
    }

    private static TransferFunction tf(double lo, double r, double[][] rows) {
        List<ControlPoint> pts = new ArrayList<>();
        for (double[] p : rows) {
            pts.add(new ControlPoint(lo + p[0] * r, new Color3(p[1], p[2], p[3]), p[4]));
        }
        return new TransferFunction(pts);
    }
}
