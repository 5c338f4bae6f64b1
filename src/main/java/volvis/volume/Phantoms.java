package volvis.volume;

import java.util.List;

/** Synthetic test volumes with known analytic content (Marschner–Lobb, spheres, shells, ramps, CT-like phantom). */
public final class Phantoms {
    private Phantoms() {
    }

    /** The kinds {@link #create} makes: marschner-lobb, sphere, shell, ramp, ct-phantom. */
    public static List<String> kinds() {
        return List.of("marschner-lobb", "sphere", "shell", "ramp", "ct-phantom");
    }

    /** A phantom of the given kind on an n×n×n grid (n ≥ 2). */
    public static Volume create(String kind, int n) {
        throw new UnsupportedOperationException("phantoms are not built yet");
    }
}
