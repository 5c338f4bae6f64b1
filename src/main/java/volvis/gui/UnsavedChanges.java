package volvis.gui;

import volvis.scene.Scene;

/**
 * Whether the scene shown differs from the one last saved or opened. The image size follows the window and
 * is not a change the user would save.
 */
public final class UnsavedChanges {
    private Scene reference;

    /** The scene just saved or opened: from here on nothing is modified. */
    public void markSaved(Scene s) {
        reference = comparable(s);
    }

    public boolean isModified(Scene current) {
        return current != null && reference != null && !comparable(current).equals(reference);
    }

    private static Scene comparable(Scene s) {
        return s == null ? null : s.toBuilder().image(1, 1).build();
    }
}
