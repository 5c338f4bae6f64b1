package volvis.bench;

import volvis.volume.MarschnerLobb;
import volvis.volume.Volume;

/**
 * The Marschner–Lobb signal laid over a voxel grid's box exactly as {@code Phantoms.marschnerLobb}
 * lays it: voxel index i on an axis of n voxels is the signal coordinate -1 + 2i/(n-1), the physical
 * point is i·spacing, and the stored value is {@code scale}·ρ (255 for uint8), before rounding.
 */
public record MarschnerLobbField(MarschnerLobb signal, int nx, int ny, int nz, double sx, double sy, double sz,
                                 double scale) implements AnalyticField {

    /** The field the phantom {@code grid} was sampled from, with the grid's own spacing and type range. */
    public static MarschnerLobbField of(Volume grid) {
        return new MarschnerLobbField(MarschnerLobb.STANDARD, grid.dimX(), grid.dimY(), grid.dimZ(),
                grid.spacing(0), grid.spacing(1), grid.spacing(2), grid.type().maxValue());
    }

    @Override
    public double value(double x, double y, double z) {
        return scale * signal.value(MarschnerLobb.toSignal(x / sx, nx), MarschnerLobb.toSignal(y / sy, ny),
                MarschnerLobb.toSignal(z / sz, nz));
    }

    @Override
    public void gradient(double x, double y, double z, double[] out) {
        signal.gradient(MarschnerLobb.toSignal(x / sx, nx), MarschnerLobb.toSignal(y / sy, ny),
                MarschnerLobb.toSignal(z / sz, nz), out);
        // chain rule: d(signal)/d(physical) = signalPerVoxel / spacing per axis
        out[0] *= scale * MarschnerLobb.signalPerVoxel(nx) / sx;
        out[1] *= scale * MarschnerLobb.signalPerVoxel(ny) / sy;
        out[2] *= scale * MarschnerLobb.signalPerVoxel(nz) / sz;
    }

    @Override
    public double max() {
        return scale; // ρ reaches 1 at z = -1, r = 0
    }
}
