package volvis.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.cli.BenchCommand;

class SpeedVsErrorQuickTest {

    @Test
    void quickBenchWritesACompleteCsvWhoseErrorsFallWithTheStep(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int rc = BenchCommand.run(new String[] {"--quick", "--out", dir.toString(), "--cache", dir.resolve("cache").toString(),
            "--threads", "2"}, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(0, rc, err.toString(StandardCharsets.UTF_8));
        assertTrue(Files.isRegularFile(dir.resolve("speed-vs-error.md")));
        assertTrue(Files.size(dir.resolve("plot-ml-composite.png")) > 1000);
        List<String> lines = Files.readAllLines(dir.resolve("speed-vs-error.csv"));
        assertEquals(BenchRow.HEADER, lines.get(0));
        String[] header = lines.get(0).split(",");
        Map<String, Integer> col = new HashMap<>();
        for (int i = 0; i < header.length; i++) {
            col.put(header[i], i);
        }
        List<String[]> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            rows.add(line.split(",", -1));
        }
        assertTrue(rows.size() >= 30, "rows: " + rows.size());
        for (String[] r : rows) {
            assertEquals(header.length, r.length);
            assertTrue(Double.parseDouble(r[col.get("time_median_ms")]) > 0);
            double mean = Double.parseDouble(r[col.get("err_mean")]);
            assertTrue(mean >= 0 && mean < 255 && Double.parseDouble(r[col.get("err_max")]) >= mean);
            if (r[col.get("mode")].equals("isosurface") && r[col.get("block")].equals("1")) {
                assertFalse(r[col.get("normal_mean_deg")].isEmpty(), "isosurface rows report normal angles");
            }
        }
        // ML composite, trilinear, step family: coarse steps clearly worse; finer steps never worse by > 0.02
        TreeMap<Double, Double> byStep = new TreeMap<>();
        for (String[] r : rows) {
            if (r[col.get("scene")].equals("ml-composite") && r[col.get("family")].equals("step")
                    && r[col.get("filter")].equals("trilinear")) {
                byStep.put(Double.parseDouble(r[col.get("step_voxels")]), Double.parseDouble(r[col.get("err_mean")]));
            }
        }
        assertEquals(4, byStep.size());
        double previous = Double.POSITIVE_INFINITY;
        for (double e : byStep.descendingMap().values()) {
            assertTrue(e <= previous + 0.02, "error must not grow as the step shrinks: " + byStep);
            previous = e;
        }
        assertTrue(byStep.get(2.0) > byStep.get(1.0) + 0.3 && byStep.get(1.0) > byStep.get(0.5), byStep.toString());
    }

    @Test
    void badArgumentsAreReportedWithUsage() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        assertEquals(2, BenchCommand.run(new String[] {"--threads", "zero"}, System.out, e));
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("--threads needs a whole number, got 'zero'"));
        assertEquals(2, BenchCommand.run(new String[] {"--fast"}, System.out, e));
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("unknown bench option '--fast'"));
    }
}
