package volvis.gui;

import java.util.function.BooleanSupplier;
import volvis.render.RaycastRenderer;
import volvis.render.RenderOptions;
import volvis.scene.Scene;
import volvis.scene.View;

/**
 * Warms the interactive path after a load: the first drag of a session otherwise waits for the JIT to compile the
 * block-frame code (over a second). Off-screen block frames of the loaded scene, small and from a few turned views,
 * are rendered on one low-priority thread and thrown away; any real frame request cancels them. Nothing is shown
 * and nothing in the model changes. Set {@code -Dvolvis.warmUp=false} to measure without it.
 */
final class InteractiveWarmUp {
    /** Side of the warm-up frames: enough rays per frame to reach the compiled ray loops. */
    static final int SIDE = 160;
    static final int FRAMES = 24;

    static boolean enabled() {
        return !"false".equals(System.getProperty("volvis.warmUp"));
    }

    /** Starts warming {@code renderer} on {@code scene}'s settings; {@code realWork} true stops it. Event thread. */
    void start(RaycastRenderer renderer, Scene scene, InteractiveSettings settings, BooleanSupplier realWork) {
        Scene small = scene.toBuilder().image(SIDE, SIDE).build();
        double multiplier = settings.stepMultiplier();
        Thread t = new Thread(() -> {
            try {
                for (int i = 0; i < FRAMES && !realWork.getAsBoolean(); i++) {
                    View v = small.view();
                    Scene turned = small.toBuilder().view(new View(v.azimuth() + 15 * i, v.elevation() + 5 * (i % 3),
                            v.roll(), v.zoom(), v.panX(), v.panY())).build();
                    int k = 2 + i % 4;
                    renderer.render(turned, RenderOptions.interactive(multiplier, k).withThreads(1), realWork);
                }
            } catch (RuntimeException e) {
                // cancelled by real work, or a scene the drag would refuse too: nothing to warm
            }
        }, "volvis-warm-up");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        t.start();
    }
}
