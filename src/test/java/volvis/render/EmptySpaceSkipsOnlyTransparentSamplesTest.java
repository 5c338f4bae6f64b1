package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.point;
import static volvis.render.RaycastRendererFixtures.shorts;
import static volvis.render.RaycastRendererFixtures.tf;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.scene.ControlPoint;
import volvis.scene.TransferFunction;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * Empty-space decisions never skip visible material, by brute force: rays walk the bricks as the composite loops do
 * ({@link EmptySpace#runFrom}, skipping a run whose brick is invisible), and every skipped sample is sampled here with
 * the plain sampler and looked up in the transfer function itself (piecewise linear, SCENE.md): its opacity is 0.
 * For a tabulated table and for one the function forces to exact evaluation (the no-table path), with every filter.
 * And the exact path's range answer: a range called transparent holds no value, at its ends, at every control point
 * inside and densely between, with a non-zero opacity.
 */
class EmptySpaceSkipsOnlyTransparentSamplesTest {
    /** 16-bit, 30 × 26 × 22: bricks of air (1000), a few of tissue (1000 .. 3000) and bright specks (up to 60000). */
    private static Volume volume() {
        Random random = new Random(31);
        return shorts(30, 26, 22, (i, j, k) -> {
            if (i >= 17 && i <= 22 && j >= 9 && j <= 14 && k >= 10) {
                return 1000 + random.nextInt(2000);
            }
            if (i < 5 && j > 20 && k < 4) {
                return random.nextInt(60000);
            }
            return 1000;
        });
    }

    /** Opacity (uncorrected) of f at x: linear between points, constant beyond them. */
    private static double opacity(TransferFunction f, double x) {
        return TransferTableBoundTest.channel(f.points(), x, 3);
    }

    private static int checkSkippedSamples(Volume v, TransferFunction f, double p, boolean tabulated) {
        TransferTable table = TransferTable.build(f, v.min(), v.max(), p);
        assertEquals(tabulated, table.tabulated(), "the path under test");
        Random random = new Random(7);
        int skipped = 0;
        for (Filter filter : Filter.values()) {
            EmptySpace space = EmptySpace.bounds(v, filter).visibleWhereOpaque(table);
            assertTrue(space.invisibleCount() > 0 && space.invisibleCount() < space.bricks().count(), filter.toString());
            Sampler sampler = Sampler.of(filter, v);
            for (int ray = 0; ray < 100; ray++) {
                double x0 = random.nextDouble() * 29;
                double y0 = random.nextDouble() * 25;
                double z0 = random.nextDouble() * 21;
                double[] d = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
                if (ray % 5 == 0) {
                    d[ray / 5 % 3] = 0; // still axes
                }
                double len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (0.2 + random.nextDouble());
                double dx = d[0] / len;
                double dy = d[1] / len;
                double dz = d[2] / len;
                // the samples inside the volume's box
                int count = 0;
                while (count < 200 && inside(x0 + count * dx, 29) && inside(y0 + count * dy, 25) && inside(z0 + count * dz, 21)) {
                    count++;
                }
                double rx = EmptySpace.reciprocal(dx);
                double ry = EmptySpace.reciprocal(dy);
                double rz = EmptySpace.reciprocal(dz);
                int k = 0;
                while (k < count) {
                    long run = space.runFrom(k, count, x0, y0, z0, dx, dy, dz, rx, ry, rz);
                    int end = EmptySpace.end(run);
                    assertTrue(end > k && end <= count, "progress");
                    if (!space.visible(EmptySpace.brick(run))) {
                        for (int m = k; m < end; m++) {
                            double s = sampler.sample(x0 + m * dx, y0 + m * dy, z0 + m * dz);
                            assertEquals(0, opacity(f, s), 0, filter + " skipped sample " + m + " of ray " + ray + ": value " + s);
                            skipped++;
                        }
                    }
                    k = end;
                }
            }
        }
        return skipped;
    }

    private static boolean inside(double c, int max) {
        return c >= 0 && c <= max;
    }

    @Test
    void aTabulatedTableSkipsOnlySamplesOfOpacityZero() {
        // visible from 1002 on (above the air value 1000 and the cubic filters' rounding margin around it): the air
        // bricks are invisible, tissue and specks are not; p = 1 and whole-number points: a table of spacing 1
        TransferFunction f = tf(point(0, 0, 0, 0, 0), point(1002, 0, 0, 0, 0), point(1003, 1, 0.5, 0.2, 0.3),
                point(65535, 1, 1, 1, 0.9));
        assertTrue(checkSkippedSamples(volume(), f, 1, true) > 1000, "the test skips something");
    }

    @Test
    void exactEvaluationSkipsOnlySamplesOfOpacityZero() {
        // a jump to opacity 1 within half a unit, with p = 1/2 (infinite slope of α' at α = 1): no table over 16 bits
        TransferFunction f = tf(point(1002, 0, 0, 0, 0), point(1002.5, 1, 1, 1, 1), point(1500, 1, 1, 1, 1),
                point(1500.25, 1, 1, 1, 0), point(40000, 1, 1, 1, 0), point(40000.5, 0.5, 0.5, 0.5, 0.2));
        assertTrue(checkSkippedSamples(volume(), f, 0.5, false) > 1000, "the test skips something");
    }

    @Test
    void theExactPathCallsARangeTransparentOnlyWhenNoValueInItIsVisible() {
        TransferFunction f = tf(point(1002, 0, 0, 0, 0), point(1002.5, 1, 1, 1, 1), point(1500, 1, 1, 1, 1),
                point(1500.25, 1, 1, 1, 0), point(40000, 1, 1, 1, 0), point(40000.5, 0.5, 0.5, 0.5, 0.2));
        TransferTable table = TransferTable.build(f, 0, 65535, 0.5);
        assertFalse(table.tabulated());
        Random random = new Random(3);
        int transparent = 0;
        for (int n = 0; n < 3000; n++) {
            double from = n % 3 == 0 ? f.points().get(random.nextInt(f.points().size())).value() : random.nextDouble() * 42000;
            double to = from + (n % 4 == 0 ? random.nextDouble() * 2 : random.nextDouble() * 3000);
            boolean visible = opacity(f, from) > 0 || opacity(f, to) > 0;
            for (ControlPoint cp : f.points()) {
                visible |= cp.value() >= from && cp.value() <= to && opacity(f, cp.value()) > 0;
            }
            for (int j = 0; j <= 200; j++) {
                visible |= opacity(f, from + (to - from) * j / 200) > 0;
            }
            assertEquals(!visible, table.transparent(from, to), from + " .. " + to);
            transparent += visible ? 0 : 1;
        }
        assertTrue(transparent > 300 && transparent < 2700, transparent + " transparent ranges");
        // the ends themselves: a range ending exactly where the opacity starts to rise is transparent
        assertTrue(table.transparent(1500.25, 40000));
        assertTrue(table.transparent(0, 1002));
        assertFalse(table.transparent(0, Math.nextUp(1002.0)));
        assertFalse(table.transparent(Math.nextDown(1500.25), 40000));
    }
}
