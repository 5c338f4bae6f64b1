package volvis.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

class ArgsTest {
    private static Args parse(String... tokens) {
        return Args.parse(List.of(tokens), Set.of("--threads", "--output", "--dims"), Set.of("--json"),
                Map.of("-o", "--output"), "test USAGE");
    }

    @Test
    void separatesPositionalsValuesAndFlags() {
        Args a = parse("scene.json", "-o", "out.png", "--threads=3", "--json");
        assertEquals(List.of("scene.json"), a.positionals());
        assertEquals("out.png", a.value("--output"));
        assertEquals(3, a.intValue("--threads", 1, 1));
        assertTrue(a.has("--json"));
        assertFalse(a.has("--dims"));
        assertNull(a.value("--dims"));
    }

    @Test
    void aLoneDashIsAPositional() {
        assertEquals(List.of("-"), parse("-").positionals());
    }

    @Test
    void rejectsUndeclaredMissingAndRepeatedOptions() {
        UsageException unknown = assertThrows(UsageException.class, () -> parse("--thread", "3"));
        assertTrue(unknown.getMessage().contains("--thread"), unknown.getMessage());
        assertEquals("test USAGE", unknown.usage());
        assertThrows(UsageException.class, () -> parse("--threads"));
        assertThrows(UsageException.class, () -> parse("--threads", "1", "--threads", "2"));
        assertThrows(UsageException.class, () -> parse("--json=yes"));
    }

    @Test
    void integersAreCheckedAgainstTheirMinimum() {
        assertEquals(7, parse().intValue("--threads", 7, 1));
        assertThrows(UsageException.class, () -> parse("--threads", "0").intValue("--threads", 1, 1));
        assertThrows(UsageException.class, () -> parse("--threads", "two").intValue("--threads", 1, 1));
        assertThrows(UsageException.class, () -> parse("--threads", "99999999999").intValue("--threads", 1, 1));
    }

    @Test
    void dimsAcceptCommasOrTimes() {
        assertArrayEquals(new int[] {64, 32, 7}, parse("--dims", "64,32,7").dimsValue("--dims"));
        assertArrayEquals(new int[] {5, 6, 7}, parse("--dims", "5x6x7").dimsValue("--dims"));
        for (String bad : new String[] {"1,2", "1,2,3,4", "a,b,c", "4,0,4", "4,-1,4", ""}) {
            assertThrows(UsageException.class, () -> parse("--dims", bad).dimsValue("--dims"), bad);
        }
    }

    @Test
    void onePositionalExactly() {
        assertThrows(UsageException.class, () -> parse().onlyPositional("FILE"));
        assertThrows(UsageException.class, () -> parse("a", "b").onlyPositional("FILE"));
        assertEquals("a", parse("a").onlyPositional("FILE"));
    }
}
