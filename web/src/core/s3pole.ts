/**
 * The stereographic projection from a chosen pole P (`stereo-pole`) in terms of what the
 * core projects: `stereo-neg` after the 4D rotation p ↦ l p r followed by the rotation that
 * sends the rotated pole to −1. With P̂ = P/|P| and q = l P̂ r that is
 *
 *   p ↦ (−q̄ l) p r,
 *
 * the formula of `Rotation4::with_pole` (wasm/src/sphere/projection.rs, where its properties
 * are tested: P ↦ −1, −P ↦ 1, continuous in P, the identity for P = −1). P is in the curve's
 * own coordinates, so it stays at infinity (and −P at the origin) whatever the 4D rotation.
 * Composed here rather than in wasm: four quaternion products once per view change, and the
 * S³ module stays within its size budget (docs/PERFORMANCE.md).
 */
import { qmul as mul, type Q } from './quat';
import type { ProjectionId } from './s3api';

/** The projections the core knows (`stereo-pole` is `stereo-neg` after a rotation). */
export type CoreProjection = Exclude<ProjectionId, 'stereo-pole'>;

/** The default pole, −1 (with it `stereo-pole` is `stereo-neg`). */
export const MINUS_ONE: Q = [-1, 0, 0, 0];
const IDENTITY: readonly number[] = [1, 0, 0, 0, 1, 0, 0, 0];

/** The error the core would throw for a pole that is not a direction (`zero-norm` / `not-finite`). */
function poleError(pole: readonly number[]): Error {
  const finite = pole.length === 4 && pole.every(Number.isFinite);
  const e = new Error(finite ? 'the projection pole has norm 0: it is not a point of S³' : 'the projection pole must be 4 finite numbers (w, x, y, z)');
  return Object.assign(e, { name: 'CurveError', code: finite ? 'zero-norm' : 'not-finite', what: 'projection pole' });
}

/**
 * `rotation` (l then r, 8 values; none = identity) followed by the rotation sending the image
 * of `pole` to −1: 8 values, l then r. Throws a CurveError for a zero or non-finite pole.
 */
export function poleRotation(rotation: ArrayLike<number>, pole: readonly number[]): Float64Array {
  const r = rotation.length === 8 ? rotation : IDENTITY;
  const n = Math.hypot(pole[0] ?? NaN, pole[1] ?? NaN, pole[2] ?? NaN, pole[3] ?? NaN);
  if (pole.length !== 4 || !Number.isFinite(n) || n === 0) throw poleError(pole);
  const p: Q = [pole[0]! / n, pole[1]! / n, pole[2]! / n, pole[3]! / n];
  const l: Q = [r[0]!, r[1]!, r[2]!, r[3]!];
  const right: Q = [r[4]!, r[5]!, r[6]!, r[7]!];
  const q = mul(mul(l, p), right);
  const left = mul([-q[0], q[1], q[2], q[3]], l); // −q̄ l
  return Float64Array.from([...left, ...right]);
}

/**
 * What the core projects to show `projection` after `rotation` (8 values l then r, or none):
 * its projection id and rotation (see `poleRotation`).
 */
export function coreView(projection: ProjectionId, rotation: Float64Array, pole: readonly number[] = MINUS_ONE): { projection: CoreProjection; rotation: Float64Array } {
  if (projection !== 'stereo-pole') return { projection, rotation };
  return { projection: 'stereo-neg', rotation: poleRotation(rotation, pole) };
}
