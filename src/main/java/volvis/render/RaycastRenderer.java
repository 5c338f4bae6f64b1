package volvis.render;

import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;
import volvis.volume.Volume;

/**
 * Turns a scene into an image: owns the tiles, the threads and cancellation; one small class per
 * mode answers what colour a ray is. Headless, deterministic whatever the thread count.
 */
public final class RaycastRenderer {
    private final Volume volume;

    /** A renderer for one loaded volume (as read from its file; the scene's spacing is applied per frame). */
    public RaycastRenderer(Volume volume) {
        this.volume = volume;
    }

    public Volume volume() {
        return volume;
    }

    /** Renders {@code scene}: ARGB pixels, row-major, top row first, {@code width × height} of the scene. */
    public int[] render(Scene scene, RenderOptions options) {
        return render(scene, options, () -> false);
    }

    /**
     * Renders {@code scene}, checking {@code cancelled} between tiles; throws {@link CancellationException}
     * when it turns true.
     */
    public int[] render(Scene scene, RenderOptions options, BooleanSupplier cancelled) {
        throw new UnsupportedOperationException("the ray caster is not built yet");
    }
}
