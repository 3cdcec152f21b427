/**
 * The stereographic projection from a chosen pole P (`stereo-pole`) in terms of what the
 * core projects: `stereo-neg` after the 4D rotation p ↦ l p r followed by the rotation that
 * sends the rotated pole to −1, p ↦ (−q̄ l) p r with q = l P̂ r — computed by the core
 * (`Rotation4::with_pole`, wasm/src/sphere/projection.rs, where its properties are tested:
 * P ↦ −1, −P ↦ 1, continuous in P, the identity for P = −1). P is in the curve's own
 * coordinates, so it stays at infinity (and −P at the origin) whatever the 4D rotation.
 */
import type { Q } from './quat.js';
import type { ProjectionId } from './s3core.js';

/** The core's `s3PoleRotation` (of the viewer's S³ module or the library's). */
export type WithPole = (rotation: Float64Array, pole: Float64Array) => Float64Array;

/** The projections the core knows (`stereo-pole` is `stereo-neg` after a rotation). */
export type CoreProjection = Exclude<ProjectionId, 'stereo-pole'>;

/** The default pole, −1 (with it `stereo-pole` is `stereo-neg`). */
export const MINUS_ONE: Q = [-1, 0, 0, 0];
/**
 * `rotation` (l then r, 8 values; none = identity) followed by the rotation sending the image
 * of `pole` to −1: 8 values, l then r — the core's `s3PoleRotation` (`withPole`: of the viewer's
 * module or the library's). Throws a CurveError for a zero or non-finite pole.
 */
export function poleRotation(rotation: ArrayLike<number>, pole: readonly number[], withPole: WithPole): Float64Array {
  return withPole(rotation.length === 8 ? Float64Array.from(rotation) : new Float64Array(0), Float64Array.from(pole));
}

/**
 * What the core projects to show `projection` after `rotation` (8 values l then r, or none):
 * its projection id and rotation (see `poleRotation`).
 */
export function coreView(projection: ProjectionId, rotation: Float64Array, pole: readonly number[] = MINUS_ONE, withPole: WithPole): { projection: CoreProjection; rotation: Float64Array } {
  if (projection !== 'stereo-pole') return { projection, rotation };
  return { projection: 'stereo-neg', rotation: poleRotation(rotation, pole, withPole) };
}
