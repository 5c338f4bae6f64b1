package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import java.util.function.IntUnaryOperator;
import org.junit.jupiter.api.Test;

/** The contract of every filter, checked against independent truth (textbook kernels, exact polynomials). */
class SamplerTest {
    private static final double EPS = 1e-9;

    /** A volume of the given type whose voxel values are f(x, y, z). */
    static Volume volume(int nx, int ny, int nz, VoxelType type, VoxelValues f) {
        int n = nx * ny * nz;
        byte[] b = new byte[n];
        short[] s = new short[n];
        for (int z = 0; z < nz; z++) {
            for (int y = 0; y < ny; y++) {
                for (int x = 0; x < nx; x++) {
                    int v = f.at(x, y, z);
                    if (v < 0 || v > type.maxValue()) {
                        throw new IllegalArgumentException("test value " + v + " does not fit " + type);
                    }
                    b[x + nx * (y + ny * z)] = (byte) v;
                    s[x + nx * (y + ny * z)] = (short) v;
                }
            }
        }
        int[] dims = {nx, ny, nz};
        double[] spacing = {1, 1, 1};
        return type == VoxelType.UINT8 ? Volume.ofBytes("test", dims, spacing, b) : Volume.ofShorts("test", dims, spacing, s);
    }

    interface VoxelValues {
        int at(int x, int y, int z);
    }

    static Volume randomVolume(int nx, int ny, int nz, VoxelType type, long seed) {
        Random r = new Random(seed);
        int[] values = new int[nx * ny * nz];
        for (int i = 0; i < values.length; i++) {
            values[i] = r.nextInt(type.maxValue() + 1);
        }
        return volume(nx, ny, nz, type, (x, y, z) -> values[x + nx * (y + ny * z)]);
    }

    /** Keys' Catmull-Rom kernel (a = -0.5) as a function of distance. */
    static double catmullRomKernel(double d) {
        d = Math.abs(d);
        if (d < 1) {
            return 1.5 * d * d * d - 2.5 * d * d + 1;
        }
        return d < 2 ? -0.5 * d * d * d + 2.5 * d * d - 4 * d + 2 : 0;
    }

    /** The uniform cubic B-spline as a function of distance. */
    static double bSplineKernel(double d) {
        d = Math.abs(d);
        if (d < 1) {
            return (4 - 6 * d * d + 3 * d * d * d) / 6;
        }
        return d < 2 ? (2 - d) * (2 - d) * (2 - d) / 6 : 0;
    }

    /** Brute force: clamp the point to the box, then Σ k(x - i)·k(y - j)·k(z - l)·v(clamped i, j, l). */
    static double reference(Volume v, java.util.function.DoubleUnaryOperator kernel, double x, double y, double z) {
        x = Math.max(0, Math.min(v.dimX() - 1, x));
        y = Math.max(0, Math.min(v.dimY() - 1, y));
        z = Math.max(0, Math.min(v.dimZ() - 1, z));
        double sum = 0;
        for (int l = (int) z - 3; l <= (int) z + 3; l++) {
            for (int j = (int) y - 3; j <= (int) y + 3; j++) {
                for (int i = (int) x - 3; i <= (int) x + 3; i++) {
                    double w = kernel.applyAsDouble(x - i) * kernel.applyAsDouble(y - j) * kernel.applyAsDouble(z - l);
                    sum += w * v.valueClamped(i, j, l);
                }
            }
        }
        return sum;
    }

    @Test
    void factoryGivesEachFilterItsSampler() {
        Volume v = randomVolume(3, 3, 3, VoxelType.UINT8, 1);
        for (Filter f : Filter.values()) {
            Sampler s = Sampler.of(f, v);
            assertEquals(f, s.filter());
            assertSame(v, s.volume());
        }
    }

