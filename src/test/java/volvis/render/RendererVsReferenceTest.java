package volvis.render;

import volvis.scene.Color3;
import volvis.scene.ControlPoint;
import volvis.scene.GrayWindow;
import volvis.scene.IsoSettings;
import volvis.scene.KnissSettings;
import volvis.scene.LevoySettings;
import volvis.scene.Mapping;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.scene.Slice;
import volvis.scene.SliceAxis;
import volvis.scene.TransferFunction;
import volvis.scene.View;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import volvis.reference.ReferenceComparison;
import volvis.reference.ReferenceImage;
import volvis.reference.ReferenceRenderer;
import volvis.reference.ReferenceVolumes;
import volvis.reference.ReferenceVoxelField;
import volvis.volume.Filter;
import volvis.volume.Volume;

/**
 * The production {@link RaycastRenderer} against the independent brute-force {@link ReferenceRenderer}:
 * every mode × filter (× shading model for composite, isosurface, levoy and kniss) on synthetic volumes
 * (sphere, skew ramp, smooth random field, 2×2×2, anisotropic) and real ones, at small image sizes.
 *
 * <p>Tolerances, in 8-bit levels of the largest channel difference per pixel:
 * <ul>
 * <li>Every pixel within 1 level. The reference is exact (double precision, every sample, exact transfer
 * function). Production may legitimately differ by float gradients (relative error ~6e-8), a transfer
 * function table (SCENE.md: error below 1/1024 = 0.25 level), accumulating sample positions
 * incrementally (~1e-13), and early ray termination at A ≥ 1 - 1/512 (what is left is at most
 * 1/512 = 0.5 level, SCENE.md). Together these stay below one level of the unrounded value, and two
 * values less than one level apart round to at most one level apart.</li>
 * <li>A budget of {@link #AT_2_FRACTION} of the pixels (at least one) may differ by 2: the table
 * error is per lookup, so on a long ray of nearly transparent samples it can add up beyond a quarter
 * level, and together with the half level of early termination reach one level of the unrounded value,
 * which rounding can turn into two. (Measured against the renderer of feat/render at d56e87b: no pixel
 * at 2 in any scene; about 10% of composite pixels at 1, almost all from early termination: without
 * it at most 1% of pixels, nearest filter only.)
 * The bisection end is not a reason: SCENE.md fixes it (the end whose value is ≥ iso).</li>
 * <li>No pixel may differ by more than 2: the sample positions are the same, so a larger difference
 * means a different sample, classification or shading, i.e. a bug on one side.</li>
 * <li>Mean channel difference below 0.1 level: a systematic bias (a wrong correction exponent, a
 * half-pixel shift) moves the mean long before single pixels leave the 1-level band.</li>
 * </ul>
 */
@Tag("slow") // the whole engine against the reference: the normal suite runs it, the mutation run uses focused tests
class RendererVsReferenceTest {
    static final double AT_2_FRACTION = 0.002;
    static final double MEAN_LIMIT = 0.1;
    private static final List<String> SUMMARY = new ArrayList<>();

    private static final Color3 BACKGROUND = new Color3(0.1, 0.15, 0.2);
    private static final Mode[] MODES = Mode.values();

    /** One volume to compare on, with its view and the settings its scenes use. */
    private record Case(String name, Volume volume, double[] sceneSpacing, View view, int side, Double step,
                        boolean allShadings, double knissTop) {
        Case(String name, Volume volume, double[] sceneSpacing, View view, int side, Double step, boolean allShadings) {
            this(name, volume, sceneSpacing, view, side, step, allShadings, 0.9);
        }
    }

    private static List<Case> syntheticCases() {
        Volume aniso = ReferenceVolumes.anisotropic();
        return List.of(
                new Case("smooth20", ReferenceVolumes.randomSmooth(20, 42), null, new View(35, 25, 10, 1.2, 0.4, -0.3),
                        48, 0.8, true),
                new Case("sphere20", ReferenceVolumes.sphere(20), null, View.DEFAULT, 48, null, false),
                // |g| = G everywhere on a ramp: the Kniss widget's top clip goes above G, else nothing shows.
                new Case("ramp16", ReferenceVolumes.ramp(16), null, new View(90, 0, 0, 1, 0, 0), 48, 1.7, false, 2),
                // Not elevation 30 here: sin 30° = 1/2 with step 0.25 puts samples exactly on y = 0.5, a tie of the
                // nearest filter that float rounding breaks either way (both renderers are right there).
                new Case("tiny2", ReferenceVolumes.tiny(), null, new View(23, -31, 0, 1, 0, 0), 48, 0.25, false),
                // The spacing comes from the scene here, so both renderers must apply it.
                new Case("aniso", aniso.withSpacing(new double[] {1, 1, 1}), aniso.spacing(),
                        new View(-60, 40, 0, 1.1, 0, 0), 48, null, false));
    }

