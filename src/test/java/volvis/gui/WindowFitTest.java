package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import org.junit.jupiter.api.Test;

/** The split between the render view and the controls, as a function of the widths (no display needed). */
class WindowFitTest {
    private static final int GAP = WindowFit.ViewBesideControls.GAP;

    private static int[] widths(int available, int window, int view, int controls) {
        return WindowFit.ViewBesideControls.widths(available, window, view, controls);
    }

    @Test
    void aPackedWindowGivesBothTheirPreferredWidths() {
        // opening a scene of 300 px beside controls of 770: pack() makes the window exactly that wide
        assertArrayEquals(new int[] {300, 770}, widths(300 + GAP + 770, 300 + GAP + 770, 300, 770));
        assertArrayEquals(new int[] {160, 770}, widths(160 + GAP + 770, 160 + GAP + 770, 160, 770));
    }

    @Test
    void extraWidthGoesToTheView() {
        assertArrayEquals(new int[] {1300 - GAP - 400, 400}, widths(1300, 1300, 512, 400));
    }

    @Test
    void aShrinkingWindowNarrowsTheViewToHalfThenTheControls() {
        // a view that wants 800 px in 900: it keeps half, the controls get the rest
        assertArrayEquals(new int[] {450, 450 - GAP}, widths(900, 900, 800, 770));
        // a view that wants less than half keeps what it wants; the controls are narrowed to the rest
        assertArrayEquals(new int[] {300, 600 - GAP}, widths(900, 900, 300, 770));
        // half of the window, not of the part the frame's insets leave
        assertArrayEquals(new int[] {450, 440 - GAP}, widths(890, 900, 800, 770));
        // nothing left for the controls: the view keeps the room
        assertArrayEquals(new int[] {40 - GAP, 0}, widths(40, 80, 800, 770));
    }
}
