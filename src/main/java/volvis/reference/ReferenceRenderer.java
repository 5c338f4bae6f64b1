package volvis.reference;

import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import java.util.function.IntConsumer;
import java.util.stream.IntStream;
import volvis.scene.Color3;
import volvis.scene.GrayWindow;
import volvis.scene.Mapping;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.TransferFunction;
import volvis.volume.Volume;

/**
 * The oracle: a brute-force ray caster written straight from SCENE.md, independent of the engine it
 * judges (nothing here comes from {@code volvis.render}). One ray per pixel, every sample in double
 * precision, no empty-space skipping, no tables. It renders a {@link ReferenceField}: a voxel grid
 * through the reference's own filters ({@link ReferenceVoxelField}) or an analytic function
 * ({@link AnalyticField}). The samples lie where SCENE.md puts them, so images compare pixel for pixel
 * with the engine's; {@link #render(Scene, double)} takes any other step, opacity corrected. Its
 * {@link ReferenceOptions} say where compositing stops and how iso hits are bisected: SCENE.md's
 * rules by default, {@link ReferenceOptions#truth} for ground truth.
 */
public final class ReferenceRenderer {
    private final ReferenceField field;
    private final ReferenceOptions options;
    private final double[] extent;

    /** A renderer of {@code field} with {@link ReferenceOptions#SCENE}. */
    public ReferenceRenderer(ReferenceField field) {
        this(field, ReferenceOptions.SCENE);
    }

    public ReferenceRenderer(ReferenceField field, ReferenceOptions options) {
        this.field = field;
        this.options = options;
        this.extent = new double[] {field.extent(0), field.extent(1), field.extent(2)};
    }

    /** Renders {@code scene} over {@code volume} (as loaded: the scene's spacing is applied here) with the reference's own filters. */
    public static ReferenceImage render(Volume volume, Scene scene) {
        Volume v = scene.applySpacing(volume);
        return new ReferenceRenderer(ReferenceVoxelField.of(v, scene.interpolation())).render(scene);
    }

    public ReferenceField field() {
        return field;
    }

    public ReferenceOptions options() {
        return options;
    }

    /** The scene's step, else the smallest spacing h0. */
    public double defaultStep(Scene scene) {
        return scene.step() != null ? scene.step() : field.smallestSpacing();
    }

    public ReferenceImage render(Scene scene) {
        return render(scene, defaultStep(scene));
    }

    /** Renders with {@code fineness} samples where the scene takes one (step / fineness, opacity corrected). */
    public ReferenceImage renderFiner(Scene scene, int fineness) {
        if (fineness < 1) {
            throw new IllegalArgumentException("fineness must be >= 1, got " + fineness);
        }
        return render(scene, defaultStep(scene) / fineness);
    }

