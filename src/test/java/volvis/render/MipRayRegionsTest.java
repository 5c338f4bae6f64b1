package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * MIP with its region-by-region walk (highest bound first, skipping what cannot exceed the maximum so far) against
 * the brute-force maximum of every sample, taken here with the volume's own sampler: rays through many regions
 * (more than the walk's first 32), peaks of every height in every order along the ray, rays that start and end
 * outside the volume.
 */
class MipRayRegionsTest {
    /** The largest of the ray's samples, each taken with the filter's sampler. */
    private static double bruteForce(Sampler s, double x0, double y0, double z0, double dx, double dy, double dz, int count) {
        double max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < count; k++) {
            max = Math.max(max, s.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz));
        }
        return max;
    }

    private static MipRay skippingRay(Volume v, Filter filter) {
        Frame frame = new FramePreparation(v).frame(scene(Mode.MIP, 4, 4).interpolation(filter).build(), exact());
        assertNotNull(frame.emptySpace, "MIP frames skip by the value bounds");
        return new MipRay(frame);
    }

    @Test
    void aLongRayThroughManyRegionsFindsTheLargestSample() {
        Random random = new Random(3);
        // 1 000 voxels along z: a ray down z crosses about 42 regions of 3 bricks; peaks of random height (some
        // below, some above the running maximum at any point) in random places
        int[] peaks = new int[1000];
        for (int n = 0; n < 40; n++) {
            peaks[random.nextInt(1000)] = 20 + random.nextInt(235);
        }
        Volume v = bytes(9, 9, 1000, (i, j, k) -> peaks[k] > 0 && i == 4 && j == 4 ? peaks[k] : random.nextInt(15));
        for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST}) {
            MipRay ray = skippingRay(v, filter);
            Sampler s = Sampler.of(filter, v);
            for (int trial = 0; trial < 60; trial++) {
                double x0 = 4 + (random.nextDouble() - 0.5) * 2;
                double y0 = 4 + (random.nextDouble() - 0.5) * 2;
                double z0 = trial % 2 == 0 ? 999 : random.nextDouble() * 999;
                double dz = (trial % 2 == 0 ? -1 : 1) * (0.3 + random.nextDouble());
                double dx = (random.nextDouble() - 0.5) * 0.004;
                double dy = (random.nextDouble() - 0.5) * 0.004;
                int count = trial % 2 == 0 ? (int) (999 / -dz) + 1 : 1 + (int) ((999 - z0) / dz);
                assertEquals(bruteForce(s, x0, y0, z0, dx, dy, dz, count), ray.maximum(x0, y0, z0, dx, dy, dz, count), 0,
                        filter + " trial " + trial);
            }
        }
    }

    @Test
    void peaksInEveryOrderAlongObliqueRaysGiveTheBruteForceMaximum() {
        Random random = new Random(17);
        for (int volume = 0; volume < 4; volume++) {
            int nx = 40 + random.nextInt(20);
            int ny = 30 + random.nextInt(20);
            int nz = 30 + random.nextInt(20);
            boolean wide = volume % 2 == 0;
            Volume v = wide
                    ? shorts(nx, ny, nz, (i, j, k) -> random.nextInt(800) == 0 ? 300 + random.nextInt(3700) : random.nextInt(100))
                    : bytes(nx, ny, nz, (i, j, k) -> random.nextInt(500) == 0 ? 40 + random.nextInt(215) : random.nextInt(30));
            for (Filter filter : volume < 2 ? new Filter[] {Filter.TRILINEAR, Filter.NEAREST}
                    : new Filter[] {volume == 2 ? Filter.TRICUBIC : Filter.TRILINEAR}) {
                MipRay ray = skippingRay(v, filter);
                Sampler s = Sampler.of(filter, v);
                for (int trial = 0; trial < 50; trial++) {
                    // from a little outside one face to a little beyond the opposite one
                    double dx = random.nextDouble() - 0.5;
                    double dy = random.nextDouble() - 0.5;
                    double dz = random.nextDouble() - 0.5;
                    double length = Math.sqrt(dx * dx + dy * dy + dz * dz);
                    double step = 0.2 + random.nextDouble() * 0.8;
                    dx *= step / length;
                    dy *= step / length;
                    dz *= step / length;
                    int count = (int) (1.2 * Math.max(nx, Math.max(ny, nz)) / step);
                    double x0 = (nx - 1) / 2.0 - dx * count / 2 + random.nextDouble() * 4 - 2;
                    double y0 = (ny - 1) / 2.0 - dy * count / 2 + random.nextDouble() * 4 - 2;
                    double z0 = (nz - 1) / 2.0 - dz * count / 2 + random.nextDouble() * 4 - 2;
                    assertEquals(bruteForce(s, x0, y0, z0, dx, dy, dz, count), ray.maximum(x0, y0, z0, dx, dy, dz, count), 0,
                            v + " " + filter + " trial " + trial);
                }
            }
        }
    }

    @Test
    void aLonePeakDeepInsideIsFoundFromEveryDirection() {
        // regions of bricks around the faces hold only noise; the peak's region is the only one with a high bound
        Volume v = bytes(48, 40, 44, (i, j, k) -> i == 27 && j == 21 && k == 25 ? 250 : (i * 7 + j * 3 + k) % 11);
        Random random = new Random(8);
        for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST}) {
            MipRay ray = skippingRay(v, filter);
            Sampler s = Sampler.of(filter, v);
            for (int trial = 0; trial < 40; trial++) {
                double[] d = new double[3];
                if (trial < 6) {
                    d[trial / 2] = trial % 2 == 0 ? 0.7 : -0.7; // along each axis, both ways
                } else {
                    for (int i = 0; i < 3; i++) {
                        d[i] = random.nextDouble() - 0.5;
                    }
                }
                // through the peak, from beyond one face to beyond the other
                int count = 200;
                double x0 = 27 - d[0] * count / 2;
                double y0 = 21 - d[1] * count / 2;
                double z0 = 25 - d[2] * count / 2;
                double want = bruteForce(s, x0, y0, z0, d[0], d[1], d[2], count);
                assertEquals(want, ray.maximum(x0, y0, z0, d[0], d[1], d[2], count), 0, filter + " trial " + trial);
                if (trial < 6) {
                    assertEquals(250, want, 0, "the axis rays meet the peak's voxel");
                }
            }
        }
    }

    @Test
    void aRayWithoutSamplesHasNoMaximumAndMipsBoundsAreTheVolumes() {
        Volume v = bytes(10, 10, 10, (i, j, k) -> i + j + k);
        MipRay skipping = skippingRay(v, Filter.TRILINEAR);
        assertEquals(Double.NEGATIVE_INFINITY, skipping.maximum(1, 1, 1, 0, 0, 1, 0), 0);
        // also after a ray with samples (its regions are still in the scratch arrays)
        assertEquals(3 + 3 + 9, skipping.maximum(3, 3, 0, 0, 0, 1, 10), 0);
        assertEquals(Double.NEGATIVE_INFINITY, skipping.maximum(1, 1, 1, 0, 0, 1, 0), 0);
        Scene s = scene(Mode.MIP, 4, 4).build();
        assertEquals(Double.NEGATIVE_INFINITY, new MipRay(new Frame(s, exact(), v, null)).maximum(1, 1, 1, 0, 0, 1, 0), 0);
        EmptySpace bounds = EmptySpace.bounds(v, Filter.TRILINEAR);
        assertSame(bounds, MipRay.NEEDS.visible(bounds, null), "MIP skips by the bounds alone");
    }
}