    @Test
    void interpolatingFiltersAreExactAtGridPoints() {
        for (VoxelType type : VoxelType.values()) {
            Volume v = randomVolume(7, 5, 6, type, 2);
            for (Filter f : new Filter[] {Filter.NEAREST, Filter.TRILINEAR, Filter.TRICUBIC}) {
                Sampler s = Sampler.of(f, v);
                for (int z = 0; z < 6; z++) {
                    for (int y = 0; y < 5; y++) {
                        for (int x = 0; x < 7; x++) {
                            assertEquals(v.value(x, y, z), s.sample(x, y, z), EPS, f + " " + type + " at " + x + "," + y + "," + z);
                        }
                    }
                }
            }
        }
    }

    @Test
    void bSplineAtGridPointsIsTheOneFourOneAverage() {
        for (VoxelType type : VoxelType.values()) {
            Volume v = randomVolume(6, 5, 4, type, 3);
            Sampler s = Sampler.of(Filter.BSPLINE, v);
            double[] w = {1 / 6.0, 4 / 6.0, 1 / 6.0};
            for (int z = 0; z < 4; z++) {
                for (int y = 0; y < 5; y++) {
                    for (int x = 0; x < 6; x++) {
                        double expected = 0;
                        for (int c = 0; c < 3; c++) {
                            for (int b = 0; b < 3; b++) {
                                for (int a = 0; a < 3; a++) {
                                    expected += w[a] * w[b] * w[c] * v.valueClamped(x + a - 1, y + b - 1, z + c - 1);
                                }
                            }
                        }
                        assertEquals(expected, s.sample(x, y, z), 1e-9 * type.maxValue(), type + " at " + x + "," + y + "," + z);
                    }
                }
            }
        }
    }

    @Test
    void cubicFiltersMatchTheTextbookKernelsEverywhere() {
        Random r = new Random(4);
        for (VoxelType type : VoxelType.values()) {
            Volume v = randomVolume(6, 7, 5, type, 5);
            Sampler cr = Sampler.of(Filter.TRICUBIC, v);
            Sampler bs = Sampler.of(Filter.BSPLINE, v);
            for (int k = 0; k < 2000; k++) {
                // points inside, on and beyond the border
                double x = -2 + 9 * r.nextDouble();
                double y = -2 + 10 * r.nextDouble();
                double z = -2 + 8 * r.nextDouble();
                double expectedCr = Math.max(v.min(), Math.min(v.max(), reference(v, SamplerTest::catmullRomKernel, x, y, z)));
                assertEquals(expectedCr, cr.sample(x, y, z), 1e-9 * type.maxValue(), "tricubic at " + x + "," + y + "," + z);
                assertEquals(reference(v, SamplerTest::bSplineKernel, x, y, z), bs.sample(x, y, z), 1e-9 * type.maxValue(),
                        "bspline at " + x + "," + y + "," + z);
            }
        }
    }

    @Test
    void trilinearReproducesAnyLinearFunction() {
        Random r = new Random(6);
        for (int trial = 0; trial < 20; trial++) {
            VoxelType type = trial % 2 == 0 ? VoxelType.UINT16 : VoxelType.UINT8;
            int nx = 2 + r.nextInt(8);
            int ny = 2 + r.nextInt(8);
            int nz = 2 + r.nextInt(8);
            int limit = type == VoxelType.UINT8 ? 9 : 700;
            int a = r.nextInt(limit);
            int bx = r.nextInt(limit);
            int by = r.nextInt(limit);
            int bz = r.nextInt(limit);
            Volume v = volume(nx, ny, nz, type, (x, y, z) -> a + bx * x + by * y + bz * z);
            Sampler s = Sampler.of(Filter.TRILINEAR, v);
            for (int k = 0; k < 500; k++) {
                double x = (nx - 1) * r.nextDouble();
                double y = (ny - 1) * r.nextDouble();
                double z = (nz - 1) * r.nextDouble();
                assertEquals(a + bx * x + by * y + bz * z, s.sample(x, y, z), 1e-9 * limit * 30);
            }
            // the far faces and corners too
            assertEquals(a + bx * (nx - 1) + by * (ny - 1) + bz * (nz - 1), s.sample(nx - 1, ny - 1, nz - 1), EPS);
        }
    }

