package volvis.render;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import volvis.volume.BrickedVoxels;
import volvis.volume.GradientField;
import volvis.volume.GradientVolume;

/**
 * {@code composite} in its most common form, in one loop: front to back, the trilinear filter over 8- or
 * 16-bit voxels, a tabulated transfer table, unshaded or shaded with trilinear gradients. It does what
 * {@link CompositeRay} does through {@link VoxelCursor}, {@link TransferTable#lookup} and
 * {@link Frame#shade}, with the same operations in the same order (so every pixel is bit-identical;
 * {@code TrilinearCompositeRayTest} compares the two), and less around them:
 * <ul>
 *   <li>the eight corners are read at every sample as integers (8-bit voxels two at a time), not kept per
 *       cell: the cell-change test that keeping them needs mispredicts about every other sample at step 0.5,
 *       which measured slower than the reads (the cell is kept for shaded samples outside dense bricks, where
 *       one cell test also serves the corner gradients, and for a voxel layout other than x-fastest);</li>
 *   <li>outside dense bricks a sample whose cell's corner range the table maps to α' = 0 throughout is
 *       skipped before anything becomes floating point (two lookups by voxel value,
 *       {@link TransferTable.VoxelRanges}); in a dense brick (most of its voxels in values the table shows,
 *       {@link EmptySpace#dense}) that test would rarely skip anything and is left out: a transparent sample
 *       there is composited with weight 0, which adds exactly nothing;</li>
 *   <li>with shading, a cell's eight corner gradients are fetched once ({@link GradientField#cellCorners})
 *       and only when a visible sample needs them, and share the sample's cell and fractions;</li>
 *   <li>clamping is decided per brick run, and the table lookup and compositing work on locals.</li>
 * </ul>
 * Mutable per-ray state: one instance per worker thread.
 */
final class TrilinearCompositeRay implements RayFunction {
    /** Two adjacent 8-bit voxels, x and x + 1, in one read. */
    private static final VarHandle PAIR = MethodHandles.byteArrayViewVarHandle(short[].class, ByteOrder.LITTLE_ENDIAN);

    private final byte[] bytes;
    private final short[] shorts;
    private final int[] xOffset;
    private final int[] yOffset;
    private final int[] zOffset;
    /** Whether the voxels are in the volume's x-fastest layout (the dense path addresses them directly). */
    private final boolean linear;
    private final int strideY;
    private final int strideZ;
    private final int maxX;
    private final int maxY;
    private final int maxZ;
    private final int lastX;
    private final int lastY;
    private final int lastZ;

    private final double[] nodes;
    private final double tableOrigin;
    private final double invDelta;
    private final int intervals;
    private final TransferTable.VoxelRanges ranges;

    private final double bgR;
    private final double bgG;
    private final double bgB;
    private final double earlyTermination;
    private final EmptySpace space;

    private final boolean shading;
    private final Shader shader;
    private final GradientField gradients;
    /** The stored gradients' interleaved components (dense bricks read them directly), or null. */
    private final float[] storedGradients;
    private final double wx;
    private final double wy;
    private final double wz;
    private final double[] gradientCorners = new double[24];
    private final double[] shaded = new double[3];

    // the current cell: lower corner, transparency, corner values and x differences (edge y z: 00, 10, 01, 11)
    private int cellX = -1;
    private int cellY = -1;
    private int cellZ = -1;
    private boolean cellTransparent;
    // the cell whose corner gradients are in gradientCorners
    private int gradientX = -1;
    private int gradientY = -1;
    private int gradientZ = -1;
    private double v00;
    private double d00;
    private double v10;
    private double d10;
    private double v01;
    private double d01;
    private double v11;
    private double d11;

    /** Whether {@code frame} is one this loop renders (else {@link CompositeRay} does). */
    static boolean applies(Frame frame) {
        return frame.scene.mode() == Mode.COMPOSITE
                && frame.options.compositingOrder() == CompositingOrder.FRONT_TO_BACK
                && frame.sampler.trilinearVoxels() != null
                && frame.transferTable != null && frame.transferTable.tabulated()
                && (!frame.shader.enabled() || (frame.gradients != null && !frame.nearestGradients))
                && !Boolean.getBoolean("volvis.genericComposite"); // for before/after measurements
    }

