package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.EnumMap;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Reconstruction error of every filter against the analytic Marschner–Lobb signal, at random points
 * of the interior [-0.9, 0.9]³ (away from the clamped border), in signal units (the signal's range
 * is [0, 1]). The figures are printed for the documentation.
 */
class SamplerAccuracyTest {
    private static final int POINTS = 20000;

    record Error(double rms, double max) {
    }

    /** RMS and max |sample - ρ| over the same random points for one filter. */
    static Error measure(Volume v, Filter filter, long seed) {
        int n = v.dimX();
        double top = v.type().maxValue();
        Sampler s = Sampler.of(filter, v);
        Random r = new Random(seed);
        double sum = 0;
        double max = 0;
        for (int k = 0; k < POINTS; k++) {
            double x = -0.9 + 1.8 * r.nextDouble();
            double y = -0.9 + 1.8 * r.nextDouble();
            double z = -0.9 + 1.8 * r.nextDouble();
            double truth = MarschnerLobb.STANDARD.value(x, y, z);
            double got = s.sample(MarschnerLobb.toVoxel(x, n), MarschnerLobb.toVoxel(y, n), MarschnerLobb.toVoxel(z, n)) / top;
            double e = Math.abs(got - truth);
            sum += e * e;
            max = Math.max(max, e);
        }
        return new Error(Math.sqrt(sum / POINTS), max);
    }

    static Map<Filter, Error> measureAll(int n, VoxelType type) {
        Volume v = Phantoms.marschnerLobb(new int[] {n, n, n}, type);
        Map<Filter, Error> errors = new EnumMap<>(Filter.class);
        for (Filter f : Filter.values()) {
            Error e = measure(v, f, 42);
            errors.put(f, e);
            System.out.printf("Marschner-Lobb %d^3 %s %-9s RMS %.5f  max %.5f%n", n, type.key(), f.key(), e.rms(), e.max());
        }
        return errors;
    }

    @Test
    void errorsAreOrderedAsTheoryPredictsOnTheClassicGrid() {
        for (VoxelType type : VoxelType.values()) {
            Map<Filter, Error> e = measureAll(41, type);
            double nearest = e.get(Filter.NEAREST).rms();
            double trilinear = e.get(Filter.TRILINEAR).rms();
            double tricubic = e.get(Filter.TRICUBIC).rms();
            double bspline = e.get(Filter.BSPLINE).rms();
            assertTrue(nearest > trilinear, "nearest " + nearest + " should be worse than trilinear " + trilinear);
            assertTrue(tricubic < trilinear, "tricubic " + tricubic + " should beat trilinear " + trilinear);
            assertTrue(bspline > tricubic, "B-spline smoothing " + bspline + " should exceed tricubic " + tricubic);
            assertTrue(e.get(Filter.NEAREST).max() > e.get(Filter.TRILINEAR).max(), "max error nearest vs trilinear");
        }
    }

    @Test
    void errorsFallOnFinerGridsAtTheRatesTheFiltersPromise() {
        // 16-bit storage, so 8-bit quantisation (RMS 0.0011) does not mask the filters' own error
        Map<Filter, Error> coarse = measureAll(41, VoxelType.UINT16);
        Map<Filter, Error> fine = measureAll(81, VoxelType.UINT16);
        Map<Filter, Error> finer = measureAll(161, VoxelType.UINT16);
        for (Filter f : Filter.values()) {
            double ratio1 = coarse.get(f).rms() / fine.get(f).rms();
            double ratio2 = fine.get(f).rms() / finer.get(f).rms();
            System.out.printf("Marschner-Lobb RMS ratio %-9s 41->81 %.2f  81->161 %.2f%n", f.key(), ratio1, ratio2);
            assertTrue(ratio1 > 1.5 && ratio2 > 1.5, f.key() + " error must fall when h halves: " + ratio1 + ", " + ratio2);
        }
        // second-order filters: error ∝ h², so 4x per halving once the signal is resolved (tolerance ±1)
        double linear = fine.get(Filter.TRILINEAR).rms() / finer.get(Filter.TRILINEAR).rms();
        assertEquals(4, linear, 1, "trilinear convergence ratio 81->161");
        double linearCoarse = coarse.get(Filter.TRILINEAR).rms() / fine.get(Filter.TRILINEAR).rms();
        assertEquals(4, linearCoarse, 1, "trilinear convergence ratio 41->81 (41³ is barely resolved)");
        double smoothing = fine.get(Filter.BSPLINE).rms() / finer.get(Filter.BSPLINE).rms();
        assertEquals(4, smoothing, 1, "B-spline (no prefilter) convergence ratio 81->161");
        // nearest is first order: 2x per halving
        double nearest = fine.get(Filter.NEAREST).rms() / finer.get(Filter.NEAREST).rms();
        assertEquals(2, nearest, 0.5, "nearest convergence ratio 81->161");
        // Catmull-Rom is third order: well above the second-order filters' ratio
        double cubic = fine.get(Filter.TRICUBIC).rms() / finer.get(Filter.TRICUBIC).rms();
        assertTrue(cubic > 6, "tricubic convergence ratio 81->161 " + cubic);
    }
}