    @Test
    void catmullRomReproducesQuadraticsInOneDimensionAwayFromTheBorder() {
        Random r = new Random(7);
        for (int axis = 0; axis < 3; axis++) {
            int n = 24;
            int[] dims = {3, 3, 3};
            dims[axis] = n;
            // increasing on [0, n-1] (vertex left of 0), so no value is clipped by the [min, max] clamp
            int a = r.nextInt(100);
            int b = 1 + r.nextInt(20);
            int c = 1 + r.nextInt(20);
            int ax = axis;
            Volume v = volume(dims[0], dims[1], dims[2], VoxelType.UINT16, (x, y, z) -> {
                int t = ax == 0 ? x : ax == 1 ? y : z;
                return a + b * t + c * t * t;
            });
            Sampler s = Sampler.of(Filter.TRICUBIC, v);
            for (int k = 0; k < 500; k++) {
                double t = 1 + (n - 3) * r.nextDouble(); // taps t-1 .. t+2 stay inside
                double[] p = {1 + r.nextDouble() * 0.9, 0.3 + r.nextDouble(), 0.2 + r.nextDouble()};
                p[axis] = t;
                assertEquals(a + b * t + c * t * t, s.sample(p[0], p[1], p[2]), 1e-8, "axis " + axis + " t " + t);
            }
        }
    }

    @Test
    void bSplineReproducesLinearFunctionsAwayFromTheBorder() {
        Random r = new Random(8);
        int nx = 9;
        int ny = 8;
        int nz = 7;
        int a = r.nextInt(500);
        int bx = r.nextInt(300);
        int by = r.nextInt(300);
        int bz = r.nextInt(300);
        Volume v = volume(nx, ny, nz, VoxelType.UINT16, (x, y, z) -> a + bx * x + by * y + bz * z);
        Sampler s = Sampler.of(Filter.BSPLINE, v);
        for (int k = 0; k < 2000; k++) {
            double x = 1 + (nx - 3) * r.nextDouble();
            double y = 1 + (ny - 3) * r.nextDouble();
            double z = 1 + (nz - 3) * r.nextDouble();
            assertEquals(a + bx * x + by * y + bz * z, s.sample(x, y, z), 1e-8);
        }
    }

    @Test
    void outsideTheGridEveryFilterClampsToTheEdge() {
        Volume v = randomVolume(5, 4, 6, VoxelType.UINT16, 9);
        Random r = new Random(10);
        for (Filter f : Filter.values()) {
            Sampler s = Sampler.of(f, v);
            for (int k = 0; k < 500; k++) {
                double x = -5 + 15 * r.nextDouble();
                double y = -5 + 14 * r.nextDouble();
                double z = -5 + 16 * r.nextDouble();
                double cx = Math.max(0, Math.min(4, x));
                double cy = Math.max(0, Math.min(3, y));
                double cz = Math.max(0, Math.min(5, z));
                assertEquals(s.sample(cx, cy, cz), s.sample(x, y, z), 0, f + " at " + x + "," + y + "," + z);
            }
            assertEquals(s.sample(0, 0, 0), s.sample(-1e300, Double.NEGATIVE_INFINITY, -7), 0, f.key());
            assertEquals(s.sample(4, 3, 5), s.sample(1e300, Double.POSITIVE_INFINITY, 1e12), 0, f.key());
            assertEquals(s.sample(0, 0, 0), s.sample(Double.NaN, Double.NaN, Double.NaN), 0, f.key() + " NaN");
        }
        // nearest and trilinear give the edge voxel itself
        assertEquals(v.value(0, 3, 5), Sampler.of(Filter.NEAREST, v).sample(-3, 9, 7.7), 0);
        assertEquals(v.value(4, 0, 2), Sampler.of(Filter.TRILINEAR, v).sample(6, -2, 2), 0);
    }

