package volvis.bench;

import java.util.Locale;

/** One measured row of the bench: the setting, its frame time and its error against the reference. */
public record BenchRow(String scene, String mode, BenchSetting setting, int threads, int width, int height,
                       FrameTiming timing, long nominalSamples, ImageError error, IsoNormalProbe.NormalError normals,
                       double probeDiff, String reference) {

    public static final String HEADER = "scene,mode,family,filter,step_voxels,block,early_termination,bisection,"
            + "threads,width,height,repeats,time_median_ms,time_min_ms,time_max_ms,nominal_samples,msamples_per_s,"
            + "err_mean,err_max,err_rms,psnr_db,normal_mean_deg,normal_p95_deg,normal_max_deg,normal_compared_px,"
            + "normal_layer_mismatch_px,normal_cut_face_px,probe_vs_frame_mean,reference";

    /** Nominal samples (SCENE.md's count without early termination, divided by block²) per second, in millions. */
    public double megaSamplesPerSecond() {
        return nominalSamples / (double) (setting.block() * setting.block()) / (timing.medianMs() * 1e3);
    }

    public String csv() {
        BenchSetting s = setting;
        return String.join(",", scene, mode, s.family(), s.filter().key(), num(s.stepVoxels()), Integer.toString(s.block()),
                s.earlyTerminationText(), Boolean.toString(s.bisection()), Integer.toString(threads),
                Integer.toString(width), Integer.toString(height), Integer.toString(timing.repeats()),
                num(timing.medianMs()), num(timing.minMs()), num(timing.maxMs()), Long.toString(nominalSamples),
                num(megaSamplesPerSecond()), num(error.meanAbs()), num(error.max()), num(error.rms()), num(error.psnr()),
                normals == null ? "" : num(normals.meanDegrees()), normals == null ? "" : num(normals.p95Degrees()),
                normals == null ? "" : num(normals.maxDegrees()), normals == null ? "" : Integer.toString(normals.compared()),
                normals == null ? "" : Integer.toString(normals.layerMismatches()),
                normals == null ? "" : Integer.toString(normals.cutFacePixels()),
                Double.isNaN(probeDiff) ? "" : num(probeDiff), reference.replace(',', ';'));
    }

    static String num(double d) {
        if (Double.isInfinite(d)) {
            return d > 0 ? "inf" : "-inf";
        }
        if (Double.isNaN(d)) {
            return "";
        }
        return String.format(Locale.ROOT, "%.4g", d);
    }
}
