package volvis.render;

/**
 * The order in which compositing modes accumulate their samples; both give the same image within 1/255
 * (SCENE.md). The application uses {@link #FRONT_TO_BACK}, which can stop a ray early.
 */
public enum CompositingOrder {
    /** C += (1 − A)·α·c, A += (1 − A)·α from the entry point, with early ray termination. */
    FRONT_TO_BACK,
    /** The skeleton's C'ᵢ = αᵢ·Cᵢ + (1 − αᵢ)·C'ᵢ₋₁ from the exit point, starting with the background. */
    BACK_TO_FRONT
}