    TrilinearCompositeRay(Frame frame) {
        BrickedVoxels voxels = frame.sampler.trilinearVoxels();
        this.bytes = voxels.bytes();
        this.shorts = voxels.shorts();
        this.xOffset = voxels.xOffsets();
        this.yOffset = voxels.yOffsets();
        this.zOffset = voxels.zOffsets();
        this.linear = voxels.isLinear() && frame.volume.dimX() > 1 && frame.volume.dimY() > 1 && frame.volume.dimZ() > 1;
        this.strideY = frame.volume.dimX();
        this.strideZ = frame.volume.dimX() * frame.volume.dimY();
        this.maxX = frame.volume.dimX() - 1;
        this.maxY = frame.volume.dimY() - 1;
        this.maxZ = frame.volume.dimZ() - 1;
        this.lastX = Math.max(maxX - 1, 0);
        this.lastY = Math.max(maxY - 1, 0);
        this.lastZ = Math.max(maxZ - 1, 0);
        TransferTable table = frame.transferTable;
        this.nodes = table.interpolationNodes();
        this.tableOrigin = table.origin();
        this.invDelta = table.invDelta();
        this.intervals = table.intervals();
        this.ranges = table.voxelRanges(frame.volume.min(), frame.volume.max());
        this.bgR = frame.backgroundR;
        this.bgG = frame.backgroundG;
        this.bgB = frame.backgroundB;
        this.earlyTermination = frame.options.earlyTermination();
        this.space = frame.emptySpace;
        this.shading = frame.shader.enabled();
        this.shader = frame.shader;
        this.gradients = frame.gradients;
        this.storedGradients = frame.gradients instanceof GradientVolume v && linear ? v.rawComponents() : null;
        this.wx = frame.wx;
        this.wy = frame.wy;
        this.wz = frame.wz;
    }

