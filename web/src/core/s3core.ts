/**
 * The programmatic JS API for curves on S³ (unit quaternions, thesis chapter 3), mirroring the
 * wasm facade `wasm/src/js/sphere.rs` (documented in README, "S³ API"). Stable: later versions
 * only add to it.
 *
 * Conventions: a quaternion is `[w, x, y, z]` (scalar first) everywhere; inputs are normalised
 * on entry; points of S³ are not orientations (q and −q differ, no hemisphere flip, antipodal
 * neighbours throw a CurveError with code `antipodal`).
 *
 * ```ts
 * const s3 = await loadS3();
 * const c = { kind: 'bezier', points: [[1,0,0,0], [0.8,0.6,0,0], [0.6,0,0.8,0], [0,0,1,0]], lambdas: [0.5, -1, 0.25] } as const;
 * s3.evaluate(c, [0, 0.5, 1]);            // Float64Array, wxyz per t (unit)
 * s3.endTangents(c);                      // { start: q′(0), end: q′(1) } (3-8), (3-9)
 * s3.project(s3.evaluate(c, [0.5]), 'stereo-neg');   // xyz per quaternion
 * ```
 */
import type * as lib from '../../pkg/lib/shape_splines_lib.js';
import { coreView } from './s3pole.js';
import { paramSpecs, readS3Kinds, S3_KIND_ROWS } from './s3kinds.js';

export { S3_KINDS, paramSpecs } from './s3kinds.js';

/** A quaternion [w, x, y, z]. */
export type Quat = readonly [number, number, number, number];
/**
 * The id of a kind of the core's table (`wasm/src/sphere/kinds.rs`; labels, point counts and
 * parameter ranges are read from it: ./s3kinds.ts). The union names them for the typed curve
 * specs below; tests/unit/s3-kinds.test.ts checks it against the table.
 */
export type S3Kind = 'bezier' | 'spline' | 'cumulative';
export type ProjectionId = 'stereo-neg' | 'stereo-pos' | 'stereo-pole' | 'w0';

export const PROJECTIONS: readonly { id: ProjectionId; label: string }[] = [
  { id: 'stereo-neg', label: 'Stereographic from −1 (identity at the origin)' },
  { id: 'stereo-pos', label: 'Stereographic from +1' },
  { id: 'stereo-pole', label: 'Stereographic from a chosen pole P (−P at the origin)' },
  { id: 'w0', label: 'w = 0 view: drop z, show (w, x, y) (thesis figures)' },
];

/** A curve on S³. Points: quaternions or a flat wxyz Float64Array. */
export type S3CurveSpec =
  | { kind: 'bezier'; points: readonly Quat[] | Float64Array; lambdas: readonly number[] }
  | {
      kind: 'spline';
      points: readonly Quat[] | Float64Array;
      /** One [λ1, λ2, λ3] per segment (m = points − 1 of them). */
      lambdas: readonly (readonly number[])[];
      /** Tangent scale s ∈ [0, 4]; 1 is the thesis, 1/3 Catmull-Rom. Default 1. */
      tangentScale?: number;
    }
  | { kind: 'cumulative'; points: readonly Quat[] | Float64Array; lambda: number; mu: number };

/** A rotation of R⁴ = ℍ, p ↦ l p r. */
export interface Rotation4 {
  left: Quat;
  right: Quat;
}

/** Angles (radians) in the coordinate planes, applied in the order wx, wy, wz, xy, xz, yz. */
export type PlaneAngles = readonly [number, number, number, number, number, number];

/** One shape parameter: its non-negativity box [min, max] and its accepted (hard) range. */
export interface S3ParamSpec {
  key: string;
  label: string;
  min: number;
  max: number;
  hardMin: number;
  hardMax: number;
}

/** The thesis's examples 1–3 (3.3) as printed (not normalised), from the core. */
export interface S3Examples {
  example1: { points: Quat[]; sets: { name: string; lambdas: number[] }[] };
  example2: { points: Quat[]; sets: { name: string; lambdas: number[] }[] };
  example3: { points: Quat[]; sets: { name: string; segments: number[][] }[] };
}

