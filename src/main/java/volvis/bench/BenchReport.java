package volvis.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import volvis.volume.Filter;

/** Writes a bench result as DIR/speed-vs-error.csv and DIR/speed-vs-error.md (with the plots beside them). */
public final class BenchReport {
    private BenchReport() {
    }

    public static void write(SpeedVsError.Result result, Path dir, List<String> plots) throws IOException {
        Files.createDirectories(dir);
        List<String> csv = new ArrayList<>();
        csv.add(BenchRow.HEADER);
        for (BenchRow r : result.rows()) {
            csv.add(r.csv());
        }
        Files.write(dir.resolve("speed-vs-error.csv"), csv, StandardCharsets.UTF_8);
        Files.writeString(dir.resolve("speed-vs-error.md"), markdown(result, plots), StandardCharsets.UTF_8);
    }

    static String markdown(SpeedVsError.Result result, List<String> plots) {
        StringBuilder md = new StringBuilder();
        BenchPlan plan = result.plan();
        MachineInfo m = result.machine();
        md.append("# Speed against error (").append(plan.name()).append(" matrix)\n\n");
        md.append(String.format(Locale.ROOT, "Machine: %d cores, %s; Java %s; %s. Render threads: %d. "
                + "Whole run: %.0f s.%n%n", m.cores(), m.cpuModel(), m.java(), m.os(), result.threads(), result.seconds()));
        md.append(String.format(Locale.ROOT, "Images %d×%d. Time: median of %d–%d timed frames (stopping after %.0f ms "
                + "of frames), after a warm-up of every filter; min and max in the CSV. Error: mean, max and RMS of "
                + "|frame − reference| over all pixels and the three channels, in 8-bit units, and PSNR. "
                + "Marschner–Lobb against the analytic field sampled along each ray every %s voxel (no grid); "
                + "real data against tricubic at step %s voxel without early termination, rendered once and cached. "
                + "Steps are in voxels of the smallest spacing; ET is the early-termination threshold "
                + "(the step rows use SCENE.md's 1 − 1/512). Msamples/s counts SCENE.md's nominal samples "
                + "(floor(L/step) + 1 per ray, divided by block²), so early termination and skipping show as a higher rate.%n%n",
                plan.side(), plan.side(), plan.minRepeats(), plan.maxRepeats(), plan.budgetMillis(),
                BenchSetting.trim(plan.truthStepVoxels()), BenchSetting.trim(plan.referenceStepVoxels())));
        md.append("## Raw sampling speed (one thread)\n\n");
        md.append("Volume: ").append(result.throughputVolume()).append(", positions along random rays 0.5 voxel apart, "
                + "median of " + SamplerThroughput.RUNS + " runs after " + SamplerThroughput.WARMUPS + " warm-ups.\n\n");
        md.append("| filter | ns/sample | Msamples/s per thread | best whole-frame Msamples/s (").append(result.threads())
                .append(" threads, step rows, block 1) |\n|---|---|---|---|\n");
        for (Filter f : Filter.values()) {
            double ns = result.nanosPerSample().get(f);
            double bestFrame = result.rows().stream().filter(r -> r.setting().filter() == f
                    && r.setting().family().equals(BenchSetting.STEP) && !r.mode().equals("isosurface"))
                    .mapToDouble(BenchRow::megaSamplesPerSecond).max().orElse(Double.NaN);
            md.append(String.format(Locale.ROOT, "| %s | %.2f | %.1f | %.1f |%n", f.key(), ns, 1e3 / ns, bestFrame));
        }
        if (!result.selfChecks().isEmpty()) {
            md.append("\n## Ground truth against itself\n\n| scene | image | steps (voxel) | mean | max | PSNR |\n|---|---|---|---|---|---|\n");
            for (SpeedVsError.SelfCheck c : result.selfChecks()) {
                md.append(String.format(Locale.ROOT, "| %s | %d² | %s vs %s | %.4f | %.2f | %.1f |%n", c.scene(), c.side(),
                        BenchSetting.trim(c.stepVoxels()), BenchSetting.trim(c.halfStepVoxels()), c.error().meanAbs(),
                        c.error().max(), c.error().psnr()));
            }
        }
        Map<String, List<BenchRow>> byScene = new LinkedHashMap<>();
        for (BenchRow r : result.rows()) {
            byScene.computeIfAbsent(r.scene(), k -> new ArrayList<>()).add(r);
        }
        for (Map.Entry<String, List<BenchRow>> e : byScene.entrySet()) {
            List<BenchRow> rows = e.getValue();
            md.append("\n## ").append(e.getKey()).append(" (").append(rows.get(0).mode()).append(")\n\n");
            md.append("Reference: ").append(rows.get(0).reference()).append(".\n\n");
            String plot = "plot-" + e.getKey() + ".png";
            if (plots.contains(plot)) {
                md.append("![").append(e.getKey()).append("](").append(plot).append(")\n\n");
            }
            List<BenchRow> front = Pareto.front(rows);
            md.append("Pareto front: ");
            for (int i = 0; i < front.size(); i++) {
                BenchRow r = front.get(i);
                md.append(i > 0 ? "; " : "").append(String.format(Locale.ROOT, "%s (%.0f ms, %.2f)", r.setting().label(),
                        r.timing().medianMs(), r.error().meanAbs()));
            }
            boolean iso = rows.stream().anyMatch(r -> r.normals() != null);
            md.append("\n\n| setting | ms median | Msamples/s | mean | max | RMS | PSNR dB |")
                    .append(iso ? " normal mean° | p95° | max° | probe Δ |" : "").append('\n');
            md.append("|---|---|---|---|---|---|---|").append(iso ? "---|---|---|---|" : "").append('\n');
            for (BenchRow r : rows) {
                md.append(String.format(Locale.ROOT, "| %s%s | %.1f | %.1f | %.3f | %.0f | %.3f | %.1f |", r.setting().label(),
                        front.contains(r) ? " ★" : "", r.timing().medianMs(), r.megaSamplesPerSecond(), r.error().meanAbs(),
                        r.error().max(), r.error().rms(), r.error().psnr()));
                if (iso) {
                    md.append(r.normals() == null ? " | | | |" : String.format(Locale.ROOT, " %.1f | %.1f | %.1f | %.3f |",
                            r.normals().meanDegrees(), r.normals().p95Degrees(), r.normals().maxDegrees(), r.probeDiff()));
                }
                md.append('\n');
            }
        }
        md.append("\n★: on the Pareto front (no other setting is both faster and more accurate).\n");
        return md.toString();
    }
}
