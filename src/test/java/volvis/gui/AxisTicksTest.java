package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;

class AxisTicksTest {
    @Test
    void ticksAreRoundValuesInsideTheRange() {
        assertEquals(List.of(0.0, 1000.0, 2000.0, 3000.0, 4000.0), AxisTicks.ticks(0, 4095, 5));
        assertEquals(List.of(0.0, 0.5, 1.0), AxisTicks.ticks(0, 1, 2));
        assertEquals(List.of(-20.0, 0.0, 20.0), AxisTicks.ticks(-25, 25, 3));
        assertEquals(List.of(200.0, 400.0), AxisTicks.ticks(150, 499, 2));
        assertEquals(List.of(7.0), AxisTicks.ticks(7, 7, 5), "a degenerate range has its one value");
    }

    @Test
    void labelsArePlainInEveryLocale() {
        Locale before = Locale.getDefault();
        try {
            for (Locale l : new Locale[] {Locale.US, Locale.GERMANY, new Locale("hi", "IN")}) {
                Locale.setDefault(l);
                assertEquals("1351.196", AxisTicks.plain(1351.196, 3), l.toString());
                assertEquals("1351.2", AxisTicks.plain(1351.196, 1), l.toString());
                assertEquals("4000", AxisTicks.plain(4000, 2), l.toString());
                assertEquals("0.5", AxisTicks.plain(0.5000001, 3), l.toString());
                assertEquals("-0.25", AxisTicks.plain(-0.25, 2), l.toString());
                assertEquals("0", AxisTicks.plain(-0.0001, 2), l.toString());
                assertEquals("123456789", AxisTicks.plain(123456789, 0), l.toString());
            }
        } finally {
            Locale.setDefault(before);
        }
    }
}
