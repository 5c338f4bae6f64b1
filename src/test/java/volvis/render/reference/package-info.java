/**
 * The test oracle: an independent, brute-force implementation of SCENE.md, written from the contract
 * and not from the production renderer, in plain double-precision per-pixel code (every sample, no
 * early termination, no tables, no acceleration).
 *
 * <ul>
 * <li>{@link volvis.render.reference.ScalarField}: what a ray samples, value and gradient at a physical
 * point. {@link volvis.render.reference.ReferenceVoxelField} is a voxel grid through the reference's own
 * filters ({@link volvis.render.reference.ReferenceFilters}) and gradients; {@link
 * volvis.render.reference.AnalyticField} is an analytic function on a box, for ground truth.</li>
 * <li>{@link volvis.render.reference.ReferenceRenderer}: every mode and shading model; by default the
 * samples lie exactly where SCENE.md puts them (for pixel comparisons with production), and
 * {@code render(scene, step)} / {@code renderFiner(scene, m)} take a finer step, opacity corrected.</li>
 * <li>{@link volvis.render.reference.ReferenceCamera}, {@link volvis.render.reference.ReferenceBox},
 * {@link volvis.render.reference.ReferenceShading}, {@link volvis.render.reference.ReferenceClassifiers}:
 * the pieces, each checked against closed forms by the tests beside them.</li>
 * <li>{@link volvis.render.reference.ReferenceComparison}: per-pixel 8-bit differences to production
 * output, with a readable report of the worst pixels.</li>
 * </ul>
 */
package volvis.render.reference;