    private static List<Case> realCases() throws IOException {
        return List.of(
                new Case("headsq/2", ReferenceVolumes.readReal("ct_vtk_headsq_64x64x93_uint16", 2), null,
                        new View(30, 15, 0, 1, 0, 0), 64, null, false),
                new Case("imide", ReferenceVolumes.readReal("sci_imide_potential_23x43x48_uint8", 1), null,
                        new View(0, 90, 0, 1, 0, 0), 64, null, false),
                new Case("itk-aniso/2", ReferenceVolumes.readReal("mri_itk_t1_aniso_128x62x128_uint8", 2), null,
                        new View(-120, -10, 5, 1.3, 5, 0), 64, null, false));
    }

    private static RenderOptions options() {
        return RenderOptions.full().withThreads(2); // early termination on, as the application renders
    }

    @TestFactory
    Stream<DynamicNode> syntheticVolumes() {
        return syntheticCases().stream().map(RendererVsReferenceTest::container);
    }

    @TestFactory
    Stream<DynamicNode> realVolumes() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(ReferenceVolumes.realDatasets()), "../shared/datasets/real is absent");
        return realCases().stream().map(RendererVsReferenceTest::container);
    }

    /**
     * The hard cases, each against the reference: axis views, zero gradients, iso outside the
     * value range, opacity 1 and 1e-6 everywhere, extreme steps, data near 65535, tricubic overshoot,
     * a 2×2×N volume; and the scenes of the full case once more without early termination, where the
     * only allowed differences left are float gradients and table error, so the mean must be far lower.
     */
    @TestFactory
    Stream<DynamicNode> hardCases() {
        List<DynamicTest> tests = new ArrayList<>();
        Volume smooth = ReferenceVolumes.randomSmooth(20, 42);
        Volume sphere = ReferenceVolumes.sphere(16);
        Scene.Builder base = Scene.builder(Path.of("hard")).image(32, 32).background(BACKGROUND);
        View[] axisViews = {View.DEFAULT, new View(90, 0, 0, 1, 0, 0), new View(180, 0, 0, 1, 0, 0),
            new View(270, 0, 0, 1, 0, 0), new View(0, 90, 0, 1, 0, 0), new View(0, -90, 0, 1, 0, 0), new View(0, 0, 90, 1, 0, 0)};
        for (View view : axisViews) {
            for (Mode mode : new Mode[] {Mode.MIP, Mode.COMPOSITE, Mode.ISOSURFACE}) {
                Scene sc = base.view(view).mode(mode).shading(Shading.of(ShadingModel.PHONG)).build();
                tests.add(test("axis view " + view.azimuth() + "/" + view.elevation() + "/" + view.roll() + " " + mode.key(),
                        sphere, sc, options()));
            }
        }
        base.view(new View(30, 20, 0, 1, 0, 0));
        Volume constant = ReferenceVolumes.of("constant", new int[] {6, 6, 6}, new double[] {1, 1, 1}, false, (i, j, k) -> 77);
        tests.add(test("constant composite phong", constant, base.mode(Mode.COMPOSITE)
                .transferFunction(new TransferFunction(List.of(new ControlPoint(77, new Color3(0.5, 0.7, 0.9), 0.3))))
                .shading(Shading.of(ShadingModel.PHONG)).build(), options()));
        tests.add(test("constant iso = value, phong", constant, base.mode(Mode.ISOSURFACE)
                .iso(new IsoSettings(77.0, Color3.WHITE, true)).build(), options()));
        tests.add(test("constant levoy at fv", constant, base.mode(Mode.LEVOY)
                .levoy(new LevoySettings(77, 1, 0.4, Color3.WHITE)).build(), options()));
        tests.add(test("constant kniss (G = 0)", constant, base.mode(Mode.KNISS)
                .kniss(new KnissSettings(77, 10, 0, 100, 0.4, Color3.WHITE)).build(), options()));
        tests.add(test("iso above max", smooth, base.mode(Mode.ISOSURFACE).iso(new IsoSettings(1e4, Color3.WHITE, true)).build(), options()));
        tests.add(test("iso below min", smooth, base.mode(Mode.ISOSURFACE).iso(new IsoSettings(-1.0, Color3.WHITE, true)).build(), options()));
        TransferFunction opaque = new TransferFunction(List.of(new ControlPoint(0, new Color3(1, 0.2, 0.1), 1),
                new ControlPoint(255, new Color3(0.1, 0.9, 0.4), 1)));
        tests.add(test("opacity 1 everywhere, gooch", smooth, base.mode(Mode.COMPOSITE).transferFunction(opaque)
                .shading(Shading.of(ShadingModel.GOOCH)).build(), options()));
        TransferFunction faint = new TransferFunction(List.of(new ControlPoint(0, new Color3(1, 0.2, 0.1), 1e-6),
                new ControlPoint(255, new Color3(0.1, 0.9, 0.4), 1e-6)));
        tests.add(test("opacity 1e-6 everywhere, step 0.01", smooth, base.mode(Mode.COMPOSITE).transferFunction(faint)
                .shading(Shading.NONE).step(0.01).build(), options()));
        tests.add(test("step 50 voxels, composite", smooth, base.mode(Mode.COMPOSITE).transferFunction(null).step(50.0).build(), options()));
        tests.add(test("step 50 voxels, iso", smooth, base.mode(Mode.ISOSURFACE).iso(IsoSettings.DEFAULT).step(50.0).build(), options()));
        base.step(null);
        Volume high = ReferenceVolumes.of("near65535", new int[] {12, 12, 12}, new double[] {1, 1, 1}, true,
                (i, j, k) -> 65535 - 40.0 * ((i - 5.5) * (i - 5.5) + (j - 5.5) * (j - 5.5) + (k - 5.5) * (k - 5.5)));
        for (Mode mode : new Mode[] {Mode.MIP, Mode.COMPOSITE, Mode.ISOSURFACE}) {
            tests.add(test("uint16 near 65535 " + mode.key(), high, base.mode(mode).interpolation(Filter.TRICUBIC).build(), options()));
        }
        Volume edge = ReferenceVolumes.of("edge", new int[] {12, 12, 12}, new double[] {1, 1, 1}, false, (i, j, k) -> i + j < 11 ? 5 : 250);
        for (Mode mode : new Mode[] {Mode.SLICER, Mode.MIP, Mode.COMPOSITE, Mode.ISOSURFACE, Mode.LEVOY}) {
            tests.add(test("tricubic overshoot at an edge " + mode.key(), edge, base.mode(mode).interpolation(Filter.TRICUBIC)
                    .levoy(new LevoySettings(240, 0.5, 0.8, Color3.WHITE)).shading(Shading.of(ShadingModel.BLINN)).build(), options()));
        }
        Volume column = ReferenceVolumes.of("2x2x30", new int[] {2, 2, 30}, new double[] {1, 1, 1}, false, (i, j, k) -> 8 * k + 20 * i);
        for (Mode mode : new Mode[] {Mode.MIP, Mode.COMPOSITE, Mode.ISOSURFACE}) {
            tests.add(test("2x2x30 " + mode.key(), column, base.mode(mode).interpolation(Filter.TRILINEAR)
                    .view(new View(80, 10, 0, 1, 0, 0)).build(), options()));
        }
        RenderOptions noTermination = options().withEarlyTermination(1);
        Case full = syntheticCases().get(0);
        for (Scene sc : scenes(full)) {
            if (sc.mode() == Mode.COMPOSITE || sc.mode() == Mode.LEVOY || sc.mode() == Mode.KNISS) {
                tests.add(DynamicTest.dynamicTest("no early termination " + describe(sc),
                        () -> compare("no early termination " + full.name + " " + describe(sc), full.volume, sc,
                                noTermination, NO_TERMINATION_MEAN_LIMIT)));
            }
        }
        return tests.stream().map(t -> t);
    }

    /**
     * The slicer's planes and the gray window against the reference: each axis at positions outside the box, on
     * its faces and inside, seen face on, obliquely and along the plane (every ray parallel: all background); the
     * view plane moved both ways; a window narrower than the data in slicer, MIP and LMIP. A scene that must
     * show something is checked to show something; one that must not, to be the background everywhere.
     */
    @TestFactory
    Stream<DynamicNode> slicesAndWindows() throws IOException {
        List<DynamicTest> tests = new ArrayList<>();
        List<Volume> volumes = new ArrayList<>(List.of(ReferenceVolumes.randomSmooth(20, 42),
                ReferenceVolumes.anisotropic()));
        if (Files.isDirectory(ReferenceVolumes.realDatasets())) {
            volumes.add(ReferenceVolumes.readReal("ct_vtk_headsq_64x64x93_uint16", 2));
        }
        Filter[] filters = {Filter.TRILINEAR, Filter.NEAREST, Filter.TRICUBIC};
        int rotation = 0;
        for (Volume v : volumes) {
            Scene.Builder base = Scene.builder(Path.of(v.name())).image(40, 40).background(BACKGROUND).mode(Mode.SLICER);
            for (SliceAxis axis : new SliceAxis[] {SliceAxis.X, SliceAxis.Y, SliceAxis.Z}) {
                int a = axis.index();
                double e = v.extent(a);
                // face on (the view along the axis), oblique, and along the plane
                View faceOn = a == 0 ? new View(90, 0, 0, 1, 0, 0) : a == 1 ? new View(0, 90, 0, 1, 0, 0) : View.DEFAULT;
                View along = a == 0 ? View.DEFAULT : a == 1 ? new View(90, 0, 0, 1, 0, 0) : new View(90, 0, 0, 1, 0, 0);
                View oblique = new View(35 + 20 * a, 25 - 15 * a, 10, 1.2, 0.4, -0.3);
                for (double position : new double[] {-0.5 * e, 0, 0.37 * e, 0.5 * e, e, 1.01 * e}) {
                    boolean inBox = position >= 0 && position <= e;
                    for (View view : new View[] {faceOn, oblique}) {
                        Filter filter = filters[rotation++ % filters.length];
                        Scene sc = base.view(view).interpolation(filter).slice(new Slice(axis, position)).build();
                        tests.add(sliceTest(v, sc, inBox));
                    }
                    tests.add(sliceTest(v, base.view(along).interpolation(Filter.TRILINEAR)
                            .slice(new Slice(axis, position)).build(), false));
                }
            }
            double d = Math.sqrt(v.extent(0) * v.extent(0) + v.extent(1) * v.extent(1) + v.extent(2) * v.extent(2));
            for (double position : new double[] {-0.3 * d, 0.15 * d, 0.51 * d}) {
                Scene sc = base.view(new View(-40, 30, 0, 1, 0, 0)).interpolation(Filter.TRILINEAR)
                        .slice(new Slice(SliceAxis.VIEW, position)).build();
                tests.add(sliceTest(v, sc, position < 0.5 * d));
            }
            // a window over the middle third of the range: the rest clamps to black and white
            GrayWindow window = new GrayWindow((v.min() + v.max()) / 2.0, Math.max(1, (v.max() - v.min()) / 3.0));
            for (Mode mode : new Mode[] {Mode.SLICER, Mode.MIP, Mode.LMIP}) {
                Scene sc = base.mode(mode).view(new View(30, 15, 0, 1, 0, 0)).interpolation(Filter.TRILINEAR)
                        .slice(mode == Mode.SLICER ? new Slice(SliceAxis.Z, 0.6 * v.extent(2)) : Slice.DEFAULT)
                        .window(window).build();
                tests.add(sliceTest(v, sc, true));
                tests.add(sliceTest(v, sc.toBuilder().mapping(Mapping.TRANSFER_FUNCTION).build(), true));
            }
            base.mode(Mode.SLICER).window(null);
        }
        return tests.stream().map(t -> t);
    }

    private static int channel(double x) {
        return (int) Math.round(255 * x);
    }

    private static DynamicTest sliceTest(Volume v, Scene sc, boolean shows) {
        String label = v.name() + " " + sc.mode().key() + " " + sc.slice().axis() + " " + sc.slice().position() + " "
                + sc.view().azimuth() + "/" + sc.view().elevation() + " " + sc.interpolation().key()
                + (sc.window() == null ? "" : " window " + sc.window().level() + "/" + sc.window().width()) + " "
                + sc.mapping().key();
        return DynamicTest.dynamicTest(label, () -> {
            ReferenceComparison result = compare(label, v, sc, options(), MEAN_LIMIT);
            if (shows) {
                assertTrue(result.unlikeBackground() >= MIN_SHOWN * result.pixels(), label + " shows too little: "
                        + result.summary());
            } else {
                assertTrue(result.unlikeBackground() == 0, label + " must show only the background: " + result.summary());
                int bg = 0xFF000000 | channel(BACKGROUND.r()) << 16 | channel(BACKGROUND.g()) << 8 | channel(BACKGROUND.b());
                for (int argb : new RaycastRenderer(v).render(sc, options())) {
                    org.junit.jupiter.api.Assertions.assertEquals(bg, argb, label + ": the renderer shows only the background");
                }
            }
        });
    }

    /**
     * Without early termination the 1-level differences it causes (about 10% of composite pixels) go, and
     * only float gradients and table error remain: the mean must drop well below {@link #MEAN_LIMIT}.
     */
    static final double NO_TERMINATION_MEAN_LIMIT = 0.02;

    private static DynamicTest test(String label, Volume volume, Scene scene, RenderOptions options) {
        return DynamicTest.dynamicTest(label, () -> compare(label, volume, scene, options, MEAN_LIMIT));
    }

    private static DynamicNode container(Case c) {
        List<DynamicTest> tests = new ArrayList<>();
        for (Scene s : scenes(c)) {
            String label = c.name + " " + describe(s);
            tests.add(DynamicTest.dynamicTest(label, () -> compare(label, c.volume, s)));
        }
        return DynamicContainer.dynamicContainer(c.name, tests);
    }

    static String describe(Scene s) {
        String d = s.mode().key() + " " + s.interpolation().key();
        if (s.mode() == Mode.SLICER || s.mode() == Mode.MIP || s.mode() == Mode.LMIP) {
            return d + " " + s.mapping().key();
        }
        d += " " + s.shading().model().key();
        return s.mode() == Mode.ISOSURFACE && !s.iso().refine() ? d + " no-refine" : d;
    }

    /** A guard against vacuous comparisons: a case's scenes must show this fraction of pixels unlike the background. */
    static final double MIN_SHOWN = 0.01;

    static void compare(String label, Volume volume, Scene scene) {
        ReferenceComparison result = compare(label, volume, scene, options(), MEAN_LIMIT);
        assertTrue(result.unlikeBackground() >= MIN_SHOWN * result.pixels(), label + " shows too little to compare: "
                + result.summary());
    }

    static ReferenceComparison compare(String label, Volume volume, Scene scene, RenderOptions options, double meanLimit) {
        int[] production = new RaycastRenderer(volume).render(scene, options);
        ReferenceImage reference = ReferenceRenderer.render(volume, scene);
        Color3 bg = scene.background();
        ReferenceComparison result = ReferenceComparison.of(label, production, reference, new double[] {bg.r(), bg.g(), bg.b()});
        synchronized (SUMMARY) {
            SUMMARY.add(result.summary());
        }
        int budget = Math.max(1, (int) Math.floor(AT_2_FRACTION * result.pixels()));
        result.assertWithin(budget, 0, meanLimit);
        return result;
    }

    /** The scenes of one case: every mode × filter, shading models all (allShadings) or in rotation. */
    private static List<Scene> scenes(Case c) {
        Volume v = c.sceneSpacing == null ? c.volume : c.volume.withSpacing(c.sceneSpacing);
        double min = v.min();
        double max = v.max();
        double g = v.gradients().maxMagnitude();
        // Levels from the value distribution for real data (mostly air: the range would show little), from
        // the value range for the synthetic volumes (a 2×2×2 volume has no useful quantiles).
        boolean real = c.side > 48;
        double q50 = real ? quantile(v, 0.5) : min + 0.2 * (max - min);
        double q75 = Math.max(real ? quantile(v, 0.75) : min + 0.45 * (max - min), q50 + 1);
        double q90 = Math.max(real ? quantile(v, 0.9) : min + 0.6 * (max - min), q75 + 1);
        double top = Math.max(max, q90 + 1);
        TransferFunction tf = new TransferFunction(List.of(
                new ControlPoint(q50, Color3.BLACK, 0),
                new ControlPoint(q75, new Color3(0.9, 0.5, 0.2), 0.1),
                new ControlPoint(q90, new Color3(0.3, 0.8, 1.0), 0.4),
                new ControlPoint(top, Color3.WHITE, 0.9)));
        Scene.Builder base = Scene.builder(Path.of(c.name)).image(c.side, c.side).view(c.view).background(BACKGROUND)
                .step(c.step).transferFunction(tf)
                .iso(new IsoSettings(q90, new Color3(1, 0.85, 0.6), true))
                .levoy(new LevoySettings(q90, 1.5, 0.6, new Color3(0.95, 0.9, 0.7)))
                .kniss(new KnissSettings(q90, (max - min) / 3, 0.05 * g, c.knissTop * g, 0.5, new Color3(0.6, 0.9, 0.95)));
        if (c.sceneSpacing != null) {
            base.spacing(c.sceneSpacing);
        }
        Scene template = base.build();
        List<Scene> scenes = new ArrayList<>();
        ShadingModel[] models = ShadingModel.values();
        int rotation = 0;
        for (Mode mode : MODES) {
            for (Filter filter : Filter.values()) {
                Scene.Builder b = template.toBuilder().mode(mode).interpolation(filter);
                switch (mode) {
                    case SLICER, MIP, LMIP -> {
                        // Both mappings on every filter for the full case, alternating otherwise.
                        if (c.allShadings || filter.ordinal() % 2 == 0) {
                            scenes.add(b.mapping(Mapping.GRAY).build());
                        }
                        if (c.allShadings || filter.ordinal() % 2 == 1) {
                            scenes.add(b.mapping(Mapping.TRANSFER_FUNCTION).build());
                        }
                    }
                    default -> {
                        if (c.allShadings) {
                            for (ShadingModel m : models) {
                                scenes.add(b.shading(Shading.of(m)).build());
                            }
                        } else {
                            scenes.add(b.shading(Shading.of(models[rotation++ % models.length])).build());
                        }
                        if (mode == Mode.ISOSURFACE && (c.allShadings || filter == Filter.TRILINEAR)) {
                            scenes.add(b.shading(Shading.of(ShadingModel.PHONG))
                                    .iso(new IsoSettings(q90, new Color3(1, 0.85, 0.6), false)).build());
                        }
                    }
                }
            }
        }
        assertTrue(scenes.size() >= 28);
        return scenes;
    }

    /**
     * Opacity correction: production at a coarser and coarser step against the reference at a step of
     * 0.05 voxel must converge (the mean error shrinks with the step), so that changing the step changes
     * the picture only by the discretisation error. Without the correction the error would not shrink.
     */
    @Test
    void compositeConvergesToTheFineStepReferenceAsTheStepShrinks() {
        Case c = syntheticCases().get(0);
        Scene fine = scenes(c).stream().filter(s -> s.mode() == Mode.COMPOSITE && s.interpolation() == Filter.TRILINEAR
                && !s.shading().enabled()).findFirst().orElseThrow();
        ReferenceImage truth = new ReferenceRenderer(ReferenceVoxelField.of(c.volume, Filter.TRILINEAR)).render(fine, 0.05);
        double previous = Double.POSITIVE_INFINITY;
        StringBuilder errors = new StringBuilder();
        for (double step : new double[] {2, 1, 0.5, 0.25}) {
            int[] production = new RaycastRenderer(c.volume).render(fine.toBuilder().step(step).build(),
                    options().withEarlyTermination(1));
            double mean = ReferenceComparison.of("step " + step, production, truth, new double[] {0.1, 0.15, 0.2})
                    .meanDifference();
            errors.append(String.format(java.util.Locale.ROOT, " step %.2f: %.3f", step, mean));
            assertTrue(mean < previous, "the error must shrink with the step:" + errors);
            previous = mean;
        }
        assertTrue(previous < 1, "at step 0.25 the mean error is below one level:" + errors);
        synchronized (SUMMARY) {
            SUMMARY.add("composite convergence to the step-0.05 reference, mean levels:" + errors);
        }
    }

    /** The value below which a fraction {@code q} of the voxels lie. */
    private static double quantile(Volume v, double q) {
        int[] values = v.toIntArray();
        java.util.Arrays.sort(values);
        return values[(int) Math.min(values.length - 1, Math.floor(q * values.length))];
    }

    @AfterAll
    static void printSummary() {
        synchronized (SUMMARY) {
            if (!SUMMARY.isEmpty()) {
                System.out.println("RendererVsReferenceTest, largest channel difference per pixel in 8-bit levels:");
                SUMMARY.forEach(line -> System.out.println("  " + line));
            }
        }
    }
}