export interface S3Api {
  /**
   * The Algorithm-1 curve at `samples` uniform t_k = k/(samples − 1), wxyz per sample, copied
   * out. From the library (`loadLibrary`): the fast path (first de Casteljau level hoisted,
   * polynomial sin/cos over SIMD lanes), equal to `evaluate` at the same t to 1e-13, and
   * `S3UniformSampling` (web/src/core/s3uniform.ts) is the same without the copy; from
   * `loadS3` (the viewer's module, which leaves the fast sampler out): `evaluate` at those t.
   */
  sampleUniform(curve: Extract<S3CurveSpec, { kind: 'bezier' }>, samples: number): Float64Array;
  /** q(t) at each t (wxyz per t). Spline: t is the chord-length parameter u ∈ [0, t_m] (see `knots`). */
  evaluate(curve: S3CurveSpec, t: ArrayLike<number>): Float64Array;
  /** dq/dt (order 1) or d²q/dt² (order 2, cumulative curve only) at each t, wxyz per t. */
  derivative(curve: S3CurveSpec, t: ArrayLike<number>, order: 1 | 2): Float64Array;
  /** ω(t) = q⁻¹q′ (pure: xyz per t); an orientation q(t) turns at angular speed 2|ω|. */
  angularVelocity(curve: S3CurveSpec, t: ArrayLike<number>): Float64Array;
  /** q′ at the start and the end of the domain (3-8, 3-9; cumulative (3+λ)q0 ln(q0⁻¹q1), (3+μ)q3 ln(q2⁻¹q3)). */
  endTangents(curve: S3CurveSpec): { start: Float64Array; end: Float64Array };
  /** A spline's chord-length knots t_0 = 0 < … < t_m. */
  knots(curve: Extract<S3CurveSpec, { kind: 'spline' }>): Float64Array;
  /** A spline's G¹ residual (tangent angle, radians) per interior joint; −1 where undefined. */
  g1Residuals(curve: Extract<S3CurveSpec, { kind: 'spline' }>): Float64Array;
  /** Slerp of points of S³ at each t (no hemisphere flip; antipodal a, b throw). */
  slerpPoints(a: Quat, b: Quat, t: ArrayLike<number>): Float64Array;
  /** Shortest-path slerp of orientations (q ≡ −q). */
  slerpOrientations(a: Quat, b: Quat, t: ArrayLike<number>): Float64Array;
  /**
   * Projects quaternions (rotated first) to R³: xyz per quaternion; at the pole a CurveError `projection-pole`.
   * `stereo-pole` projects from `pole` (default −1): the pole goes to infinity and −pole to the origin.
   */
  project(quats: readonly Quat[] | Float64Array, projection?: ProjectionId, rotation?: Rotation4, pole?: Quat): Float64Array;
  /** The inverse of `project` (w0: the unit ball, lifted to z ≥ 0; else `projection-domain`). */
  unproject(points: ArrayLike<number>, projection?: ProjectionId, rotation?: Rotation4, pole?: Quat): Float64Array;
  /** The rotation by plane angles (radians, order wx, wy, wz, xy, xz, yz). */
  rotation(angles: PlaneAngles): Rotation4;
  /** The shape parameters of a kind on `points` points (flat: bezier λ1..λn; spline λ1..λ3 per segment; λ, μ). */
  params(kind: S3Kind, points: number): S3ParamSpec[];
  /** Messages for valid parameters outside their non-negativity box (their slerp weights extrapolate). */
  warnings(curve: S3CurveSpec): string[];
  /** The thesis's example data (both readings of 1 B and 2 B). */
  readonly examples: S3Examples;
}

/** Flat wxyz of quaternions. */
export function flatQuats(points: readonly Quat[] | Float64Array): Float64Array {
  if (points instanceof Float64Array) return points;
  const out = new Float64Array(points.length * 4);
  points.forEach((q, i) => out.set(q, 4 * i));
  return out;
}

/** The flat shape-parameter list of a curve, in the facade's order. */
export function flatParams(c: S3CurveSpec): Float64Array {
  if (c.kind === 'bezier') return Float64Array.from(c.lambdas);
  if (c.kind === 'cumulative') return Float64Array.of(c.lambda, c.mu);
  return Float64Array.from(c.lambdas.flatMap((l) => [...l]));
}

const tangentScale = (c: S3CurveSpec): number => (c.kind === 'spline' ? (c.tangentScale ?? 1) : 1);
const pointCount = (c: S3CurveSpec): number => (c.points instanceof Float64Array ? c.points.length / 4 : c.points.length);
const f64 = (a: ArrayLike<number>): Float64Array => (a instanceof Float64Array ? a : Float64Array.from(a));
const rot = (r: Rotation4 | undefined): Float64Array => (r ? Float64Array.from([...r.left, ...r.right]) : new Float64Array(0));