    @Test
    void nearestRoundsHalfUp() {
        Volume v = volume(5, 1, 1, VoxelType.UINT8, (x, y, z) -> 10 * x);
        Sampler s = Sampler.of(Filter.NEAREST, v);
        assertEquals(20, s.sample(1.5, 0, 0));
        assertEquals(10, s.sample(1.4999, 0, 0));
        assertEquals(10, s.sample(0.5, 0, 0));
        assertEquals(0, s.sample(0.4999, 0, 0));
        assertEquals(0, s.sample(-0.5, 0, 0));
        assertEquals(40, s.sample(3.5, 0.4, -0.4));
    }

    @Test
    void tricubicNeverLeavesTheDataRangeNextToAStepEdge() {
        for (VoxelType type : VoxelType.values()) {
            int hi = type.maxValue() == 255 ? 200 : 4000;
            Volume v = volume(12, 6, 6, type, (x, y, z) -> x < 6 ? 10 : hi);
            Sampler cr = Sampler.of(Filter.TRICUBIC, v);
            Sampler bs = Sampler.of(Filter.BSPLINE, v);
            CubicKernels.Convolution raw = new CubicKernels.Convolution(v, CubicKernels.CATMULL_ROM);
            double rawMin = Double.MAX_VALUE;
            double rawMax = -Double.MAX_VALUE;
            for (int k = 0; k <= 1100; k++) {
                double x = k / 100.0;
                for (double y : new double[] {0, 2.3, 5}) {
                    double s = cr.sample(x, y, 2.5);
                    assertTrue(s >= 10 && s <= hi, "tricubic " + s + " at x " + x);
                    double b = bs.sample(x, y, 2.5);
                    assertTrue(b >= 10 && b <= hi, "bspline " + b + " at x " + x);
                    rawMin = Math.min(rawMin, raw.sample(x, y, 2.5));
                    rawMax = Math.max(rawMax, raw.sample(x, y, 2.5));
                }
            }
            // the unclamped Catmull-Rom really overshoots here (7.2% of the step each side), so the clamp matters
            assertEquals(10 - 0.072 * (hi - 10), rawMin, 0.005 * (hi - 10), type.key());
            assertEquals(hi + 0.072 * (hi - 10), rawMax, 0.005 * (hi - 10), type.key());
        }
    }

    @Test
    void axesWithOneVoxelAreConstantAlongThem() {
        Volume line = volume(4, 1, 1, VoxelType.UINT8, (x, y, z) -> 50 * x);
        Volume single = volume(1, 1, 1, VoxelType.UINT16, (x, y, z) -> 1234);
        for (Filter f : Filter.values()) {
            assertEquals(1234, Sampler.of(f, single).sample(0.7, -3, 2), 0, f.key());
            Sampler s = Sampler.of(f, line);
            assertEquals(s.sample(2, 0, 0), s.sample(2, 0.6, -0.3), 0, f.key());
        }
        assertEquals(75, Sampler.of(Filter.TRILINEAR, line).sample(1.5, 0.6, 0.4), EPS);
        assertEquals(150, Sampler.of(Filter.TRICUBIC, line).sample(3, 0, 0), EPS);
    }

    @Test
    void eightAndSixteenBitPathsAgree() {
        Random r = new Random(11);
        Volume v8 = randomVolume(6, 6, 6, VoxelType.UINT8, 12);
        IntUnaryOperator same = v8::value;
        Volume v16 = volume(6, 6, 6, VoxelType.UINT16, (x, y, z) -> same.applyAsInt(v8.index(x, y, z)));
        for (Filter f : Filter.values()) {
            Sampler a = Sampler.of(f, v8);
            Sampler b = Sampler.of(f, v16);
            for (int k = 0; k < 300; k++) {
                double x = -1 + 7 * r.nextDouble();
                double y = -1 + 7 * r.nextDouble();
                double z = -1 + 7 * r.nextDouble();
                assertEquals(a.sample(x, y, z), b.sample(x, y, z), 0, f.key());
            }
        }
    }
}
