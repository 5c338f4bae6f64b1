package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * Empty-space skipping never changes a colour, on small synthetic volumes (the real-data version is tagged slow):
 * blobs in empty space, sides whose last cell starts a brick of its own (dim − 1 a multiple of 8), views along the
 * axes (rays on brick faces) and oblique ones, every skipping mode and filter, 8- and 16-bit voxels, the composite
 * fast loop and the general one. The truth is every sample taken (skipping off).
 */
class EmptySpaceSkippingTest {
    private static final View[] VIEWS = {View.DEFAULT, new View(90, 0, 0, 1, 0, 0), new View(0, 90, 0, 1, 0, 0),
            new View(180, 0, 0, 1.3, 0, 0), new View(33, -27, 12, 1.1, 0.5, -0.4), new View(-71, 48, 200, 0.9, 0, 0)};

    /** Blobs of high values (one touching the far faces) in a low, slightly noisy background. */
    private static Volume blobs(int nx, int ny, int nz, boolean wide, long seed) {
        Random random = new Random(seed);
        double scale = wide ? 4000 : 250;
        double[][] centres = {{nx * 0.3, ny * 0.4, nz * 0.5, 3}, {nx - 1, ny - 1, nz - 1, 4}, {nx * 0.7, ny * 0.2, nz * 0.8, 2.5}};
        RaycastRendererFixtures.Field f = (i, j, k) -> {
            double v = random.nextInt(3);
            for (double[] c : centres) {
                double r = Math.sqrt((i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]));
                v = Math.max(v, scale * Math.max(0, 1 - r / c[3]));
            }
            return (int) Math.min(scale, v);
        };
        return wide ? shorts(nx, ny, nz, f) : bytes(nx, ny, nz, f);
    }

    private static void assertSkippingChangesNothing(Volume v, Scene s, RenderOptions options, String what) {
        RaycastRenderer skipping = new RaycastRenderer(v);
        RaycastRenderer plain = new RaycastRenderer(v);
        plain.preparation().skipEmptySpace(false);
        double[] expected = plain.renderColors(s, options);
        double[] actual = skipping.renderColors(s, options);
        int shown = 0;
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], actual[i], 0, what + " channel " + i);
            shown += expected[i] != (i % 3 == 0 ? 0.05 : i % 3 == 1 ? 0.1 : 0.15) ? 1 : 0;
        }
        assertTrue(shown > 0, what + ": something is shown");
        EmptySpace space = skipping.preparation().lastClassified();
        if (space != null && s.mode() != Mode.MIP) {
            assertTrue(space.invisibleCount() > 0, what + ": some bricks are skipped");
        }
    }

    @Test
    void everySkippingModeRendersWhatEverySampleGives() {
        Volume[] volumes = {blobs(33, 25, 17, false, 1), blobs(17, 9, 41, true, 2), blobs(26, 19, 23, false, 3)};
        Filter[] filters = {Filter.TRILINEAR, Filter.NEAREST, Filter.TRICUBIC, Filter.BSPLINE};
        Color3 background = new Color3(0.05, 0.1, 0.15);
        int combo = 0;
        for (Mode mode : new Mode[] {Mode.COMPOSITE, Mode.ISOSURFACE, Mode.LEVOY, Mode.KNISS, Mode.MIP}) {
            for (int n = 0; n < 6; n++, combo++) {
                Volume v = volumes[combo % volumes.length];
                Filter filter = filters[combo % filters.length];
                View view = VIEWS[(combo * 5 + n) % VIEWS.length];
                double top = v.max();
                Scene.Builder b = scene(mode, 22, 18).view(view).interpolation(filter).background(background)
                        .step(n % 2 == 0 ? 0.5 : 0.83);
                TransferFunction f = tf(point(0, 0, 0, 0, 0), point(0.3 * top, 0, 0, 0, 0), point(0.5 * top, 0.9, 0.5, 0.2, 0.2),
                        point(0.8 * top, 0.3, 0.7, 1, 0.7), point(top, 1, 1, 1, 0.9));
                Shading shading = n % 3 == 0 ? Shading.NONE : Shading.of(ShadingModel.PHONG);
                Scene s = switch (mode) {
                    case COMPOSITE -> b.transferFunction(f).shading(shading).build();
                    case ISOSURFACE -> b.iso(new IsoSettings(0.3 * top, Color3.WHITE, true)).shading(shading).build();
                    case LEVOY -> b.levoy(new LevoySettings(0.6 * top, 0.4, 0.7, new Color3(1, 0.8, 0.5))).shading(shading).build();
                    case KNISS -> b.kniss(new KnissSettings(0.4 * top, 0.3 * top, 0, 1e9, 0.9, Color3.WHITE)).shading(shading)
                            .build();
                    default -> b.build();
                };
                RenderOptions options = exact();
                if (mode == Mode.COMPOSITE && n >= 3) {
                    options = options.withCompositeFastPath(false); // the general loop, also with trilinear
                }
                assertSkippingChangesNothing(v, s, options, mode.key() + " " + v + " " + filter + " " + view);
            }
        }
    }

    @Test
    void samplesThatCubicFiltersPushBelowTheirBricksValuesAreNotSkipped() {
        // sharp steps from 1000 to 3000 (and one voxel of 0 far away, so that the volume's range has room below
        // 1000): Catmull-Rom undershoots next to the steps, and only those samples are visible
        Volume v = shorts(26, 20, 18, (i, j, k) -> i == 0 && j == 0 && k == 0 ? 0 : (i > 12 && j > 6 && j < 14 ? 3000 : 1000));
        TransferFunction undershoot = tf(point(0, 0, 0, 0, 0), point(850, 0, 0, 0, 0), point(900, 1, 0.3, 0.1, 0.8),
                point(990, 1, 0.3, 0.1, 0.8), point(995, 0, 0, 0, 0));
        for (View view : new View[] {View.DEFAULT, new View(20, 30, 0, 1, 0, 0)}) {
            Scene s = scene(Mode.COMPOSITE, 24, 20).view(view).interpolation(Filter.TRICUBIC).transferFunction(undershoot)
                    .background(new Color3(0.05, 0.1, 0.15)).step(0.5).build();
            assertSkippingChangesNothing(v, s, exact(), "tricubic undershoot " + view);
        }
    }
}
