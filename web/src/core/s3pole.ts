/**
 * The stereographic projection from a chosen pole P (`stereo-pole`) in terms of what the
 * core projects: `stereo-neg` after the 4D rotation p ↦ l p r followed by the rotation that
 * sends the rotated pole to −1 (`Rotation4::with_pole` in wasm/src/sphere/projection.rs; the
 * facade takes P after the rotation's own values). P is in the curve's own coordinates, so
 * it stays at infinity (and −P at the origin) whatever the 4D rotation.
 */
import type { ProjectionId } from './s3api';

/** The projections the core knows (`stereo-pole` is `stereo-neg` after a rotation). */
export type CoreProjection = Exclude<ProjectionId, 'stereo-pole'>;

/** The default pole, −1 (with it `stereo-pole` is `stereo-neg`). */
export const MINUS_ONE: readonly [number, number, number, number] = [-1, 0, 0, 0];

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0];

/**
 * What the core projects to show `projection` after `rotation` (8 values l then r, or none):
 * its projection id and rotation argument (for `stereo-pole`: l, r, P; the core refuses a
 * zero or non-finite P with a CurveError).
 */
export function coreView(projection: ProjectionId, rotation: Float64Array, pole: readonly number[] = MINUS_ONE): { projection: CoreProjection; rotation: Float64Array } {
  if (projection !== 'stereo-pole') return { projection, rotation };
  const r = rotation.length === 8 ? rotation : IDENTITY;
  return { projection: 'stereo-neg', rotation: Float64Array.from([...r, ...pole.slice(0, 4)]) };
}