/**
 * The functions of the S³ facade the API needs: the viewer module's, or the library's
 * (`web/pkg/lib`). The fast uniform sampler `s3SampleBezier` is the library's only (the
 * viewer's S³ module leaves it out for size); without it `sampleUniform` evaluates at the
 * uniform t (the same values to 1e-13).
 */
export type S3Core = Pick<
  typeof lib,
  | 's3KindNumbers' | 's3KindText' | 's3PoleRotation' | 's3Examples' | 's3Evaluate' | 's3AngularVelocity' | 's3EndTangents'
  | 's3Knots' | 's3G1Residuals' | 's3SlerpPoints' | 's3SlerpOrientations' | 's3Project' | 's3Unproject' | 's3Rotation' | 's3ParamWarnings'
> & { s3SampleBezier?: typeof lib.s3SampleBezier };

/** Largest `samples` of `sampleUniform` (the core's bound). */
const MAX_UNIFORM_SAMPLES = 1_000_000;

/** t_k = k/(n − 1), k = 0..n−1, after the core's check of n (a RangeError like its own). */
function uniformTs(n: number): Float64Array {
  if (!Number.isInteger(n) || n < 2 || n > MAX_UNIFORM_SAMPLES) {
    throw Object.assign(new RangeError(`samples = ${n} is outside the range [2, ${MAX_UNIFORM_SAMPLES}]`), { code: 'count-out-of-range', what: 'samples', value: n, min: 2, max: MAX_UNIFORM_SAMPLES });
  }
  return Float64Array.from({ length: n }, (_, k) => k / (n - 1));
}

let cachedExamples: S3Examples | undefined;

/**
 * The S³ API over an instantiated facade. `evaluate` (same arguments and values as
 * `s3Evaluate`) is the core's evaluator at given t: the library module passes its batch
 * evaluator `s3EvaluateBatch` (fast kernels, docs/PERFORMANCE.md).
 */
export function s3ApiOn(c: S3Core, evaluate: S3Core['s3Evaluate'] = c.s3Evaluate): S3Api {
  // The kind table (the viewer module reads it when it loads; the library module here).
  if (S3_KIND_ROWS.length === 0) readS3Kinds(c.s3KindNumbers(), c.s3KindText());
  cachedExamples ??= JSON.parse(c.s3Examples()) as S3Examples;
  const examples = cachedExamples;
  const args = (s: S3CurveSpec): [string, Float64Array, Float64Array, number] => [s.kind, flatQuats(s.points), flatParams(s), tangentScale(s)];
  return {
    sampleUniform: (s, n) => (c.s3SampleBezier ? c.s3SampleBezier(flatQuats(s.points), flatParams(s), n) : evaluate('bezier', flatQuats(s.points), flatParams(s), 1, uniformTs(n), 0)),
    evaluate: (s, t) => evaluate(...args(s), f64(t), 0),
    derivative: (s, t, order) => evaluate(...args(s), f64(t), order),
    angularVelocity: (s, t) => c.s3AngularVelocity(...args(s), f64(t)),
    endTangents(s) {
      const e = c.s3EndTangents(...args(s));
      return { start: e.slice(0, 4), end: e.slice(4, 8) };
    },
    knots: (s) => c.s3Knots(flatQuats(s.points), flatParams(s), tangentScale(s)),
    g1Residuals: (s) => c.s3G1Residuals(flatQuats(s.points), flatParams(s), tangentScale(s)),
    slerpPoints: (a, b, t) => c.s3SlerpPoints(Float64Array.from(a), Float64Array.from(b), f64(t)),
    slerpOrientations: (a, b, t) => c.s3SlerpOrientations(Float64Array.from(a), Float64Array.from(b), f64(t)),
    project(q, projection = 'stereo-neg', r, pole) {
      const v = coreView(projection, rot(r), pole, c.s3PoleRotation);
      return c.s3Project(v.projection, v.rotation, flatQuats(q));
    },
    unproject(p, projection = 'stereo-neg', r, pole) {
      const v = coreView(projection, rot(r), pole, c.s3PoleRotation);
      return c.s3Unproject(v.projection, v.rotation, f64(p));
    },
    rotation(angles) {
      const v = c.s3Rotation(Float64Array.from(angles));
      return { left: [v[0]!, v[1]!, v[2]!, v[3]!], right: [v[4]!, v[5]!, v[6]!, v[7]!] };
    },
    params: (kind, count) => paramSpecs(kind, count),
    warnings: (s) => c.s3ParamWarnings(s.kind, pointCount(s), flatParams(s)),
    examples,
  };
}
