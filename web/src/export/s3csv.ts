/**
 * CSV of the sampled S³ curves of every parameter set: per sample the parameter t, the unit
 * quaternion q(t) = (w, x, y, z), its projected point in R³ (the view's projection after its 4D
 * rotation) and the angular velocity ω(t) = q(t)⁻¹ q′(t) with |ω|.
 *
 * The convention is the core's (`SphereCurve::angular_velocity`, thesis 3.3): q′ = q ω with ω
 * pure, so ω is in the body frame (right multiplication) and is half the body's angular
 * velocity: a body turned by v ↦ q v q⁻¹ spins at 2|ω| per unit t. q′ is the derivative in the
 * curve's own parameter (spline: the chord-length parameter u ∈ [0, t_m]). The first line of
 * the file states this; the second names the columns.
 */
import type { PlaneAngles, S3Api, S3CurveSpec } from '../core/s3api';
import { S3_SET_NAMES, type S3State } from '../state/s3';

/** What the CSV needs of one parameter set's sampler. */
export interface S3SampledSet {
  /** Sampled quaternions, wxyz (f64), at t_k = t0 + (t1 − t0) k/(n − 1). */
  quats: ArrayLike<number>;
  /** The domain [t0, t1] (spline: the first and last knot). */
  domain: [number, number];
}

export const S3_CSV_CONVENTION =
  '# Shape Splines S3 samples. t: curve parameter (spline: chord-length u in [0, t_m]); w,x,y,z: unit quaternion q(t), scalar first; ' +
  'px,py,pz: q(t) projected to R3 by PROJECTION after the 4D rotation ROTATION (empty at the projection pole); ' +
  'omega = q^-1 dq/dt = (0, omega_x, omega_y, omega_z): body-frame angular velocity per unit t, halved (a body turned by q(t) spins at 2|omega|); omega_norm = |omega|.';
export const S3_CSV_COLUMNS = 'set,sample,t,w,x,y,z,px,py,pz,omega_x,omega_y,omega_z,omega_norm';

/** The curve of parameter set `i` of `s`, as the S³ API takes it. */
export function curveSpec(s: S3State, i: number): S3CurveSpec {
  const params = s.sets[i]!.params;
  if (s.kind === 'bezier') return { kind: 'bezier', points: s.points, lambdas: params[0]! };
  if (s.kind === 'cumulative') return { kind: 'cumulative', points: s.points, lambda: params[0]![0]!, mu: params[0]![1]! };
  return { kind: 'spline', points: s.points, lambdas: params, tangentScale: s.tangentScale };
}

/** The sample parameters t_k exactly as the sampler takes them (the last one is t1 itself). */
export function sampleTimes(n: number, [t0, t1]: [number, number]): Float64Array {
  const ts = new Float64Array(n);
  for (let k = 0; k < n; k++) ts[k] = k + 1 === n ? t1 : t0 + (t1 - t0) * (k / (n - 1));
  return ts;
}

/**
 * The CSV of every set in `sets` (undefined: a set whose curve is undefined, left out; the
 * quaternion arrays may be wasm views, read before anything else). ω is
 * evaluated by the core at the samplers' own parameters; the projected points by the core's
 * projection (f64).
 */
export function s3SamplesCsv(s: S3State, sets: readonly (S3SampledSet | undefined)[], api: S3Api): string {
  const radians = s.rotation.map((d) => (d * Math.PI) / 180) as unknown as PlaneAngles;
  const rotation = api.rotation(radians);
  const head = S3_CSV_CONVENTION.replace('PROJECTION', s.projection).replace('ROTATION', `${s.rotation.join(' ')} deg in wx wy wz xy xz yz`);
  const rows = [head, S3_CSV_COLUMNS];
  // Copied before any core call: those may grow wasm memory and detach the samplers' views.
  const copies = sets.map((set) => set && { quats: Float64Array.from(set.quats), domain: set.domain });
  copies.forEach((set, i) => {
    if (!set) return;
    const quats = set.quats;
    const n = quats.length / 4;
    if (n < 2) return;
    const ts = sampleTimes(n, set.domain);
    const omega = api.angularVelocity(curveSpec(s, i), ts);
    const projected = projectEach(api, quats, s, rotation);
    for (let k = 0; k < n; k++) {
      const q = quats.subarray(4 * k, 4 * k + 4);
      const o = omega.subarray(3 * k, 3 * k + 3);
      const p = projected[k];
      rows.push([S3_SET_NAMES[i], k, ts[k], q[0], q[1], q[2], q[3], p?.[0] ?? '', p?.[1] ?? '', p?.[2] ?? '', o[0], o[1], o[2], Math.hypot(o[0]!, o[1]!, o[2]!)].join(','));
    }
  });
  return `${rows.join('\n')}\n`;
}

/** Projected points per quaternion (undefined at the projection pole). */
function projectEach(api: S3Api, quats: Float64Array, s: S3State, rotation: ReturnType<S3Api['rotation']>): (number[] | undefined)[] {
  const n = quats.length / 4;
  try {
    const all = api.project(quats, s.projection, rotation);
    return Array.from({ length: n }, (_, k) => [all[3 * k]!, all[3 * k + 1]!, all[3 * k + 2]!]);
  } catch {
    // Some sample is at the pole: one by one, leaving that one empty.
    return Array.from({ length: n }, (_, k) => {
      try {
        return Array.from(api.project(quats.subarray(4 * k, 4 * k + 4), s.projection, rotation));
      } catch {
        return undefined;
      }
    });
  }
}

/** Parses the CSV written by `s3SamplesCsv`: per set letter its rows of numbers (columns as in S3_CSV_COLUMNS after `set`; empty cells NaN). */
export function parseS3Csv(text: string): Map<string, number[][]> {
  const out = new Map<string, number[][]>();
  for (const line of text.trim().split('\n')) {
    if (line.startsWith('#') || line === S3_CSV_COLUMNS) continue;
    const f = line.split(',');
    const rows = out.get(f[0]!) ?? [];
    rows.push(f.slice(1).map((x) => (x === '' ? NaN : Number(x))));
    out.set(f[0]!, rows);
  }
  return out;
}
