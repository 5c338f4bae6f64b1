package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.shorts;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * {@link VoxelCursor#boundedBy}: the cached trilinear cursor's MIP trusts the table of cell bounds it is given and
 * does not read a cell whose bound is at most the running maximum, equality included (such a cell cannot raise
 * it). Seen by handing it the bounds of another volume of the same grid, all 0: with a running maximum of 0 every
 * cell is passed over and 0 comes back, however high the voxels are; with −1 the first sample's bound exceeds it,
 * so its cell is read, and from then on the maximum (that sample's value, ≥ 1) is above every bound: the first
 * sample's value comes back. With the volume's own table, the brute-force maximum. The pass-through cursor of
 * another filter has no cached path and ignores the table.
 */
class VoxelCursorBoundTableTest {
    private static double bruteForce(Sampler s, double x0, double y0, double z0, double dx, double dy, double dz, int count) {
        double max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < count; k++) {
            max = Math.max(max, s.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz));
        }
        return max;
    }

    @Test
    void aCellWhoseBoundEqualsTheRunningMaximumIsNotRead() {
        Random random = new Random(31);
        Volume narrow = bytes(12, 10, 9, (i, j, k) -> 1 + random.nextInt(255));
        Volume wide = shorts(12, 10, 9, (i, j, k) -> 1 + random.nextInt(65535));
        Volume zeroBytes = bytes(12, 10, 9, (i, j, k) -> 0);
        Volume zeroShorts = shorts(12, 10, 9, (i, j, k) -> 0);
        for (Volume v : new Volume[] {narrow, wide}) {
            for (boolean ranges : new boolean[] {false, true}) {
                if (ranges && v == wide) {
                    continue; // cell ranges are for 8-bit volumes
                }
                VoxelCursor cursor = new VoxelSampler(Filter.TRILINEAR, v).cursor();
                VoxelCursor bounded = ranges ? cursor.boundedBy(zeroBytes.cellRanges())
                        : cursor.boundedBy(zeroShorts.cellMaxima());
                VoxelCursor own = ranges ? new VoxelSampler(Filter.TRILINEAR, v).cursor().boundedBy(v.cellRanges())
                        : new VoxelSampler(Filter.TRILINEAR, v).cursor().boundedBy(v.cellMaxima());
                VoxelCursor nearest = new VoxelSampler(Filter.NEAREST, v).cursor().boundedBy(zeroShorts.cellMaxima());
                Sampler trilinear = Sampler.of(Filter.TRILINEAR, v);
                Sampler nearestTruth = Sampler.of(Filter.NEAREST, v);
                for (int trial = 0; trial < 40; trial++) {
                    double x0 = random.nextDouble() * 11;
                    double y0 = random.nextDouble() * 9;
                    double z0 = 0.25;
                    double dx = (random.nextDouble() - 0.5) * 0.2;
                    double dy = (random.nextDouble() - 0.5) * 0.2;
                    double dz = 0.35;
                    int count = 20;
                    String what = v + " ranges " + ranges + " trial " + trial;
                    // voxels ≥ 1 everywhere: every sample is ≥ 1, yet no cell's bound (0) exceeds a maximum of 0
                    assertEquals(0, bounded.maximum(x0, y0, z0, dx, dy, dz, 0, count, 0), 0, what);
                    double first = trilinear.sample(x0, y0, z0);
                    assertTrue(first >= 1, what);
                    assertEquals(first, bounded.maximum(x0, y0, z0, dx, dy, dz, 0, count, -1), 0, what);
                    assertEquals(bruteForce(trilinear, x0, y0, z0, dx, dy, dz, count),
                            own.maximum(x0, y0, z0, dx, dy, dz, 0, count, 0), 0, what + " own table");
                    assertEquals(bruteForce(nearestTruth, x0, y0, z0, dx, dy, dz, count),
                            nearest.maximum(x0, y0, z0, dx, dy, dz, 0, count, 0), 0, what + " nearest");
                }
            }
        }
    }
}
