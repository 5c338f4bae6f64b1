package volvis.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.plot.CombinedRangeXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.TextTitle;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import volvis.volume.Filter;

/**
 * One PNG per scene: mean error (8-bit units, log) against median frame time (ms, log), one panel
 * per filter sharing the error axis, one series per setting family, and the scene's Pareto front
 * over all filters drawn in every panel so the panels compare at a glance.
 */
public final class BenchPlots {
    /** Error values are floored here so that a perfect frame still shows on the log axis. */
    static final double ERROR_FLOOR = 0.01;
    private static final Color[] FAMILY_COLORS = {new Color(31, 119, 180), new Color(255, 127, 14),
        new Color(44, 160, 44), new Color(148, 103, 189)};
    private static final List<String> FAMILIES = List.of(BenchSetting.STEP, BenchSetting.BLOCK,
            BenchSetting.EARLY_TERMINATION, BenchSetting.NO_BISECTION);

    private BenchPlots() {
    }

    /** Writes {@code dir/plot-SCENE.png} for every scene; returns the file names in scene order. */
    public static List<String> write(List<BenchRow> rows, Path dir) throws IOException {
        System.setProperty("java.awt.headless", "true");
        Map<String, List<BenchRow>> byScene = new LinkedHashMap<>();
        for (BenchRow r : rows) {
            byScene.computeIfAbsent(r.scene(), k -> new ArrayList<>()).add(r);
        }
        List<String> names = new ArrayList<>();
        for (Map.Entry<String, List<BenchRow>> e : byScene.entrySet()) {
            String name = "plot-" + e.getKey() + ".png";
            JFreeChart chart = chart(e.getKey(), e.getValue());
            ChartUtils.saveChartAsPNG(dir.resolve(name).toFile(), chart, 1100, 340);
            names.add(name);
        }
        return names;
    }

    private static JFreeChart chart(String scene, List<BenchRow> rows) {
        LogAxis errorAxis = new LogAxis("mean |error| (8-bit units)");
        errorAxis.setSmallestValue(ERROR_FLOOR);
        CombinedRangeXYPlot combined = new CombinedRangeXYPlot(errorAxis);
        combined.setGap(8);
        List<BenchRow> front = Pareto.front(rows);
        for (Filter f : Filter.values()) {
            XYSeriesCollection data = new XYSeriesCollection();
            XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, true);
            int index = 0;
            for (int i = 0; i < FAMILIES.size(); i++) {
                XYSeries series = new XYSeries(FAMILIES.get(i), false);
                for (BenchRow r : rows) {
                    if (r.setting().filter() == f && r.setting().family().equals(FAMILIES.get(i))) {
                        series.add(r.timing().medianMs(), Math.max(ERROR_FLOOR, r.error().meanAbs()));
                    }
                }
                if (series.getItemCount() > 0) {
                    data.addSeries(series);
                    renderer.setSeriesPaint(index, FAMILY_COLORS[i]);
                    renderer.setSeriesLinesVisible(index, FAMILIES.get(i).equals(BenchSetting.STEP)
                            || FAMILIES.get(i).equals(BenchSetting.NO_BISECTION));
                    index++;
                }
            }
            XYSeries pareto = new XYSeries("Pareto front (all filters)", false);
            for (BenchRow r : front) {
                pareto.add(r.timing().medianMs(), Math.max(ERROR_FLOOR, r.error().meanAbs()));
            }
            data.addSeries(pareto);
            renderer.setSeriesPaint(index, Color.BLACK);
            renderer.setSeriesStroke(index, new BasicStroke(1.2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1,
                    new float[] {4, 3}, 0));
            renderer.setSeriesShapesVisible(index, false);
            LogAxis timeAxis = new LogAxis(f.key() + ": median ms / frame");
            timeAxis.setLabelFont(timeAxis.getLabelFont().deriveFont(Font.BOLD));
            XYPlot plot = new XYPlot(data, timeAxis, null, renderer);
            plot.setBackgroundPaint(Color.WHITE);
            plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
            plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
            combined.add(plot, 1);
        }
        LegendItemCollection legend = new LegendItemCollection();
        for (int i = 0; i < FAMILIES.size(); i++) {
            String family = FAMILIES.get(i);
            if (rows.stream().anyMatch(r -> r.setting().family().equals(family))) {
                legend.add(new LegendItem(family, FAMILY_COLORS[i]));
            }
        }
        legend.add(new LegendItem("Pareto front (all filters)", Color.BLACK));
        combined.setFixedLegendItems(legend);
        JFreeChart chart = new JFreeChart(null, JFreeChart.DEFAULT_TITLE_FONT, combined, true);
        chart.addSubtitle(new TextTitle(scene + ": error against time (lower left is better; dashed: Pareto front)"));
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }
}