    @Override
    public void trace(double x0, double y0, double z0, double dx, double dy, double dz, int count, double[] rgb) {
        double r = 0;
        double g = 0;
        double b = 0;
        double opacity = 0;
        double rx = EmptySpace.reciprocal(dx); // for the brick runs, once per ray
        double ry = EmptySpace.reciprocal(dy);
        double rz = EmptySpace.reciprocal(dz);
        int k = 0;
        while (k < count) {
            int end = count;
            boolean dense = false;
            if (space != null) {
                // the run of samples in the current brick: skipped whole where its opacity is 0 throughout
                long span = space.span(x0 + k * dx, y0 + k * dy, z0 + k * dz, dx, dy, dz, rx, ry, rz);
                end = (int) Math.min(count, (long) k + EmptySpace.run(span));
                int brick = EmptySpace.brick(span);
                if (!space.visible(brick)) {
                    k = end;
                    continue;
                }
                dense = space.dense(brick);
            }
            // x0 + k·dx is monotone in k (rounding included), so a run whose first and last samples lie in
            // the volume needs no clamping at all: the test is per run, not per sample
            boolean clamp = !(inside(x0 + k * dx, y0 + k * dy, z0 + k * dz)
                    && inside(x0 + (end - 1) * dx, y0 + (end - 1) * dy, z0 + (end - 1) * dz));
            for (; k < end; k++) {
                double x = x0 + k * dx;
                double y = y0 + k * dy;
                double z = z0 + k * dz;
                if (clamp) {
                    x = x < 0 ? 0 : (x > maxX ? maxX : x);
                    y = y < 0 ? 0 : (y > maxY ? maxY : y);
                    z = z < 0 ? 0 : (z > maxZ ? maxZ : z);
                }
                // on the far face: fraction 1 of the last cell, as the samplers do
                int ix = Math.min((int) x, lastX);
                int iy = Math.min((int) y, lastY);
                int iz = Math.min((int) z, lastZ);
                double fx;
                double c00;
                double c10;
                double c01;
                double c11;
                if (linear && (dense || !shading)) {
                    // the corners read at every sample: cheaper than keeping the cell, whose change test
                    // mispredicts about every other sample at step 0.5 (shaded samples in mixed bricks keep
                    // the cell: there one test serves the voxels and the corner gradients)
                    int i00 = ix + strideY * iy + strideZ * iz;
                    int i10 = i00 + strideY;
                    int i01 = i00 + strideZ;
                    int i11 = i10 + strideZ;
                    int a00;
                    int b00;
                    int a10;
                    int b10;
                    int a01;
                    int b01;
                    int a11;
                    int b11;
                    if (bytes != null) {
                        // x and x + 1 in one little-endian 16-bit read
                        int p00 = (short) PAIR.get(bytes, i00);
                        int p10 = (short) PAIR.get(bytes, i10);
                        int p01 = (short) PAIR.get(bytes, i01);
                        int p11 = (short) PAIR.get(bytes, i11);
                        a00 = p00 & 0xFF;
                        b00 = (p00 >> 8) & 0xFF;
                        a10 = p10 & 0xFF;
                        b10 = (p10 >> 8) & 0xFF;
                        a01 = p01 & 0xFF;
                        b01 = (p01 >> 8) & 0xFF;
                        a11 = p11 & 0xFF;
                        b11 = (p11 >> 8) & 0xFF;
                    } else {
                        a00 = shorts[i00] & 0xFFFF;
                        b00 = shorts[i00 + 1] & 0xFFFF;
                        a10 = shorts[i10] & 0xFFFF;
                        b10 = shorts[i10 + 1] & 0xFFFF;
                        a01 = shorts[i01] & 0xFFFF;
                        b01 = shorts[i01 + 1] & 0xFFFF;
                        a11 = shorts[i11] & 0xFFFF;
                        b11 = shorts[i11 + 1] & 0xFFFF;
                    }
                    if (!dense) {
                        // many cells may be transparent: skip one whose corner range the table maps to 0
                        int lo = Math.min(Math.min(Math.min(a00, b00), Math.min(a10, b10)),
                                Math.min(Math.min(a01, b01), Math.min(a11, b11)));
                        int hi = Math.max(Math.max(Math.max(a00, b00), Math.max(a10, b10)),
                                Math.max(Math.max(a01, b01), Math.max(a11, b11)));
                        if (ranges.transparent(lo, hi)) {
                            continue;
                        }
                    }
                    fx = x - ix;
                    c00 = lerp(a00, b00, fx);
                    c10 = lerp(a10, b10, fx);
                    c01 = lerp(a01, b01, fx);
                    c11 = lerp(a11, b11, fx);
                } else {
                    // keep the current cell, and skip it when it is transparent
                    if (((ix ^ cellX) | (iy ^ cellY) | (iz ^ cellZ)) != 0) { // one branch, not three
                        load(ix, iy, iz);
                    }
                    if (cellTransparent) {
                        continue;
                    }
                    fx = x - ix;
                    c00 = v00 + d00 * fx;
                    c10 = v10 + d10 * fx;
                    c01 = v01 + d01 * fx;
                    c11 = v11 + d11 * fx;
                }
                double fy = y - iy;
                double fz = z - iz;
                double c0 = c00 + (c10 - c00) * fy;
                double c1 = c01 + (c11 - c01) * fy;
                double value = c0 + (c1 - c0) * fz;

                double t = (value - tableOrigin) * invDelta;
                t = t > 0 ? (t < intervals ? t : intervals) : 0;
                int i = (int) t;
                if (i == intervals) {
                    i--;
                }
                double f = t - i;
                int o = 8 * i;
                double[] n = nodes;
                double red = n[o] + f * n[o + 1];
                double green = n[o + 2] + f * n[o + 3];
                double blue = n[o + 4] + f * n[o + 5];
                double alpha = n[o + 6] + f * n[o + 7];
                if (shading) {
                    if (!(alpha > 0)) {
                        continue;
                    }
                    double[] c = shaded;
                    c[0] = red;
                    c[1] = green;
                    c[2] = blue;
                    // stored gradients are read like the voxels in a dense brick; per-sample ones keep the cell
                    shade(ix, iy, iz, fx, fy, fz, c, dense && storedGradients != null);
                    red = c[0];
                    green = c[1];
                    blue = c[2];
                }
                // unshaded, α' = 0 adds exactly nothing (weight 0, colours finite): no branch on it
                double weight = (1 - opacity) * alpha;
                r += weight * red;
                g += weight * green;
                b += weight * blue;
                opacity += weight;
                if (opacity >= earlyTermination) {
                    k = count;
                    break;
                }
            }
        }
        double rest = 1 - opacity;
        rgb[0] = r + rest * bgR;
        rgb[1] = g + rest * bgG;
        rgb[2] = b + rest * bgB;
    }

    /** a + (b − a)·t, the samplers' lerp (the integer difference is exact, as theirs in double). */
    private static double lerp(int a, int b, double t) {
        return a + (double) (b - a) * t;
    }

    private boolean inside(double x, double y, double z) {
        return x >= 0 && x <= maxX && y >= 0 && y <= maxY && z >= 0 && z <= maxZ;
    }

