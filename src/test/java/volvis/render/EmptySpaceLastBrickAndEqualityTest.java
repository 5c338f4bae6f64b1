package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;

import org.junit.jupiter.api.Test;
import volvis.volume.BrickMinMax;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * Two boundaries of empty-space skipping, each at its exact case. The brick walk's runs against a brute-force
 * count of the samples that stay at least FACE_MARGIN inside the brick's far faces, where the far face of the last
 * brick along an axis is the volume's own (documented: the run does not end there, the ray leaves the volume).
 * And a brick whose values reach a classification range [from, to] exactly at one end meets it (a closed range:
 * an isosurface sample equal to the iso value is a hit).
 */
class EmptySpaceLastBrickAndEqualityTest {
    /** 20 voxels an axis: bricks 0 .. 2 (cells 0 .. 7, 8 .. 15, 16 .. 19), the last one short. */
    private static final Volume V = bytes(20, 20, 20, (i, j, k) -> 7);

    /** Brute force: how many samples c + m·d, m = 0, 1, …, lie at least 1e-7 before the face (moving up), up to a cap. */
    private static int samplesBefore(double c, double d, double face) {
        int m = 0;
        while (m < 1000 && c + m * d < face - EmptySpace.FACE_MARGIN) {
            m++;
        }
        return m;
    }

    @Test
    void runsEndAtTheFarFaceOfInnerBricksAndNotAtTheLastOnes() {
        EmptySpace space = EmptySpace.bounds(V, Filter.NEAREST);
        assertEquals(3, space.bricks().bricksX());
        double[] starts = {0.5, 3.25, 7.5, 8.0, 12.75, 15.5};
        for (int axis = 0; axis < 3; axis++) {
            for (double s : starts) {
                for (double d : new double[] {1, 0.37, 2.5}) {
                    double[] p = {4.5, 4.5, 4.5};
                    double[] step = {0, 0, 0};
                    p[axis] = s;
                    step[axis] = d;
                    long span = space.span(p[0], p[1], p[2], step[0], step[1], step[2]);
                    int brick = ((int) s) >> BrickMinMax.SHIFT;
                    double face = (brick + 1) * BrickMinMax.SIDE;
                    assertEquals(Math.max(1, samplesBefore(s, d, face)), EmptySpace.run(span),
                            "axis " + axis + " from " + s + " by " + d);
                }
            }
            // from the last brick, moving up (alone, or with the other axes also in their last bricks): no face ahead
            for (double s : new double[] {16.0, 17.5, 19.0, 19.5}) {
                double[] p = {4.5, 4.5, 4.5};
                double[] step = {0, 0, 0};
                p[axis] = s;
                step[axis] = 0.5;
                long span = space.span(p[0], p[1], p[2], step[0], step[1], step[2]);
                assertEquals(Integer.MAX_VALUE, EmptySpace.run(span), "axis " + axis + " from " + s + " in the last brick");
                long all = space.span(s, s, s, 0.5, 0.25, 0.125);
                assertEquals(Integer.MAX_VALUE, EmptySpace.run(all), "every axis in its last brick from " + s);
            }
        }
        // from the first brick, moving down: its near face is the volume's own face 0, no face ahead either
        for (int axis = 0; axis < 3; axis++) {
            for (double s : new double[] {0.0, 1e-8, 0.5, 7.5}) {
                double[] p = {12.5, 12.5, 12.5};
                double[] step = {0, 0, 0};
                p[axis] = s;
                step[axis] = -0.5;
                long span = space.span(p[0], p[1], p[2], step[0], step[1], step[2]);
                assertEquals(Integer.MAX_VALUE, EmptySpace.run(span), "axis " + axis + " from " + s + " down in the first brick");
            }
            double[] p = {12.5, 12.5, 12.5};
            double[] step = {0, 0, 0};
            p[axis] = 12.5;
            step[axis] = -1;
            // down from 12.5 in brick 1: the samples above 8 + 1e-7 (12.5 .. 8.5), then the face
            assertEquals(5, EmptySpace.run(space.span(p[0], p[1], p[2], step[0], step[1], step[2])), "axis " + axis + " down in brick 1");
        }
        // a MIP region reaches one brick further: from brick 1, the region's far face is the last brick's, the volume's
        long region = space.regionFrom(0, 5000, 9.5, 4.5, 4.5, 1, 0, 0, EmptySpace.reciprocal(1), EmptySpace.reciprocal(0),
                EmptySpace.reciprocal(0));
        assertEquals(5000, EmptySpace.end(region), "cut at the limit only");
        long inner = space.regionFrom(0, 5000, 0.5, 4.5, 4.5, 1, 0, 0, EmptySpace.reciprocal(1), EmptySpace.reciprocal(0),
                EmptySpace.reciprocal(0));
        assertEquals(samplesBefore(0.5, 1, 16), EmptySpace.end(inner), "bricks 0 and 1: up to 16");
    }

