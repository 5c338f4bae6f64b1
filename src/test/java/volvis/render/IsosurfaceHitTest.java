package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.exact;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.shorts;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.Color3;
import volvis.scene.IsoSettings;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.View;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * The isosurface hit against SCENE.md's rule written out here with the volume's own sampler: the first sample
 * ≥ iso (a sample exactly at iso counts); the first sample of the ray is the hit itself; otherwise bisection
 * between it and the one before, keeping the end whose value is ≥ iso, until the interval is below 1e-4·step
 * (at most 30 halvings). And the shading at the hit for views along no axis, and skipping that never loses a hit
 * whose brick's largest value is the iso value itself.
 */
class IsosurfaceHitTest {
    /** SCENE.md's hit as a fractional sample index, or NaN. */
    private static double rule(Sampler s, double iso, boolean refine, double x0, double y0, double z0, double dx, double dy,
                               double dz, int count) {
        for (int k = 0; k < count; k++) {
            if (s.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz) >= iso) {
                if (k == 0 || !refine) {
                    return k;
                }
                double below = k - 1;
                double above = k;
                for (int i = 0; i < 30 && above - below >= 1e-4; i++) {
                    double mid = (below + above) / 2;
                    if (s.sample(x0 + mid * dx, y0 + mid * dy, z0 + mid * dz) >= iso) {
                        above = mid;
                    } else {
                        below = mid;
                    }
                }
                return above;
            }
        }
        return Double.NaN;
    }

    private static IsosurfaceRay ray(Volume v, double iso, boolean refine, Filter filter, boolean skipping) {
        Scene s = scene(Mode.ISOSURFACE, 4, 4).iso(new IsoSettings(iso, Color3.WHITE, refine)).interpolation(filter).build();
        FramePreparation p = new FramePreparation(v);
        p.skipEmptySpace(skipping);
        return new IsosurfaceRay(p.frame(s, exact()));
    }

    @Test
    void hitsFollowTheRuleOnARampWithCrossingsOnAndOffTheBisectionGrid() {
        Volume ramp = bytes(3, 3, 20, (i, j, k) -> 10 * k); // f = 10·z: trilinear is exact
        Sampler s = Sampler.of(Filter.TRILINEAR, ramp);
        // iso 35 is met exactly at z = 3.5, a bisection midpoint of the samples at z = 3 and 4
        double[] isos = {35, 47.3, 0, 10, 12.5, 180, 190, 191};
        for (double iso : isos) {
            for (boolean refine : new boolean[] {true, false}) {
                for (boolean skipping : new boolean[] {true, false}) {
                    IsosurfaceRay r = ray(ramp, iso, refine, Filter.TRILINEAR, skipping);
                    double[][] rays = {{1, 1, 0, 0, 0, 1, 20}, {1, 1, 0.3, 0, 0, 0.7, 27}, {1, 1, 19, 0, 0, -0.5, 39},
                            {0.2, 1.7, 0, 0.05, -0.03, 0.9, 21}};
                    for (double[] q : rays) {
                        int count = (int) q[6];
                        double want = rule(s, iso, refine, q[0], q[1], q[2], q[3], q[4], q[5], count);
                        double got = r.hit(q[0], q[1], q[2], q[3], q[4], q[5], count);
                        assertEquals(want, got, 0, "iso " + iso + " refine " + refine + " skipping " + skipping + " from z " + q[2]);
                    }
                }
            }
        }
        // the crossing at z = 3.5 is found exactly: bisection keeps the midpoint whose value is exactly iso
        assertEquals(3.5, ray(ramp, 35, true, Filter.TRILINEAR, false).hit(1, 1, 0, 0, 0, 1, 20), 0);
    }

    @Test
    void aSampleExactlyAtTheIsoValueIsAHit() {
        // one voxel of value 100 in a brick of zeros; iso 100 is that brick's largest value: skipping keeps it
        Volume v = bytes(20, 20, 20, (i, j, k) -> i == 11 && j == 12 && k == 13 ? 100 : 0);
        for (boolean skipping : new boolean[] {true, false}) {
            IsosurfaceRay r = ray(v, 100, false, Filter.NEAREST, skipping);
            // down z through the voxel's centre, one sample per voxel: the sample at z = 13 is the hit, index 6
            assertEquals(6, r.hit(11, 12, 19, 0, 0, -1, 20), 0, "skipping " + skipping);
            assertTrue(Double.isNaN(r.hit(11, 10, 19, 0, 0, -1, 20)), "a ray beside it misses");
        }
        // zoom D/20: one pixel a voxel, pixel (11, 7)'s ray runs down the voxel's column x = 11, y = 12
        Scene s = scene(Mode.ISOSURFACE, 20, 20).iso(new IsoSettings(100.0, new Color3(1, 0.5, 0), true))
                .interpolation(Filter.NEAREST).view(new View(0, 0, 0, Math.sqrt(3) * 19 / 20, 0, 0))
                .background(new Color3(0, 0, 1)).step(1.0).build();
        double[] c = new RaycastRenderer(v).renderColors(s, exact());
        int pixel = 3 * (7 * 20 + 11);
        assertEquals(1, c[pixel], 0);
        assertEquals(0.5, c[pixel + 1], 0);
        assertEquals(0, c[pixel + 2], 0);
        assertEquals(1, c[pixel + 5], 0, "the next pixel's ray misses the voxel: background");
    }

    @Test
    void aSurfaceRightAfterASkippedBrickIsHitWhereItBegins() {
        // values below iso up to z = 8 (brick 0 reads voxels z = 0 … 8: invisible), from iso on at z = 9: the ray up z
        // leaves the skipped run at sample 8, and samples 8 and 9 decide the hit
        Volume plane = bytes(12, 12, 30, (i, j, k) -> k <= 8 ? 20 + k : 150 + k);
        for (Filter filter : new Filter[] {Filter.NEAREST, Filter.TRILINEAR}) {
            Sampler s = Sampler.of(filter, plane);
            for (boolean refine : new boolean[] {true, false}) {
                IsosurfaceRay skipping = ray(plane, 100, refine, filter, true);
                for (double step : new double[] {1, 0.5, 0.7}) {
                    int count = (int) (29 / step) + 1;
                    double want = rule(s, 100, refine, 5, 6, 0, 0, 0, step, count);
                    assertEquals(want, skipping.hit(5, 6, 0, 0, 0, step, count), 0, filter + " step " + step + " refine " + refine);
                    assertTrue(want * step >= 8 && want * step < 9 + step, "the hit lies just beyond z = 8: " + want * step);
                }
            }
        }
    }

    @Test
    void shadingAtTheHitFollowsTheSpheresNormalForViewsAlongNoAxis() {
        // f = M − r² (16-bit): Catmull-Rom reproduces it, the iso surface is the sphere of radius R about (24, 24, 24)
        int m = 1728;
        double radius = 15.3;
        Volume v = shorts(49, 49, 49, (i, j, k) -> m - ((i - 24) * (i - 24) + (j - 24) * (j - 24) + (k - 24) * (k - 24)));
        double ka = 0.1;
        double kd = 0.7;
        for (View view : new View[] {new View(30, 20, 0, 1, 0, 0), new View(-125, -35, 70, 1, 0, 0), new View(200, 50, 10, 1, 0, 0)}) {
            Scene s = scene(Mode.ISOSURFACE, 41, 41).view(view).interpolation(Filter.TRICUBIC)
                    .iso(new IsoSettings(m - radius * radius, Color3.WHITE, true)).step(0.5)
                    .shading(new Shading(ShadingModel.PHONG, ka, kd, 0, 10)).build();
            double[] colors = new RaycastRenderer(v).renderColors(s, exact());
            Camera camera = Camera.of(s, v);
            double[] p = new double[3];
            int checked = 0;
            for (int py = 0; py < 41; py += 2) {
                for (int px = 0; px < 41; px += 2) {
                    camera.worldFromImage(px + 0.5, py + 0.5, p);
                    // P lies on the plane through the centre normal to W: its distance to the centre is the ray's
                    double rho = Math.sqrt((p[0] - 24) * (p[0] - 24) + (p[1] - 24) * (p[1] - 24) + (p[2] - 24) * (p[2] - 24));
                    if (rho > 0.8 * radius) {
                        continue;
                    }
                    checked++;
                    double nDotL = Math.sqrt(1 - (rho / radius) * (rho / radius));
                    assertEquals(ka + kd * nDotL, colors[3 * (py * 41 + px)], 0.01, view + " pixel " + px + "," + py);
                }
            }
            assertTrue(checked > 10, "pixels on the sphere: " + checked);
        }
    }

    @Test
    void randomVolumesAndRaysFollowTheRuleWithAndWithoutSkipping() {
        Random random = new Random(31);
        Volume v = bytes(30, 26, 22, (i, j, k) -> random.nextInt(40) == 0 ? 100 + random.nextInt(156) : random.nextInt(60));
        for (Filter filter : new Filter[] {Filter.TRILINEAR, Filter.NEAREST, Filter.BSPLINE}) {
            Sampler s = Sampler.of(filter, v);
            for (double iso : new double[] {80, 150.5, 200}) {
                IsosurfaceRay skipping = ray(v, iso, true, filter, true);
                IsosurfaceRay plain = ray(v, iso, true, filter, false);
                for (int trial = 0; trial < 60; trial++) {
                    double dx = random.nextDouble() - 0.5;
                    double dy = random.nextDouble() - 0.5;
                    double dz = random.nextDouble() - 0.5;
                    double x0 = random.nextDouble() * 29;
                    double y0 = random.nextDouble() * 25;
                    double z0 = random.nextDouble() * 21;
                    int count = 5 + random.nextInt(80);
                    double want = rule(s, iso, true, x0, y0, z0, dx, dy, dz, count);
                    assertEquals(want, plain.hit(x0, y0, z0, dx, dy, dz, count), 0, filter + " iso " + iso + " trial " + trial);
                    assertEquals(want, skipping.hit(x0, y0, z0, dx, dy, dz, count), 0, filter + " iso " + iso + " trial " + trial);
                }
            }
        }
    }
}
