package volvis.fuzz;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Runs the command line as a real {@code java} process and follows its peak resident memory (VmHWM in
 * /proc/PID/status, polled while it runs).
 *
 * @param status  the exit status, or -1 when it was killed at the time limit
 * @param peakKb  the largest VmHWM seen, in KiB (0 where /proc is not available)
 */
record PeakRss(int status, long peakKb, String err, long millis) {

    static PeakRss run(List<String> args, Path dir, long timeoutSeconds) throws IOException, InterruptedException {
        return run(List.of(), args, dir, timeoutSeconds);
    }

    /** As {@link #run(List, Path, long)} with options for the JVM (such as {@code -Xmx256m}). */
    static PeakRss run(List<String> jvmOptions, List<String> args, Path dir, long timeoutSeconds)
            throws IOException, InterruptedException {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.addAll(jvmOptions);
        command.addAll(List.of("-cp", classPath(), "volvis.cli.Main"));
        command.addAll(args);
        Path errFile = dir.resolve("stderr.txt");
        Process p = new ProcessBuilder(command).directory(dir.toFile()).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(errFile.toFile()).start();
        Path status = Path.of("/proc", Long.toString(p.pid()), "status");
        long start = System.nanoTime();
        long deadline = start + TimeUnit.SECONDS.toNanos(timeoutSeconds);
        long peak = 0;
        while (p.isAlive() && System.nanoTime() < deadline) {
            peak = Math.max(peak, vmHwm(status));
            p.waitFor(10, TimeUnit.MILLISECONDS);
        }
        int exit;
        if (p.isAlive()) {
            peak = Math.max(peak, vmHwm(status));
            p.destroyForcibly().waitFor();
            exit = -1;
        } else {
            exit = p.exitValue();
        }
        long millis = (System.nanoTime() - start) / 1_000_000;
        return new PeakRss(exit, peak, Files.readString(errFile), millis);
    }

    /** The test class path (surefire sets java.class.path to it), else target/classes and target/lib. */
    private static String classPath() {
        String cp = System.getProperty("java.class.path", "");
        if (cp.contains("classes")) {
            return cp;
        }
        String base = System.getProperty("basedir", ".");
        return String.join(File.pathSeparator, base + "/target/classes", base + "/target/lib/*");
    }

    private static long vmHwm(Path status) {
        try {
            for (String line : Files.readAllLines(status)) {
                if (line.startsWith("VmHWM:")) {
                    return Long.parseLong(line.replaceAll("[^0-9]", ""));
                }
            }
        } catch (IOException | RuntimeException e) {
            // the process ended between the check and the read
        }
        return 0;
    }
}
