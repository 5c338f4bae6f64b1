package volvis.render;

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
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.scene;
import static volvis.render.RaycastRendererFixtures.tf;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * Empty-space skipping: every filter's samples stay within their brick's bounds, and skipping leaves the
 * image unchanged (against the no-skip path) on a real CT with random transfer functions and every mode.
 */
class EmptySpaceTest {
    private static final Path CT = Path.of("..", "shared", "datasets", "real", "ct_lidc2_chest_256x256x133_uint8.fld");

    @Test
    void samplesLieWithinTheBoundsOfTheirBrick() {
        Random random = new Random(11);
        int[] dims = {21, 18, 12};
        short[] data = new short[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < data.length; i++) {
            // sharp steps next to flat bricks: where Catmull-Rom overshoots most
            data[i] = (short) (random.nextInt(4) == 0 ? random.nextInt(65536) : 1000);
        }
        Volume v = Volume.ofShorts("steps", dims, new double[] {1, 1, 1}, data);
        for (Filter f : Filter.values()) {
            EmptySpace space = EmptySpace.bounds(v, f);
            Sampler sampler = Sampler.of(f, v);
            VoxelSampler frameSampler = new VoxelSampler(f, v);
            for (int n = 0; n < 20000; n++) {
                double x = -0.2 + random.nextDouble() * 20.4;
                double y = -0.2 + random.nextDouble() * 17.4;
                double z = -0.2 + random.nextDouble() * 11.4;
                if (n % 7 == 0) {
                    x = Math.rint(x); // cell and brick borders
                }
                double s = sampler.sample(x, y, z);
                assertEquals(s, frameSampler.sample(x, y, z), 0, f + " frame sampler at " + x + "," + y + "," + z);
                int b = EmptySpace.brick(space.span(x, y, z, 0.3, -0.2, 0.1));
                assertTrue(s <= space.upper(b), f + " sample " + s + " above its brick's bound at " + x + "," + y + "," + z);
            }
        }
    }

