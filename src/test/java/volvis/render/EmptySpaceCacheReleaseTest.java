package volvis.render;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import java.lang.ref.WeakReference;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.TransferFunction;
import volvis.volume.Volume;

/**
 * A renderer whose scene changes spacing lets the volume of the earlier spacing go: its classified empty space
 * is not kept beside the new volume's (it would hold that whole volume, and its gradients, in memory).
 */
class EmptySpaceCacheReleaseTest {
    @Test
    void anEarlierSpacingsVolumeIsReleased() throws InterruptedException {
        Volume v = bytes(20, 18, 16, (i, j, k) -> i + j + k > 30 ? 200 : 0);
        RaycastRenderer renderer = new RaycastRenderer(v);
        TransferFunction table = tf(point(0, 0, 0, 0, 0), point(100, 1, 1, 1, 0), point(255, 1, 1, 1, 1));
        Scene.Builder base = scene(Mode.COMPOSITE, 12, 12).transferFunction(table);
        Scene first = base.spacing(new double[] {1, 1, 2}).build();
        Scene second = base.spacing(new double[] {1, 2, 1}).build();
        WeakReference<Volume> earlier = new WeakReference<>(renderer.preparation().volumeFor(first));
        renderer.renderColors(first, exact());
        assertNotNull(renderer.preparation().lastClassified(), "composite classifies empty space");
        renderer.renderColors(second, exact());
        renderer.renderColors(second, exact());
        for (int i = 0; i < 50 && earlier.get() != null; i++) {
            System.gc();
            Thread.sleep(10);
        }
        assertNull(earlier.get(), "the renderer still holds the volume of the earlier spacing");
    }
}
