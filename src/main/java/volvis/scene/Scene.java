package volvis.scene;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.Objects;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * Everything that fixes one picture, as defined in SCENE.md: immutable. Fields whose default depends
 * on the volume are null when the scene leaves them out; the {@code effective…} methods resolve them.
 * A scene carries the settings of every mode; each mode reads only its own (see SCENE.md).
 */
public record Scene(
        Path volume,
        double[] spacing,
        int width,
        int height,
        View view,
        Color3 background,
        Mode mode,
        Filter interpolation,
        Double step,
        TransferFunction transferFunction,
        Mapping mapping,
        Slice slice,
        GrayWindow window,
        double lmipThreshold,
        IsoSettings iso,
        LevoySettings levoy,
        KnissSettings kniss,
        Shading shading) {

    public static final int DEFAULT_SIDE = 512;
    public static final double DEFAULT_LMIP_THRESHOLD = 0.95;

    public Scene {
        Objects.requireNonNull(view, "view");
        Objects.requireNonNull(background, "background");
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(interpolation, "interpolation");
        Objects.requireNonNull(mapping, "mapping");
        Objects.requireNonNull(slice, "slice");
        Objects.requireNonNull(iso, "iso");
        Objects.requireNonNull(shading, "shading");
        if (spacing != null) {
            if (spacing.length != 3) {
                throw new IllegalArgumentException("spacing must have three entries");
            }
            for (double s : spacing) {
                if (!(s > 0) || !Double.isFinite(s)) {
                    throw new IllegalArgumentException("spacing must be finite and > 0, got " + Arrays.toString(spacing));
                }
            }
            spacing = spacing.clone();
        }
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("image sides must be at least 1, got " + width + "x" + height);
        }
        if (step != null && (!(step > 0) || !Double.isFinite(step))) {
            throw new IllegalArgumentException("step must be finite and > 0, got " + step);
        }
        if (!(lmipThreshold >= 0 && lmipThreshold <= 1)) {
            throw new IllegalArgumentException("lmip threshold must lie in 0..1, got " + lmipThreshold);
        }
        if (mode == Mode.LEVOY && levoy == null) {
            throw new IllegalArgumentException("mode levoy needs the levoy settings");
        }
        if (mode == Mode.KNISS && kniss == null) {
            throw new IllegalArgumentException("mode kniss needs the kniss settings");
        }
    }

    @Override
    public double[] spacing() {
        return spacing == null ? null : spacing.clone();
    }

    /** A builder holding SCENE.md's defaults. */
    public static Builder builder(Path volume) {
        return new Builder(volume);
    }

    public Builder toBuilder() {
        Builder b = new Builder(volume);
        b.spacing = spacing;
        b.width = width;
        b.height = height;
        b.view = view;
        b.background = background;
        b.mode = mode;
        b.interpolation = interpolation;
        b.step = step;
        b.transferFunction = transferFunction;
        b.mapping = mapping;
        b.slice = slice;
        b.window = window;
        b.lmipThreshold = lmipThreshold;
        b.iso = iso;
        b.levoy = levoy;
        b.kniss = kniss;
        b.shading = shading;
        return b;
    }

    /** The volume with the scene's spacing applied, where the scene gives one. */
    public Volume applySpacing(Volume v) {
        return spacing == null ? v : v.withSpacing(spacing);
    }

    /** The sample distance: the scene's step, else the smallest spacing of {@code v} (spacing already applied). */
    public double effectiveStep(Volume v) {
        return step != null ? step : Math.min(v.spacing(0), Math.min(v.spacing(1), v.spacing(2)));
    }

    /** The scene's transfer function, else the default ramp over {@code v}'s value range. */
    public TransferFunction effectiveTransferFunction(Volume v) {
        return transferFunction != null ? transferFunction : TransferFunction.defaultRamp(v.min(), v.max());
    }

    /** The gray mapping's window, else SCENE.md's default over {@code v}'s largest value. */
    public GrayWindow effectiveWindow(Volume v) {
        return window != null ? window : GrayWindow.defaultFor(v.max());
    }

    /** The iso value, else (min + max) / 2 of {@code v}. */
    public double effectiveIsoValue(Volume v) {
        return iso.value() != null ? iso.value() : (v.min() + v.max()) / 2.0;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Scene s && Objects.equals(volume, s.volume) && Arrays.equals(spacing, s.spacing)
                && width == s.width && height == s.height && view.equals(s.view) && background.equals(s.background)
                && mode == s.mode && interpolation == s.interpolation && Objects.equals(step, s.step)
                && Objects.equals(transferFunction, s.transferFunction) && mapping == s.mapping
                && slice.equals(s.slice) && Objects.equals(window, s.window)
                && lmipThreshold == s.lmipThreshold && iso.equals(s.iso) && Objects.equals(levoy, s.levoy)
                && Objects.equals(kniss, s.kniss) && shading.equals(s.shading);
    }

    @Override
    public int hashCode() {
        return Objects.hash(volume, Arrays.hashCode(spacing), width, height, view, background, mode, interpolation,
                step, transferFunction, mapping, slice, window, lmipThreshold, iso, levoy, kniss, shading);
    }

    @Override
    public String toString() {
        return "Scene[" + mode.key() + " " + volume + " " + width + "x" + height + " " + interpolation.key()
                + " step " + step + " " + view + " " + shading + "]";
    }

    /** Mutable builder for scenes; {@link #build()} validates. */
    public static final class Builder {
        private Path volume;
        private double[] spacing;
        private int width = DEFAULT_SIDE;
        private int height = DEFAULT_SIDE;
        private View view = View.DEFAULT;
        private Color3 background = Color3.BLACK;
        private Mode mode = Mode.SLICER;
        private Filter interpolation = Filter.TRILINEAR;
        private Double step;
        private TransferFunction transferFunction;
        private Mapping mapping = Mapping.GRAY;
        private Slice slice = Slice.DEFAULT;
        private GrayWindow window;
        private double lmipThreshold = DEFAULT_LMIP_THRESHOLD;
        private IsoSettings iso = IsoSettings.DEFAULT;
        private LevoySettings levoy;
        private KnissSettings kniss;
        private Shading shading = Shading.NONE;

        private Builder(Path volume) {
            this.volume = volume;
        }

        public Builder volume(Path v) { this.volume = v; return this; }
        public Builder spacing(double[] s) { this.spacing = s == null ? null : s.clone(); return this; }
        public Builder image(int w, int h) { this.width = w; this.height = h; return this; }
        public Builder view(View v) { this.view = v; return this; }
        public Builder background(Color3 c) { this.background = c; return this; }
        public Builder mode(Mode m) { this.mode = m; return this; }
        public Builder interpolation(Filter f) { this.interpolation = f; return this; }
        public Builder step(Double s) { this.step = s; return this; }
        public Builder transferFunction(TransferFunction tf) { this.transferFunction = tf; return this; }
        public Builder mapping(Mapping m) { this.mapping = m; return this; }
        public Builder slice(Slice s) { this.slice = s; return this; }
        /** The gray mapping's window; null: SCENE.md's default over the volume. */
        public Builder window(GrayWindow w) { this.window = w; return this; }
        public Builder lmipThreshold(double t) { this.lmipThreshold = t; return this; }
        public Builder iso(IsoSettings i) { this.iso = i; return this; }
        public Builder levoy(LevoySettings l) { this.levoy = l; return this; }
        public Builder kniss(KnissSettings k) { this.kniss = k; return this; }
        public Builder shading(Shading s) { this.shading = s; return this; }

        public Scene build() {
            return new Scene(volume, spacing, width, height, view, background, mode, interpolation, step,
                    transferFunction, mapping, slice, window, lmipThreshold, iso, levoy, kniss, shading);
        }
    }
}
