package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static volvis.render.RaycastRendererFixtures.bytes;
import static volvis.render.RaycastRendererFixtures.shorts;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.Filter;
import volvis.volume.Sampler;
import volvis.volume.Volume;

/**
 * The cursor's MIP over a run of samples against the brute-force maximum of the volume's own sampler (clamp to
 * edge): runs that start or end outside the volume on any face, runs in the middle of a ray (from > 0), a running
 * maximum handed in, with and without the cell bound tables, 8- and 16-bit voxels.
 */
class VoxelCursorMaximumTest {
    private static double bruteForce(Sampler s, double x0, double y0, double z0, double dx, double dy, double dz, int from,
                                     int to, double max) {
        for (int k = from; k < to; k++) {
            max = Math.max(max, s.sample(x0 + k * dx, y0 + k * dy, z0 + k * dz));
        }
        return max;
    }

    @Test
    void aRunWithOneEndOutsideClampsItsSamplesAlongEachAxis() {
        // f = 10 + 5·((i − 4)² + (j − 4)² + (k − 4)²): the faces are maxima along each axis, so a sample beyond a face
        // left unclamped would extrapolate above the face's value
        Volume v = bytes(9, 9, 9, (i, j, k) -> 10 + 5 * ((i - 4) * (i - 4) + (j - 4) * (j - 4) + (k - 4) * (k - 4)));
        Sampler truth = Sampler.of(Filter.TRILINEAR, v);
        VoxelSampler frameSampler = new VoxelSampler(Filter.TRILINEAR, v);
        VoxelCursor[] cursors = {frameSampler.cursor(), frameSampler.cursor().boundedBy(v.cellRanges())};
        // {start along the axis, step, from, to}: entering at the near face (the first sample 0.1 outside), leaving
        // by a far face in one long step, leaving by the far face half-way along
        double[][] runs = {{-0.5, 0.4, 1, 10}, {5, 4, 0, 2}, {5, 0.5, 0, 9}, {8.5, -0.4, 1, 10}, {3, -4, 0, 2}, {3, -0.5, 0, 9}};
        for (int axis = 0; axis < 3; axis++) {
            for (double[] r : runs) {
                double[] o = {4, 4, 4};
                double[] d = {0, 0, 0};
                o[axis] = r[0];
                d[axis] = r[1];
                int from = (int) r[2];
                int to = (int) r[3];
                double want = bruteForce(truth, o[0], o[1], o[2], d[0], d[1], d[2], from, to, Double.NEGATIVE_INFINITY);
                assertEquals(90, want, 0, "the clamped samples reach the face's value");
                for (VoxelCursor c : cursors) {
                    assertEquals(want, c.maximum(o[0], o[1], o[2], d[0], d[1], d[2], from, to, Double.NEGATIVE_INFINITY), 0,
                            "axis " + axis + " run " + java.util.Arrays.toString(r));
                }
            }
        }
    }

    @Test
    void runsCrossingTheVolumesFacesGiveTheClampedSamplesMaximum() {
        Random random = new Random(10);
        Volume narrow = bytes(14, 11, 9, (i, j, k) -> random.nextInt(10) == 0 ? random.nextInt(256) : random.nextInt(40));
        Volume wide = shorts(14, 11, 9, (i, j, k) -> random.nextInt(10) == 0 ? random.nextInt(65536) : random.nextInt(900));
        for (Volume v : new Volume[] {narrow, wide}) {
            Sampler truth = Sampler.of(Filter.TRILINEAR, v);
            VoxelSampler frameSampler = new VoxelSampler(Filter.TRILINEAR, v);
            VoxelCursor plain = frameSampler.cursor();
            VoxelCursor bounded = v.rawBytes() != null ? frameSampler.cursor().boundedBy(v.cellRanges())
                    : frameSampler.cursor().boundedBy(v.cellMaxima());
            VoxelCursor nearest = new VoxelSampler(Filter.NEAREST, v).cursor();
            Sampler nearestTruth = Sampler.of(Filter.NEAREST, v);
            double[] extent = {13, 10, 8};
            for (int trial = 0; trial < 600; trial++) {
                // through a random inside point, from up to 3 voxels outside one face to up to 3 outside another
                double[] p = {random.nextDouble() * 13, random.nextDouble() * 10, random.nextDouble() * 8};
                double[] d = {random.nextDouble() - 0.5, random.nextDouble() - 0.5, random.nextDouble() - 0.5};
                if (trial % 5 == 0) {
                    d[trial / 5 % 3] = 0; // a still axis
                }
                int count = 40;
                double x0 = p[0] - d[0] * count / 2;
                double y0 = p[1] - d[1] * count / 2;
                double z0 = p[2] - d[2] * count / 2;
                int from = random.nextInt(count / 2);
                int to = from + 1 + random.nextInt(count - from);
                double start = trial % 3 == 0 ? Double.NEGATIVE_INFINITY : random.nextDouble() * v.max();
                String what = v + " trial " + trial + " from " + x0 + "," + y0 + "," + z0 + " (" + extent[0] + ")";
                double want = bruteForce(truth, x0, y0, z0, d[0], d[1], d[2], from, to, start);
                assertEquals(want, plain.maximum(x0, y0, z0, d[0], d[1], d[2], from, to, start), 0, what);
                assertEquals(want, bounded.maximum(x0, y0, z0, d[0], d[1], d[2], from, to, start), 0, what + " bounded");
                assertEquals(bruteForce(nearestTruth, x0, y0, z0, d[0], d[1], d[2], from, to, start),
                        nearest.maximum(x0, y0, z0, d[0], d[1], d[2], from, to, start), 0, what + " nearest");
            }
        }
    }
}