    @Test
    void aBrickMeetsEveryRangeThatASampleInItFalls() {
        // every filter, brute force: the smallest and the largest value sampled at every voxel and on a fine lattice of
        // the one brick; the ranges that end exactly there contain a sample, so the brick must be visible for them
        Volume v = bytes(8, 8, 8, (i, j, k) -> (i + j + k) % 2 == 0 ? 40 : 90);
        for (Filter f : Filter.values()) {
            volvis.volume.Sampler sampler = volvis.volume.Sampler.of(f, v);
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (double z = 0; z <= 7; z += 0.25) {
                for (double y = 0; y <= 7; y += 0.25) {
                    for (double x = 0; x <= 7; x += 0.25) {
                        double s = sampler.sample(x, y, z);
                        lo = Math.min(lo, s);
                        hi = Math.max(hi, s);
                    }
                }
            }
            EmptySpace space = EmptySpace.bounds(v, f);
            assertTrue(space.visibleWhereRangeMeets(0, lo).visible(0), f + ": [0, " + lo + "] holds a sample");
            assertTrue(space.visibleWhereRangeMeets(hi, 255).visible(0), f + ": [" + hi + ", 255] holds a sample");
            assertTrue(space.visibleWhereRangeMeets(lo, lo).visible(0), f + ": [" + lo + ", " + lo + "]");
        }
    }

    @Test
    void aBrickWhoseValuesReachTheRangeExactlyAtOneEndMeetsIt() {
        // 8³ voxels, one brick; values 40 and 90 only: the brick's bounds (nearest and trilinear: exactly the voxels' range)
        Volume v = bytes(8, 8, 8, (i, j, k) -> (i + j + k) % 2 == 0 ? 40 : 90);
        for (Filter f : new Filter[] {Filter.NEAREST, Filter.TRILINEAR}) {
            EmptySpace space = EmptySpace.bounds(v, f);
            assertEquals(1, space.bricks().count());
            assertEquals(90, space.upper(0), 0);
            assertTrue(space.visibleWhereRangeMeets(90, 255).visible(0), f + ": the maximum 90 is in [90, 255]");
            assertTrue(space.visibleWhereRangeMeets(0, 40).visible(0), f + ": the minimum 40 is in [0, 40]");
            assertTrue(space.visibleWhereRangeMeets(90, 90).visible(0), f + ": [90, 90]");
            assertTrue(space.visibleWhereRangeMeets(40, 40).visible(0), f + ": [40, 40]");
            assertFalse(space.visibleWhereRangeMeets(Math.nextUp(90.0), 255).visible(0), f + ": above the maximum");
            assertFalse(space.visibleWhereRangeMeets(0, Math.nextDown(40.0)).visible(0), f + ": below the minimum");
            assertTrue(space.visibleWhereRangeMeets(50, 60).visible(0), f + ": inside the range");
        }
    }
}
