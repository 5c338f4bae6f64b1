package volvis.bench;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/** The rows no other row beats on both time and mean error (lower is better for both). */
final class Pareto {
    private Pareto() {
    }

    static List<BenchRow> front(List<BenchRow> rows) {
        List<BenchRow> front = new ArrayList<>();
        for (BenchRow r : rows) {
            boolean dominated = false;
            for (BenchRow o : rows) {
                if (o != r && time(o) <= time(r) && err(o) <= err(r) && (time(o) < time(r) || err(o) < err(r))) {
                    dominated = true;
                    break;
                }
            }
            if (!dominated) {
                front.add(r);
            }
        }
        front.sort(Comparator.comparingDouble(Pareto::time));
        return front;
    }

    static double time(BenchRow r) {
        return r.timing().medianMs();
    }

    static double err(BenchRow r) {
        return r.error().meanAbs();
    }
}
