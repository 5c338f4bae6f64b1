package volvis.render;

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
import org.junit.jupiter.api.TestFactory;
import volvis.render.reference.ReferenceComparison;
import volvis.render.reference.ReferenceImage;
import volvis.render.reference.ReferenceRenderer;
import volvis.render.reference.ReferenceVolumes;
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
 * <li>A budget of {@link #AT_2_FRACTION} of the pixels (at least one) may differ by 2: where the
 * allowances above add up with a rounding boundary on both sides (a table error of 0.25 level on a
 * nearly opaque sample plus 0.5 level of early termination plus the two roundings), and where
 * bisection keeps a different end of an interval of 1e-4·step on a steep, highly shininess-weighted
 * highlight.</li>
 * <li>No pixel may differ by more than 2: the sample positions are the same, so a larger difference
 * means a different sample, classification or shading, i.e. a bug on one side.</li>
 * <li>Mean channel difference below 0.1 level: a systematic bias (a wrong correction exponent, a
 * half-pixel shift) moves the mean long before single pixels leave the 1-level band.</li>
 * </ul>
 * Runs only once the production renderer is built (on main it is still a stub: the test is skipped).
 */
class RendererVsReferenceTest {
    static final double AT_2_FRACTION = 0.002;
    static final double MEAN_LIMIT = 0.1;
    private static final List<String> SUMMARY = new ArrayList<>();

    private static final Color3 BACKGROUND = new Color3(0.1, 0.15, 0.2);
    private static final Mode[] MODES = Mode.values();

    /** One volume to compare on, with its view and the settings its scenes use. */
    private record Case(String name, Volume volume, double[] sceneSpacing, View view, int side, Double step,
                        boolean allShadings) {
    }

    private static List<Case> syntheticCases() {
        Volume aniso = ReferenceVolumes.anisotropic();
        return List.of(
                new Case("smooth20", ReferenceVolumes.randomSmooth(20, 42), null, new View(35, 25, 10, 1.2, 0.4, -0.3),
                        48, 0.8, true),
                new Case("sphere20", ReferenceVolumes.sphere(20), null, View.DEFAULT, 48, null, false),
                new Case("ramp16", ReferenceVolumes.ramp(16), null, new View(90, 0, 0, 1, 0, 0), 48, 1.7, false),
                new Case("tiny2", ReferenceVolumes.tiny(), null, new View(20, -30, 0, 1, 0, 0), 48, 0.25, false),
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

    private static boolean productionAvailable() {
        Volume v = ReferenceVolumes.tiny();
        try {
            new RaycastRenderer(v).render(Scene.builder(Path.of("probe")).image(2, 2).build(), options());
            return true;
        } catch (UnsupportedOperationException e) {
            return false;
        }
    }

    private static RenderOptions options() {
        return RenderOptions.full().withThreads(2); // early termination on, as the application renders
    }

    @TestFactory
    Stream<DynamicNode> syntheticVolumes() {
        Assumptions.assumeTrue(productionAvailable(), "the production ray caster is not built yet");
        return syntheticCases().stream().map(RendererVsReferenceTest::container);
    }

    @TestFactory
    Stream<DynamicNode> realVolumes() throws IOException {
        Assumptions.assumeTrue(productionAvailable(), "the production ray caster is not built yet");
        Assumptions.assumeTrue(Files.isDirectory(ReferenceVolumes.realDatasets()), "../shared/datasets/real is absent");
        return realCases().stream().map(RendererVsReferenceTest::container);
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

    static void compare(String label, Volume volume, Scene scene) {
        int[] production = new RaycastRenderer(volume).render(scene, options());
        ReferenceImage reference = ReferenceRenderer.render(volume, scene);
        ReferenceComparison result = ReferenceComparison.of(label, production, reference);
        synchronized (SUMMARY) {
            SUMMARY.add(result.summary());
        }
        int budget = Math.max(1, (int) Math.floor(AT_2_FRACTION * result.pixels()));
        result.assertWithin(budget, 0, MEAN_LIMIT);
    }

    /** The scenes of one case: every mode × filter, shading models all (allShadings) or in rotation. */
    private static List<Scene> scenes(Case c) {
        Volume v = c.sceneSpacing == null ? c.volume : c.volume.withSpacing(c.sceneSpacing);
        double min = v.min();
        double max = v.max();
        double g = v.gradients().maxMagnitude();
        double mid = (min + max) / 2;
        double range = max - min;
        TransferFunction tf = new TransferFunction(List.of(
                new ControlPoint(min + 0.2 * range, Color3.BLACK, 0),
                new ControlPoint(min + 0.45 * range, new Color3(0.9, 0.5, 0.2), 0.15),
                new ControlPoint(min + 0.7 * range, new Color3(0.3, 0.8, 1.0), 0.5),
                new ControlPoint(max, Color3.WHITE, 0.9)));
        Scene.Builder base = Scene.builder(Path.of(c.name)).image(c.side, c.side).view(c.view).background(BACKGROUND)
                .step(c.step).transferFunction(tf)
                .iso(new IsoSettings(min + 0.55 * range, new Color3(1, 0.85, 0.6), true))
                .levoy(new LevoySettings(mid, 1.5, 0.6, new Color3(0.95, 0.9, 0.7)))
                .kniss(new KnissSettings(mid, range / 4, 0.05 * g, 0.9 * g, 0.5, new Color3(0.6, 0.9, 0.95)));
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
                                    .iso(new IsoSettings(min + 0.55 * range, new Color3(1, 0.85, 0.6), false)).build());
                        }
                    }
                }
            }
        }
        assertTrue(scenes.size() >= 28);
        return scenes;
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
