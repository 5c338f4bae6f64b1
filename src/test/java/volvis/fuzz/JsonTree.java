package volvis.fuzz;

import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.util.ArrayList;
import java.util.List;

/** Paths into a Gson tree (keys and array indices) and the edits the scene mutants make there. */
final class JsonTree {
    /** A placeholder replaced by raw text after serialisation (for text that is no JSON value, like NaN). */
    static final String RAW = "@@raw@@";

    private JsonTree() {
    }

    /** Every node below the root, parents before children; each path a list of String keys and Integer indices. */
    static List<List<Object>> paths(JsonElement root) {
        List<List<Object>> out = new ArrayList<>();
        collect(root, new ArrayList<>(), out);
        return out;
    }

    private static void collect(JsonElement e, List<Object> path, List<List<Object>> out) {
        if (!path.isEmpty()) {
            out.add(List.copyOf(path));
        }
        if (e.isJsonObject()) {
            for (String k : e.getAsJsonObject().keySet()) {
                path.add(k);
                collect(e.getAsJsonObject().get(k), path, out);
                path.remove(path.size() - 1);
            }
        } else if (e.isJsonArray()) {
            JsonArray a = e.getAsJsonArray();
            for (int i = 0; i < a.size(); i++) {
                path.add(i);
                collect(a.get(i), path, out);
                path.remove(path.size() - 1);
            }
        }
    }

    static JsonElement get(JsonElement root, List<Object> path) {
        JsonElement e = root;
        for (Object step : path) {
            e = step instanceof String k ? e.getAsJsonObject().get(k) : e.getAsJsonArray().get((Integer) step);
        }
        return e;
    }

    static void set(JsonElement root, List<Object> path, JsonElement value) {
        JsonElement parent = get(root, path.subList(0, path.size() - 1));
        Object last = path.get(path.size() - 1);
        if (last instanceof String k) {
            parent.getAsJsonObject().add(k, value);
        } else {
            parent.getAsJsonArray().set((Integer) last, value);
        }
    }

    static void remove(JsonElement root, List<Object> path) {
        JsonElement parent = get(root, path.subList(0, path.size() - 1));
        Object last = path.get(path.size() - 1);
        if (last instanceof String k) {
            parent.getAsJsonObject().remove(k);
        } else {
            parent.getAsJsonArray().remove((int) (Integer) last);
        }
    }

    /** The innermost object key on the path: what an error message about that node should name. */
    static String key(List<Object> path) {
        for (int i = path.size() - 1; i >= 0; i--) {
            if (path.get(i) instanceof String k) {
                return k;
            }
        }
        return null;
    }

    /** The key of the array or object holding the node, or null at the top level. */
    static String parentKey(List<Object> path) {
        return path.size() < 2 ? null : key(path.subList(0, path.size() - 1));
    }

    static String show(List<Object> path) {
        StringBuilder s = new StringBuilder();
        for (Object step : path) {
            s.append(step instanceof String k ? (s.length() == 0 ? k : "." + k) : "[" + step + "]");
        }
        return s.toString();
    }

    /** Pretty JSON text, with the placeholder (if any) replaced by {@code raw}. */
    static String text(JsonElement root, String raw) {
        String json = new GsonBuilder().setPrettyPrinting().disableHtmlEscaping().create().toJson(root);
        return raw == null ? json : json.replace("\"" + RAW + "\"", raw);
    }

    /** An object's members as JSON text, with member {@code key} written twice (the second time with {@code again}). */
    static String withDuplicate(JsonObject o, String key, JsonElement again) {
        StringBuilder s = new StringBuilder("{");
        for (String k : o.keySet()) {
            s.append(s.length() == 1 ? "" : ", ").append(quote(k)).append(": ").append(text(o.get(k), null));
            if (k.equals(key)) {
                s.append(", ").append(quote(k)).append(": ").append(text(again, null));
            }
        }
        return s.append('}').toString();
    }

    static String quote(String s) {
        return new GsonBuilder().disableHtmlEscaping().create().toJson(s);
    }
}