    @Test
    void runsNeverLeaveTheirBrick() {
        Volume v = Volume.ofBytes("v", new int[] {40, 30, 20}, new double[] {1, 1, 1}, new byte[40 * 30 * 20]);
        EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR);
        Random random = new Random(5);
        for (int n = 0; n < 2000; n++) {
            double x = random.nextDouble() * 39;
            double y = random.nextDouble() * 29;
            double z = random.nextDouble() * 19;
            double dx = (random.nextDouble() - 0.5) * (n % 3 == 0 ? 0 : 1);
            double dy = (random.nextDouble() - 0.5);
            double dz = (random.nextDouble() - 0.5) * 0.01;
            long span = space.span(x, y, z, dx, dy, dz);
            int run = Math.min(EmptySpace.run(span), 500);
            for (int m = 0; m < run; m++) {
                double px = x + m * dx;
                double py = y + m * dy;
                double pz = z + m * dz;
                assertEquals(EmptySpace.brick(span), EmptySpace.brick(space.span(px, py, pz, dx, dy, dz)),
                        "sample " + m + " of a run of " + run);
            }
        }
    }

    @Test
    void runsEndAtTheFaceNotAStepBeforeIt() {
        Volume v = Volume.ofBytes("v", new int[] {40, 30, 20}, new double[] {1, 1, 1}, new byte[40 * 30 * 20]);
        EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR);
        Random random = new Random(9);
        for (int n = 0; n < 20000; n++) {
            // starts on and next to brick faces, steps from tiny to large, some axes still
            double x = n % 4 == 0 ? 8 * (1 + random.nextInt(4)) - 1e-12 * random.nextInt(3) : random.nextDouble() * 39;
            double y = n % 5 == 0 ? 8 * (1 + random.nextInt(3)) : random.nextDouble() * 29;
            double z = random.nextDouble() * 19;
            double scale = Math.pow(10, -random.nextInt(9));
            double dx = (random.nextDouble() - 0.5) * scale * (n % 7 == 0 ? 0 : 1);
            double dy = (random.nextDouble() - 0.5) * (n % 3 == 0 ? 1e-9 : 1);
            double dz = (random.nextDouble() - 0.5) * 0.3;
            long span = space.span(x, y, z, dx, dy, dz);
            int run = EmptySpace.run(span);
            int brick = EmptySpace.brick(span);
            // every sample of the run, computed as the renderers compute it, is in the run's brick
            for (int m : new int[] {0, run / 2, run - 1}) {
                assertEquals(brick, EmptySpace.brick(space.span(x + m * dx, y + m * dy, z + m * dz, dx, dy, dz)),
                        "sample " + m + " of a run of " + run + " from " + x + "," + y + "," + z);
            }
            // and the run is not short: the sample after it is beyond the face (or within the margin of it)
            double px = x + run * dx;
            double py = y + run * dy;
            double pz = z + run * dz;
            boolean inside = px >= 0 && px <= 39 && py >= 0 && py <= 29 && pz >= 0 && pz <= 19;
            if (inside && run < Integer.MAX_VALUE) {
                boolean onFace = nearFace(px) || nearFace(py) || nearFace(pz);
                assertTrue(brick != EmptySpace.brick(space.span(px, py, pz, dx, dy, dz)) || onFace,
                        "run of " + run + " from " + x + "," + y + "," + z + " ends before the brick's face");
            }
        }
    }

    @Test
    void clearanceIsTheChessboardDistanceToTheNearestVisibleBrick() {
        Random random = new Random(4);
        int nx = 9;
        int ny = 7;
        int nz = 5;
        boolean[] visible = new boolean[nx * ny * nz];
        for (int i = 0; i < visible.length; i++) {
            visible[i] = random.nextInt(40) == 0;
        }
        byte[] clearance = EmptySpace.clearance(visible, nx, ny, nz);
        for (int i = 0; i < visible.length; i++) {
            int best = EmptySpace.MAX_CLEARANCE;
            for (int j = 0; j < visible.length; j++) {
                if (visible[j]) {
                    int d = Math.max(Math.abs(i % nx - j % nx), Math.max(Math.abs(i / nx % ny - j / nx % ny),
                            Math.abs(i / (nx * ny) - j / (nx * ny))));
                    best = Math.min(best, d);
                }
            }
            assertEquals(best, clearance[i], "brick " + i);
        }
    }

    @Test
    void invisibleRunsCrossOnlyInvisibleBricks() {
        Random random = new Random(12);
        int[] dims = {70, 50, 41};
        byte[] data = new byte[dims[0] * dims[1] * dims[2]];
        for (int n = 0; n < 6; n++) { // a few small opaque blobs in empty space
            int cx = random.nextInt(dims[0]);
            int cy = random.nextInt(dims[1]);
            int cz = random.nextInt(dims[2]);
            data[cx + dims[0] * (cy + dims[1] * cz)] = (byte) 200;
        }
        Volume v = Volume.ofBytes("blobs", dims, new double[] {1, 1, 1}, data);
        TransferTable table = TransferTable.build(tf(point(0, 0, 0, 0, 0), point(100, 1, 1, 1, 0), point(255, 1, 1, 1, 1)),
                v.min(), v.max(), 1);
        EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR).visibleWhereOpaque(table);
        assertTrue(space.invisibleCount() > 0);
        int longRuns = 0;
        for (int n = 0; n < 3000; n++) {
            double x = random.nextDouble() * 69;
            double y = random.nextDouble() * 49;
            double z = random.nextDouble() * 40;
            double dx = random.nextDouble() - 0.5;
            double dy = random.nextDouble() - 0.5;
            double dz = (random.nextDouble() - 0.5) * (n % 4 == 0 ? 0 : 1);
            long span = space.span(x, y, z, dx, dy, dz);
            if (space.visible(EmptySpace.brick(span))) {
                continue;
            }
            int run = Math.min(EmptySpace.run(span), 2000);
            for (int m = 0; m < run; m++) {
                double px = x + m * dx;
                double py = y + m * dy;
                double pz = z + m * dz;
                if (px < 0 || px > 69 || py < 0 || py > 49 || pz < 0 || pz > 40) {
                    break; // past the volume: the ray has no such samples
                }
                int b = EmptySpace.brick(space.span(px, py, pz, dx, dy, dz));
                assertTrue(!space.visible(b), "sample " + m + " of an invisible run of " + run + " is in visible brick " + b);
            }
            longRuns += space.clearance(EmptySpace.brick(span)) > 1 ? 1 : 0;
        }
        assertTrue(longRuns > 100, "cubes of several bricks must have been crossed: " + longRuns);
    }

    @Test
    void regionMaximaAreTheLargestBoundWithinReachOnEveryAxis() {
        Random random = new Random(17);
        int nx = 5;
        int ny = 4;
        int nz = 3;
        double[] values = new double[nx * ny * nz];
        for (int i = 0; i < values.length; i++) {
            values[i] = random.nextInt(1000);
        }
        for (int reach = 0; reach <= 2; reach++) {
            double[] m = EmptySpace.regionMaxima(values, nx, ny, nz, reach);
            for (int z = 0; z < nz; z++) {
                for (int y = 0; y < ny; y++) {
                    for (int x = 0; x < nx; x++) {
                        double expected = Double.NEGATIVE_INFINITY;
                        for (int c = Math.max(z - reach, 0); c <= Math.min(z + reach, nz - 1); c++) {
                            for (int b = Math.max(y - reach, 0); b <= Math.min(y + reach, ny - 1); b++) {
                                for (int a = Math.max(x - reach, 0); a <= Math.min(x + reach, nx - 1); a++) {
                                    expected = Math.max(expected, values[a + nx * (b + ny * c)]);
                                }
                            }
                        }
                        assertEquals(expected, m[x + nx * (y + ny * z)], "reach " + reach + " at " + x + "," + y + "," + z);
                    }
                }
            }
        }
    }

    @Test
    void regionRunsStayWithinTheirRegionAndItsBound() {
        Random random = new Random(23);
        int[] dims = {45, 38, 29};
        short[] data = new short[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < data.length; i++) {
            data[i] = (short) (random.nextInt(50) == 0 ? random.nextInt(65536) : random.nextInt(100));
        }
        Volume v = Volume.ofShorts("sparse", dims, new double[] {1, 1, 1}, data);
        EmptySpace space = EmptySpace.bounds(v, Filter.TRILINEAR);
        Sampler sampler = Sampler.of(Filter.TRILINEAR, v);
        int bricksX = space.bricks().bricksX();
        int bricksY = space.bricks().bricksY();
        int longRuns = 0;
        for (int n = 0; n < 3000; n++) {
            double x = -1 + random.nextDouble() * 46;
            double y = -1 + random.nextDouble() * 39;
            double z = -1 + random.nextDouble() * 30;
            double dx = (random.nextDouble() - 0.5) * (n % 5 == 0 ? 0 : 1);
            double dy = random.nextDouble() - 0.5;
            double dz = (random.nextDouble() - 0.5) * (n % 3 == 0 ? 0.01 : 1);
            long span = space.regionFrom(0, Integer.MAX_VALUE, x, y, z, dx, dy, dz, EmptySpace.reciprocal(dx),
                    EmptySpace.reciprocal(dy), EmptySpace.reciprocal(dz));
            int centre = EmptySpace.brick(span);
            int run = Math.min(EmptySpace.run(span), 400);
            longRuns += run > 16 ? 1 : 0;
            for (int m = 0; m < run; m++) {
                double px = x + m * dx;
                double py = y + m * dy;
                double pz = z + m * dz;
                int b = EmptySpace.brick(space.span(px, py, pz, dx, dy, dz));
                assertTrue(Math.abs(b % bricksX - centre % bricksX) <= EmptySpace.REGION_REACH
                        && Math.abs(b / bricksX % bricksY - centre / bricksX % bricksY) <= EmptySpace.REGION_REACH
                        && Math.abs(b / (bricksX * bricksY) - centre / (bricksX * bricksY)) <= EmptySpace.REGION_REACH,
                        "sample " + m + " of a region run of " + run + " left the region");
                assertTrue(sampler.sample(px, py, pz) <= space.regionUpper(centre), "sample above its region's bound");
            }
        }
        assertTrue(longRuns > 500, "region runs should reach beyond one brick: " + longRuns);
    }

    /** Whether coordinate c lies within twice the margin of a brick face (a multiple of 8). */
    private static boolean nearFace(double c) {
        return Math.abs(c - 8 * Math.rint(c / 8)) <= 2 * EmptySpace.FACE_MARGIN + 1e-12;
    }

    @Test
    void skippingCellsByTheirRangeTableLeavesCompositeUnchanged() {
        // 8-bit blobs in a dim background: bricks mix transparent and visible cells, which the fused loop
        // skips by the volume's cell-range table with skipping on and by their eight corners without
        Random random = new Random(31);
        int[][] centres = new int[12][];
        for (int c = 0; c < centres.length; c++) {
            centres[c] = new int[] {random.nextInt(56), random.nextInt(46), random.nextInt(36), 10 + random.nextInt(20)};
        }
        Volume v = RaycastRendererFixtures.bytes(56, 46, 36, (i, j, k) -> {
            int value = 20 + (i * 7 + j * 3 + k) % 40;
            for (int[] c : centres) {
                int d2 = (i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]);
                if (d2 < c[3] * c[3]) {
                    value = Math.max(value, 250 - (int) (6 * Math.sqrt(d2)));
                }
            }
            return value;
        });
        RaycastRenderer skipping = new RaycastRenderer(v);
        RaycastRenderer plain = new RaycastRenderer(v);
        plain.preparation().skipEmptySpace(false);
        for (int trial = 0; trial < 6; trial++) {
            double edge = 70 + 30 * random.nextDouble();
            TransferFunction t = tf(point(0, 0, 0, 0, 0), point(edge, 0.5, 0.3, 0.2, 0),
                    point(edge + 40, 0.9, 0.7, 0.4, 0.2 + 0.4 * random.nextDouble()), point(255, 1, 1, 1, 0.8));
            Shading shading = trial % 2 == 0 ? Shading.of(ShadingModel.PHONG) : Shading.NONE;
            Scene s = scene(Mode.COMPOSITE, 48, 40).view(new View(random.nextDouble() * 360, random.nextDouble() * 180 - 90, 0, 1, 0, 0))
                    .step(0.4 + random.nextDouble()).transferFunction(t).shading(shading).build();
            double[] expected = plain.renderColors(s, RenderOptions.full().withThreads(2));
            double[] actual = skipping.renderColors(s, RenderOptions.full().withThreads(2));
            for (int i = 0; i < expected.length; i++) {
                // shaded samples in dense bricks read stored gradients in float with skipping on (N·L to ~1e-7,
                // here up to 2e-7 on a channel); a wrongly skipped sample moves a channel by far more
                assertEquals(expected[i], actual[i], shading.enabled() ? 1e-6 : 0, "trial " + trial + " channel " + i);
            }
        }
    }

    @Test
    @Tag("slow") // real data: left out of the mutation run (see .ci/mutation)
    void skippingLeavesEveryModeUnchangedOnARealCt() throws IOException {
        Assumptions.assumeTrue(Files.isRegularFile(CT), "shared datasets absent");
        Volume ct = VolumeIO.read(CT).withSpacing(new double[] {1.40625, 1.40625, 2.5});
        Random random = new Random(2024);
        RaycastRenderer skipping = new RaycastRenderer(ct);
        RaycastRenderer plain = new RaycastRenderer(ct);
        plain.preparation().skipEmptySpace(false);
        Filter[] filters = {Filter.TRILINEAR, Filter.NEAREST, Filter.TRICUBIC, Filter.BSPLINE};
        int skippedSomewhere = 0;
        for (int trial = 0; trial < 12; trial++) {
            Filter f = filters[trial % filters.length];
            double a = 60 + random.nextDouble() * 120;
            double w = 2 + random.nextDouble() * 40;
            TransferFunction t = tf(point(0, 0, 0, 0, 0), point(a, 0.3, 0.2, 0.1, 0),
                    point(a + w, random.nextDouble(), random.nextDouble(), 1, 0.05 + 0.5 * random.nextDouble()),
                    point(Math.min(a + 2 * w, 254), 1, 1, 1, 0), point(255, 1, 1, 1, random.nextInt(2) * 0.3));
            View view = new View(random.nextDouble() * 360, random.nextDouble() * 180 - 90, 0, 1, 0, 0);
            Shading shading = trial % 2 == 0 ? Shading.of(ShadingModel.PHONG) : Shading.NONE;
            Scene base = scene(Mode.COMPOSITE, 40, 40).spacing(ct.spacing()).view(view).interpolation(f)
                    .step(0.7 + random.nextDouble()).transferFunction(t).shading(shading)
                    .iso(new IsoSettings(a + w, Color3.WHITE, true))
                    .levoy(new LevoySettings(a + w, 0.5, 0.6, Color3.WHITE))
                    .kniss(new KnissSettings(a + w, 20, 0, 500, 0.5, Color3.WHITE)).build();
            for (Mode mode : new Mode[] {Mode.COMPOSITE, Mode.MIP, Mode.ISOSURFACE, Mode.LEVOY, Mode.KNISS}) {
                Scene s = base.toBuilder().mode(mode).build();
                RenderOptions options = RenderOptions.full().withThreads(2);
                double[] expected = plain.renderColors(s, options);
                double[] actual = skipping.renderColors(s, options);
                // composite + shading reads stored gradients in float in dense bricks, which exist only with
                // skipping (1e-7 apart at most); a skipped visible sample moves a channel far more
                double tolerance = mode == Mode.COMPOSITE ? 1e-7 : 1e-9;
                for (int i = 0; i < expected.length; i++) {
                    assertEquals(expected[i], actual[i], tolerance, mode + " " + f + " trial " + trial + " channel " + i);
                }
            }
            if (skipping.preparation().lastClassified() != null && skipping.preparation().lastClassified().invisibleCount() > 0) {
                skippedSomewhere++;
            }
        }
        assertTrue(skippedSomewhere > 6, "skipping must have had invisible bricks to skip: " + skippedSomewhere);
    }
}