    /** Reads the cell with lower corner (ix, iy, iz): its transparency first, its values only if it is not. */
    private void load(int ix, int iy, int iz) {
        cellX = ix;
        cellY = iy;
        cellZ = iz;
        int ax = xOffset[ix];
        int bx = xOffset[ix < maxX ? ix + 1 : ix];
        int ay = yOffset[iy];
        int by = yOffset[iy < maxY ? iy + 1 : iy];
        int az = zOffset[iz];
        int bz = zOffset[iz < maxZ ? iz + 1 : iz];
        int i00 = ay + az;
        int i10 = by + az;
        int i01 = ay + bz;
        int i11 = by + bz;
        int a00 = voxel(i00 + ax);
        int b00 = voxel(i00 + bx);
        int a10 = voxel(i10 + ax);
        int b10 = voxel(i10 + bx);
        int a01 = voxel(i01 + ax);
        int b01 = voxel(i01 + bx);
        int a11 = voxel(i11 + ax);
        int b11 = voxel(i11 + bx);
        int lo = Math.min(Math.min(Math.min(a00, b00), Math.min(a10, b10)),
                Math.min(Math.min(a01, b01), Math.min(a11, b11)));
        int hi = Math.max(Math.max(Math.max(a00, b00), Math.max(a10, b10)),
                Math.max(Math.max(a01, b01), Math.max(a11, b11)));
        cellTransparent = ranges.transparent(lo, hi);
        if (cellTransparent) {
            return;
        }
        // integer differences are exact, so these equal the samplers' (b − a) in double
        v00 = a00;
        d00 = b00 - a00;
        v10 = a10;
        d10 = b10 - a10;
        v01 = a01;
        d01 = b01 - a01;
        v11 = a11;
        d11 = b11 - a11;
    }

    /** Shades rgb as {@link Frame#shade} does, with the gradient interpolated in the current cell. */
    private void shade(int ix, int iy, int iz, double fx, double fy, double fz, double[] rgb, boolean dense) {
        double gx;
        double gy;
        double gz;
        if (dense) {
            // stored gradients, read at every sample like the voxels of a dense brick (no cell test to mispredict)
            float[] g = storedGradients;
            int o = 3 * (ix + strideY * iy + strideZ * iz);
            gx = storedComponent(g, o, fx, fy, fz);
            gy = storedComponent(g, o + 1, fx, fy, fz);
            gz = storedComponent(g, o + 2, fx, fy, fz);
        } else {
            double[] corners = gradientCorners;
            if (((ix ^ gradientX) | (iy ^ gradientY) | (iz ^ gradientZ)) != 0) {
                gradients.cellCorners(ix, iy, iz, corners);
                gradientX = ix;
                gradientY = iy;
                gradientZ = iz;
            }
            gx = GradientField.interpolateCell(corners, 0, fx, fy, fz);
            gy = GradientField.interpolateCell(corners, 1, fx, fy, fz);
            gz = GradientField.interpolateCell(corners, 2, fx, fy, fz);
        }
        double magnitude = Math.sqrt(gx * gx + gy * gy + gz * gz);
        if (!(magnitude > Frame.SHADING_EPSILON)) {
            return;
        }
        double nDotL = Math.abs(gx * wx + gy * wy + gz * wz) / magnitude;
        shader.shade(rgb, Math.min(nDotL, 1));
    }

    /** One component of the stored gradient, as {@code GradientVolume.interpolate} forms it (x differences in float). */
    private double storedComponent(float[] g, int o, double fx, double fy, double fz) {
        int sx = 3;
        int sy = 3 * strideY;
        int sz = 3 * strideZ;
        double c00 = g[o] + fx * (g[o + sx] - g[o]);
        double c10 = g[o + sy] + fx * (g[o + sx + sy] - g[o + sy]);
        double c01 = g[o + sz] + fx * (g[o + sx + sz] - g[o + sz]);
        double c11 = g[o + sy + sz] + fx * (g[o + sx + sy + sz] - g[o + sy + sz]);
        double c0 = c00 + fy * (c10 - c00);
        double c1 = c01 + fy * (c11 - c01);
        return c0 + fz * (c1 - c0);
    }

    /** The unsigned voxel at a layout index (the test is on a final field: perfectly predicted). */
    private int voxel(int i) {
        return bytes != null ? bytes[i] & 0xFF : shorts[i] & 0xFFFF;
    }
}