    /** Renders with samples every {@code step} instead of the scene's step (opacity corrected for it). */
    public ReferenceImage render(Scene scene, double step) {
        if (!(step > 0)) {
            throw new IllegalArgumentException("step must be > 0, got " + step);
        }
        int w = scene.width();
        int h = scene.height();
        boolean iso = scene.mode() == Mode.ISOSURFACE;
        ReferenceImage image = new ReferenceImage(w, h, new double[3 * w * h], iso ? new double[3 * w * h] : null,
                iso ? new double[w * h] : null);
        ReferenceCamera camera = camera(scene);
        IntConsumer row = py -> {
            Work work = new Work(scene, camera, step);
            for (int px = 0; px < w; px++) {
                work.pixel(px, py, image);
            }
        };
        if (options.threads() == 1) {
            IntStream.range(0, h).forEach(row);
            return image;
        }
        ForkJoinPool pool = new ForkJoinPool(options.threads());
        try {
            pool.submit(() -> IntStream.range(0, h).parallel().forEach(row)).get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("the reference render was interrupted", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            if (e.getCause() instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException("the reference render failed", e.getCause());
        } finally {
            pool.shutdown();
        }
        return image;
    }

    public ReferenceCamera camera(Scene scene) {
        return new ReferenceCamera(scene.view(), extent, scene.width(), scene.height());
    }

    public double[] extent() {
        return extent.clone();
    }

    /** The number of samples SCENE.md takes on [t0, t1]: k = 0, 1, … while k·step ≤ (t1 - t0) + 1e-6·step. */
    public static int sampleCount(double t0, double t1, double step) {
        double limit = (t1 - t0) + 1e-6 * step;
        int k = (int) Math.max(1, Math.floor(limit / step) + 1);
        // The division may round either way: settle on the first k whose k·step exceeds the limit.
        while (k > 1 && (k - 1) * step > limit) {
            k--;
        }
        while (k * step <= limit) {
            k++;
        }
        return k;
    }

    /** The clipped ray of pixel (px, py) with samples every {@code step}, or null where it misses the box. */
    public Ray ray(ReferenceCamera camera, int px, int py, double step) {
        return ray(camera, extent, px, py, step);
    }

    /** The ray of pixel (px, py) clipped to the box [0, extent], or null where it misses. */
    public static Ray ray(ReferenceCamera camera, double[] extent, int px, int py, double step) {
        double[] p = camera.pixelPoint(px, py);
        double[] d = camera.direction();
        double[] t = ReferenceBox.clip(p, d, extent);
        return t == null ? null : new Ray(p, d, t[0], step, sampleCount(t[0], t[1], step));
    }

    /** A clipped ray: samples at origin + (t0 + k·step)·direction for k < count. */
    public record Ray(double[] origin, double[] direction, double t0, double step, int count) {
        public double t(int k) {
            return t0 + k * step;
        }

        public double[] at(double t) {
            return at(t, new double[3]);
        }

        /** The point at {@code t}, written to {@code out} and returned. */
        public double[] at(double t, double[] out) {
            out[0] = origin[0] + t * direction[0];
            out[1] = origin[1] + t * direction[1];
            out[2] = origin[2] + t * direction[2];
            return out;
        }
    }

    public double isoValue(Scene scene) {
        return scene.iso().value() != null ? scene.iso().value() : (field.minValue() + field.maxValue()) / 2;
    }

    /**
     * The ray parameter of the iso surface hit, or NaN: the first sample ≥ iso; if it is not the first
     * sample and {@code refine} (or the options always refine), bisection between it and the previous one
     * keeping the end ≥ iso until the bracket is below the options' tolerance·step or their halvings run out
     * (SCENE.md: 1e-4·step, 30).
     */
    public double isoHit(Ray ray, double iso, boolean refine) {
        double[] q = new double[3];
        for (int k = 0; k < ray.count(); k++) {
            double t = ray.t(k);
            if (valueAt(ray, t, q) >= iso) {
                if (k == 0 || !(refine || options.alwaysRefine())) {
                    return t;
                }
                double below = ray.t(k - 1);
                double above = t;
                double tolerance = options.refineTolerance() * ray.step();
                for (int halvings = 0; above - below >= tolerance && halvings < options.maxHalvings(); halvings++) {
                    double mid = (below + above) / 2;
                    if (valueAt(ray, mid, q) >= iso) {
                        above = mid;
                    } else {
                        below = mid;
                    }
                }
                return above;
            }
        }
        return Double.NaN;
    }

    private double valueAt(Ray ray, double t, double[] scratch) {
        ray.at(t, scratch);
        return field.value(scratch[0], scratch[1], scratch[2]);
    }

    /** One row's scene constants and scratch space: the ray functions of every mode. */
    private final class Work {
        final Scene scene;
        final ReferenceCamera camera;
        final double step;
        final double[] w;
        final double[] background;
        final TransferFunction tf;
        final double[] point = new double[3];
        final double[] gradient = new double[3];
        final double[] normal = new double[3];
        final double[] rgba = new double[4];
        final double[] shaded = new double[3];
        final double[] pixel = new double[3];

        Work(Scene scene, ReferenceCamera camera, double step) {
            this.scene = scene;
            this.camera = camera;
            this.step = step;
            this.w = camera.towardsViewer();
            Color3 bg = scene.background();
            this.background = new double[] {bg.r(), bg.g(), bg.b()};
            this.tf = scene.transferFunction() != null ? scene.transferFunction()
                    : TransferFunction.defaultRamp(field.minValue(), field.maxValue());
        }

        /** Pixel (px, py) into the image: RGB unclamped, and for an isosurface its hit depth and normal. */
        void pixel(int px, int py, ReferenceImage image) {
            int p = py * scene.width() + px;
            System.arraycopy(background, 0, pixel, 0, 3);
            if (image.hitDepth() != null) {
                image.hitDepth()[p] = Double.NaN;
                image.normals()[3 * p] = Double.NaN;
                image.normals()[3 * p + 1] = Double.NaN;
                image.normals()[3 * p + 2] = Double.NaN;
            }
            if (scene.mode() == Mode.SLICER) {
                double[] q = slicePoint(camera.pixelPoint(px, py), camera.direction());
                if (q != null && ReferenceBox.contains(q, extent)) {
                    map(field.value(q[0], q[1], q[2]));
                }
            } else {
                Ray ray = ray(camera, px, py, step);
                if (ray != null) {
                    switch (scene.mode()) {
                        case MIP -> map(mip(ray));
                        case LMIP -> map(lmip(ray, scene.lmipThreshold() * field.maxValue()));
                        case ISOSURFACE -> isosurface(ray, image, p);
                        case COMPOSITE, LEVOY, KNISS -> composite(ray);
                        default -> throw new AssertionError(scene.mode());
                    }
                }
            }
            System.arraycopy(pixel, 0, image.rgb(), 3 * p, 3);
        }

        /**
         * The slicer's point for the ray o + t·d, or null where there is none. Axis view: o itself moved along W
         * by the position (SCENE.md: in orthographic P moves within the shifted plane). Axis x, y or z: where the
         * ray meets the plane {x : x_axis = position}, none where it runs parallel to the plane.
         */
        double[] slicePoint(double[] o, double[] d) {
            Slice slice = scene.slice();
            double position = slice.position();
            if (slice.axis() == SliceAxis.VIEW) {
                return new double[] {o[0] + position * w[0], o[1] + position * w[1], o[2] + position * w[2]};
            }
            int axis = slice.axis().index();
            if (d[axis] == 0) {
                return null;
            }
            double t = (position - o[axis]) / d[axis];
            double[] q = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
            q[axis] = position; // the point lies on the plane by definition
            return q;
        }

        double mip(Ray ray) {
            double best = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < ray.count(); k++) {
                best = Math.max(best, valueAt(ray, ray.t(k), point));
            }
            return best;
        }

        /** Sato's local MIP: the first local maximum ≥ threshold (outside the ray counts as -∞), else the maximum. */
        double lmip(Ray ray, double threshold) {
            int n = ray.count();
            double[] v = new double[n];
            for (int k = 0; k < n; k++) {
                v[k] = valueAt(ray, ray.t(k), point);
            }
            double best = Double.NEGATIVE_INFINITY;
            for (int k = 0; k < n; k++) {
                double before = k > 0 ? v[k - 1] : Double.NEGATIVE_INFINITY;
                double after = k + 1 < n ? v[k + 1] : Double.NEGATIVE_INFINITY;
                if (v[k] >= threshold && v[k] >= before && v[k] > after) {
                    return v[k];
                }
                best = Math.max(best, v[k]);
            }
            return best;
        }

        /** Slicer, MIP and LMIP colouring: gray (opaque) or the TF's colour over the background. */
        void map(double value) {
            if (scene.mapping() == Mapping.GRAY) {
                double grey;
                GrayWindow window = scene.window();
                if (window == null) {
                    double max = field.maxValue();
                    grey = max == 0 ? 0 : value / max;
                } else {
                    double low = window.level() - window.width() / 2;
                    grey = Math.min(1, Math.max(0, (value - low) / window.width()));
                }
                pixel[0] = grey;
                pixel[1] = grey;
                pixel[2] = grey;
                return;
            }
            ReferenceClassifiers.transferFunction(tf, value, rgba);
            for (int i = 0; i < 3; i++) {
                pixel[i] = rgba[3] * rgba[i] + (1 - rgba[3]) * background[i];
            }
        }

        void isosurface(Ray ray, ReferenceImage image, int p) {
            double t = isoHit(ray, isoValue(scene), scene.iso().refine());
            if (Double.isNaN(t)) {
                return;
            }
            Color3 c = scene.iso().color();
            ray.at(t, point);
            field.gradient(point[0], point[1], point[2], gradient);
            ReferenceShading.shade(scene.shading(), new double[] {c.r(), c.g(), c.b()}, gradient, w, pixel);
            image.hitDepth()[p] = t;
            if (ReferenceShading.facingNormal(gradient, w, normal)) {
                System.arraycopy(normal, 0, image.normals(), 3 * p, 3);
            }
        }

        /** Emission-absorption, front to back, with α' = 1 - (1 - α)^(step/h0), until A reaches the options' stop. */
        void composite(Ray ray) {
            double exponent = ray.step() / field.smallestSpacing();
            Shading shading = scene.shading();
            Mode mode = scene.mode();
            double r = 0;
            double g = 0;
            double b = 0;
            double opacity = 0;
            for (int k = 0; k < ray.count() && opacity < options.stop(); k++) {
                ray.at(ray.t(k), point);
                double f = field.value(point[0], point[1], point[2]);
                gradient[0] = 0;
                gradient[1] = 0;
                gradient[2] = 0;
                if (mode == Mode.COMPOSITE) {
                    ReferenceClassifiers.transferFunction(tf, f, rgba);
                    if (rgba[3] <= 0) {
                        continue; // adds nothing; skip the gradient
                    }
                    if (shading.enabled()) {
                        field.gradient(point[0], point[1], point[2], gradient);
                    }
                } else {
                    field.gradient(point[0], point[1], point[2], gradient);
                    classifyByGradient(f, Math.sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1]
                            + gradient[2] * gradient[2]));
                }
                double corrected = 1 - Math.pow(1 - rgba[3], exponent);
                ReferenceShading.shade(shading, rgba, gradient, w, shaded);
                double weight = (1 - opacity) * corrected;
                r += weight * shaded[0];
                g += weight * shaded[1];
                b += weight * shaded[2];
                opacity += weight;
            }
            pixel[0] = r + (1 - opacity) * background[0];
            pixel[1] = g + (1 - opacity) * background[1];
            pixel[2] = b + (1 - opacity) * background[2];
        }

        /** Levoy's or Kniss's colour and opacity into {@code rgba}. */
        void classifyByGradient(double f, double length) {
            Color3 c;
            if (scene.mode() == Mode.LEVOY) {
                c = scene.levoy().color();
                rgba[3] = ReferenceClassifiers.levoyOpacity(scene.levoy(), f, length);
            } else {
                c = scene.kniss().color();
                rgba[3] = ReferenceClassifiers.knissOpacity(scene.kniss(), f, length, field.maxGradientMagnitude());
            }
            rgba[0] = c.r();
            rgba[1] = c.g();
            rgba[2] = c.b();
        }
    }
}
