package volvis.gui;

import java.util.EnumSet;
import java.util.Set;
import volvis.scene.Mode;
import volvis.scene.Scene;
import volvis.scene.Shading;
import volvis.scene.ShadingModel;
import volvis.volume.Volume;

/**
 * What a mode opens with when the user picks it: the surface modes (isosurface, Levoy) the first time they are
 * picked for a volume come shaded (Phong with the scene's ka, kd, ks, shininess) when the scene is unshaded,
 * since unshaded they are a flat silhouette. Later picks keep what the user set. Event thread only.
 */
final class ModeOpening {
    private static final Set<Mode> SHADED_ON_OPENING = EnumSet.of(Mode.ISOSURFACE, Mode.LEVOY);

    private final Set<Mode> opened = EnumSet.noneOf(Mode.class);
    private Volume openedFor;

    /** {@code scene} switched to {@code mode}, as the user opens it on {@code volume} (the loaded volume). */
    Scene open(Scene scene, Mode mode, Volume volume) {
        if (volume != openedFor) {
            opened.clear();
            openedFor = volume;
        }
        Scene.Builder b = scene.toBuilder().mode(mode);
        Shading sh = scene.shading();
        if (opened.add(mode) && SHADED_ON_OPENING.contains(mode) && sh.model() == ShadingModel.NONE) {
            b.shading(new Shading(ShadingModel.PHONG, sh.ka(), sh.kd(), sh.ks(), sh.shininess()));
        }
        return b.build();
    }
}
