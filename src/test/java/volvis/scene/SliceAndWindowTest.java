package volvis.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.volume.Volume;

/** SCENE.md's {@code slice} and {@code window}: what they read as, their defaults and their checks. */
class SliceAndWindowTest {
    private static Scene parse(String json) throws SceneFormatException {
        return SceneIO.read(json.replace('\'', '"'), Path.of("/base"), "test.json");
    }

    @Test
    void absentKeysGiveTheViewPlaneAndNoWindow() throws Exception {
        Scene s = parse("{'volume': 'v.raw'}");
        assertEquals(new Slice(SliceAxis.VIEW, 0), s.slice());
        assertNull(s.window());
    }

    @Test
    void eachAxisAndPositionIsRead() throws Exception {
        for (SliceAxis a : SliceAxis.values()) {
            Scene s = parse("{'volume': 'v.raw', 'slice': {'axis': '" + a.key() + "', 'position': -7.5}}");
            assertEquals(new Slice(a, -7.5), s.slice());
        }
        assertEquals(new Slice(SliceAxis.VIEW, 4), parse("{'volume': 'v.raw', 'slice': {'position': 4}}").slice(),
                "the axis defaults to view");
        assertEquals(new Slice(SliceAxis.Y, 0), parse("{'volume': 'v.raw', 'slice': {'axis': 'y'}}").slice(),
                "the position defaults to 0");
        assertEquals(new GrayWindow(-20, 0.5),
                parse("{'volume': 'v.raw', 'window': {'level': -20, 'width': 0.5}}").window());
    }

    @Test
    void axisIndicesAreTheVolumeAxes() {
        assertEquals(-1, SliceAxis.VIEW.index());
        assertEquals(0, SliceAxis.X.index());
        assertEquals(1, SliceAxis.Y.index());
        assertEquals(2, SliceAxis.Z.index());
    }

    @Test
    void theDefaultWindowIsHalfTheMaximumWideAsTheMaximum() {
        Volume v = Volume.ofShorts("v", new int[] {2, 2, 2}, new double[] {1, 1, 1},
                new short[] {0, 10, 20, 30, 40, 50, 60, 1000});
        Scene s = Scene.builder(Path.of("v.raw")).build();
        assertEquals(new GrayWindow(500, 1000), s.effectiveWindow(v));
        assertEquals(0, s.effectiveWindow(v).low());
        assertEquals(1000, s.effectiveWindow(v).high());
        GrayWindow set = new GrayWindow(30, 20);
        assertEquals(set, s.toBuilder().window(set).build().effectiveWindow(v));
        assertEquals(new GrayWindow(0.5, 1), GrayWindow.defaultFor(0), "an all-zero volume still gets a valid window");
    }

    @Test
    void recordsRejectWhatTheReaderRejects() {
        assertThrows(IllegalArgumentException.class, () -> new GrayWindow(1, 0));
        assertThrows(IllegalArgumentException.class, () -> new GrayWindow(1, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new GrayWindow(Double.NaN, 1));
        assertThrows(IllegalArgumentException.class, () -> new GrayWindow(1, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> new Slice(SliceAxis.X, Double.NaN));
        assertThrows(NullPointerException.class, () -> new Slice(null, 0));
        assertEquals(Slice.DEFAULT, new Slice(SliceAxis.VIEW, -0.0), "-0 is the default plane");
    }

    @Test
    void scenesDifferingOnlyInSliceOrWindowAreNotEqual() {
        Scene a = Scene.builder(Path.of("v.raw")).build();
        Scene b = a.toBuilder().slice(new Slice(SliceAxis.X, 1)).build();
        Scene c = a.toBuilder().window(new GrayWindow(1, 2)).build();
        assertEquals(a, a.toBuilder().build());
        org.junit.jupiter.api.Assertions.assertNotEquals(a, b);
        org.junit.jupiter.api.Assertions.assertNotEquals(a, c);
        assertEquals(b.slice(), b.toBuilder().build().slice(), "toBuilder keeps the slice");
        assertEquals(c.window(), c.toBuilder().build().window(), "toBuilder keeps the window");
    }
}
