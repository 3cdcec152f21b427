/**
 * Every S³ construction of thesis chapter 3 in f64 (issue 13), over the library module
 * (`web/pkg/lib`, cargo feature `api`; the facade is `wasm/src/js/s3_constructions.rs`, the
 * mathematics `wasm/src/sphere/`): the quaternion algebra on any quaternion (1.3.2),
 * Algorithm 1's elevated points and de Casteljau levels (3.1.2), Theorem 1 (3.2.1) and the
 * spline's inner Bézier points, end tangents, joint ratios μ_i and knots (3.2.2).
 *
 * Conventions: a quaternion is `[w, x, y, z]` (scalar first). The algebra takes any finite
 * quaternion as given — nothing is normalised; curves take their points normalised on entry,
 * validated as `S3Api.evaluate` validates them. Errors are CurveErrors (`zero-norm`,
 * `not-finite`, `wrong-length`, `param-out-of-range`, `not-positive`, `antipodal`, …).
 *
 * ```ts
 * const lib = await loadLibrary();
 * lib.s3c.log([2, 0, 0, 0]);                       // [ln 2, 0, 0, 0]
 * lib.s3c.deCasteljau(curve, 0.5).at(-1)![0];      // = q(0.5)
 * ```
 */
import type * as lib from '../../pkg/lib/shape_splines_lib.js';
import { flatParams, flatQuats, type Quat, type S3CurveSpec } from './s3core.js';

/** An Algorithm-1 curve (3.1.2): n + 1 control points, λ1..λn. */
export type S3BezierSpec = Extract<S3CurveSpec, { kind: 'bezier' }>;
/** A G¹ spline (3.2): data points, [λ1, λ2, λ3] per segment, tangent scale s. */
export type S3SplineSpec = Extract<S3CurveSpec, { kind: 'spline' }>;

/** Theorem 1's check of a joint P(1) = Q(0), measured (not from the theorem's formula). */
export interface S3JointCheck {
  /** ‖Pn − Q0‖: 0 for G⁰ (3-10). */
  g0Gap: number;
  /** Angle (radians) between P′(1) and Q′(0) in the tangent space at Pn: 0 for G¹, π reversed; NaN if one vanishes. */
  tangentAngle: number;
  /** μ = ⟨Q′(0), P′(1)⟩/‖P′(1)‖², so Q′(0) = μ P′(1) under G¹ (3-11); NaN if P′(1) = 0. */
  mu: number;
  /** Distance of Q1 from the great circle through P_{n−1}, Pn (Theorem 1's geometric meaning); NaN if P_{n−1} = Pn. */
  offCircle: number;
}

/** The limits of every layer (read from the core). */
export interface S3Limits {
  /** Spline keyframes (data points) in the core and the library API: 4096. */
  keyframes: number;
  /** Keyframes the viewer's sampler (`S3Sampler`, the S³ tab and its links) holds: 64. */
  viewerKeyframes: number;
  /** Control points of an Algorithm-1 curve: 11 (degree 1..10), in every layer. */
  bezierPoints: number;
  /** Samples per update of the viewer's sampler: 8192. */
  viewerSamples: number;
  /** The bound on |t|: 10³, or 2·t_m for a spline whose domain is longer. */
  maxAbsT: number;
}

export interface S3Constructions {
  readonly limits: S3Limits;
  /** The Hamilton product p q (1.3.2): (a a′ − v·v′, v × v′ + a v′ + a′ v). ‖pq‖ = ‖p‖‖q‖. */
  product(p: Quat, q: Quat): Quat;
  /** The conjugate q* = (w, −v) (1.3.2). */
  conjugate(q: Quat): Quat;
  /** The inverse q⁻¹ = q* / ‖q‖² (1.3.2), q q⁻¹ = 1; `zero-norm` for q = 0. */
  inverse(q: Quat): Quat;
  /** The norm ‖q‖ = √(w² + x² + y² + z²) (1.3.2), without overflow. */
  norm(q: Quat): number;
  /**
   * The principal logarithm ln q = (ln‖q‖, v̂ θ), θ = atan2(‖v‖, w) ∈ [0, π], v̂ = v/‖v‖, of any
   * q ≠ 0 (for unit q the pure θ n of 1.3.2): exp(ln q) = q. `zero-norm` for q = 0 (index 0) and
   * for a negative real q (index 1: v = 0, the axis is undefined).
   */
  log(q: Quat): Quat;
  /** exp q = e^w (cos‖v‖, v̂ sin‖v‖) of any q (1.3.2 (5)); ‖exp q‖ = e^w. */
  exp(q: Quat): Quat;
  /**
   * The power q^t = exp(t ln q) (1.3.2 (5)) of any q ≠ 0: ‖q^t‖ = ‖q‖ᵗ, angle tθ, same axis;
   * so Slerp(p, q, t) = p (p⁻¹q)ᵗ (3-4). A negative real q takes integer t only (q^t = wᵗ).
   */
  power(q: Quat, t: number): Quat;
  /** Double(p, q) = 2(p·q)q − p (3.2.2), as printed: for unit p, q the reflection of p through q. */
  double(p: Quat, q: Quat): Quat;
  /** Bisect(p, q) = (p+q)/‖p+q‖ (3.2.2): the arc midpoint of unit p, q; `zero-norm` for p + q = 0. */
  bisect(p: Quat, q: Quat): Quat;
  /**
   * Algorithm 1's elevated points (the thesis's 初始点, step 1, 3.1.2): Q⁰_0 = P0, Q⁰_k = Slerp(P_{k−1}, P_k, w_k)
   * (k = 1..n), Q⁰_{n+1} = Pn, with w_k = (C(n,k) + s_k λ_k)/C(n+1,k), s_k = +1 for k ≤ ⌈n/2⌉,
   * −1 beyond (n = 3: w = ((3+λ1)/4, (3+λ2)/6, (1−λ3)/4)).
   */
  elevatedPoints(curve: S3BezierSpec): Quat[];
  /**
   * Every level of Algorithm 1's slerp de Casteljau recursion at t (steps 2–3; the nested forms
   * (3-6)): level 0 is `elevatedPoints`, level k entry i is the thesis's
   * Q_{k,i}(t) = Q_{k−1,i}(Q_{k−1,i}⁻¹Q_{k−1,i+1})ᵗ, and level n+1 is [q(t)].
   */
  deCasteljau(curve: S3BezierSpec, t: number): Quat[][];
  /**
   * Theorem 1 (3.2.1, (3-10)–(3-12)), in any degrees: the second curve's Q0 = Pn and
   * Q1 = Pn (P_{n−1}⁻¹Pn)^{μa/b} = Slerp(P_{n−1}, Pn, 1 + μa/b), a = n + λn (n ≥ 2; 1 − λ1 for
   * n = 1), b = n′ + λ1′ — for cubics the thesis's Pn = Q1 (Q1⁻¹P2)^{μ(3+λ3)/((3+λ3)μ+3+λ1)} —
   * so that Q′(0) = μ P′(1). Q2..Qn′ are free. Refused (typed) where the theorem fails:
   * μ, a or b ≤ 0, P_{n−1} = Pn, or a leg reaching π (`param-out-of-range` gives the largest μ).
   */
  theorem1Join(first: S3BezierSpec, secondLambdas: readonly number[], mu: number): { q0: Quat; q1: Quat };
  /** Theorem 1's check: the joint of `first` (P) with `second` (Q) measured from the curves. */
  theorem1Check(first: S3BezierSpec, second: S3BezierSpec): S3JointCheck;
  /**
   * The spline's inner Bézier points (3.2.2), indexed as the thesis, i = 0..m (auxiliary
   * q_{−1} = q0, q_{m+1} = qm): v_i = Bisect(Double(q_{i−1}, q_i), q_{i+1}) after q_i,
   * ω_i = Double(v_i, q_i) before it, both slerped from q_i by the tangent scale s. Segment i is
   * [q_i, v_i, ω_{i+1}, q_{i+1}]; v_m and ω_0 belong to no segment.
   */
  innerBezierPoints(spline: S3SplineSpec): { v: Quat[]; omega: Quat[] };
  /**
   * Each segment's end tangents in its local parameter τ ∈ [0, 1] (3-8), (3-9):
   * start (3+λ1⁽ⁱ⁾) q_i ln(q_i⁻¹v_i), end (3+λ3⁽ⁱ⁾) q_{i+1} ln(ω_{i+1}⁻¹q_{i+1}); divide by the
   * knot span t_{i+1} − t_i for the global parameter.
   */
  segmentEndTangents(spline: S3SplineSpec): { start: Quat; end: Quat }[];
  /**
   * The joint tangent ratio μ_i at each interior joint i = 1..m−1 (entry i − 1), in local
   * parameters: q′_i(0) = μ_i q′_{i−1}(1). `measured` = ⟨q′_i(0), q′_{i−1}(1)⟩/‖q′_{i−1}(1)‖²
   * from the curve; `formula` = (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾), the thesis's μ = (λ1+3)/(λ3+3) (3.2.2).
   * NaN where undefined.
   */
  jointRatios(spline: S3SplineSpec): { measured: number; formula: number }[];
  /** The spline's knots by accumulated chord length (3.2.2, 累加弦长法): t_{i+1} = t_i + ‖q_{i+1} − q_i‖ (R⁴ chord); the parameter of `S3Api.evaluate`. */
  chordLengthKnots(spline: S3SplineSpec): Float64Array;
  /**
   * Arc-length knots of the keyframe polygon: t_{i+1} = t_i + θ_i, θ_i = ∠(q_i, q_{i+1}) the
   * great-circle angle between consecutive keyframes (the geodesic chord, the length of the
   * great arc Slerp(q_i, q_{i+1}, ·)); chord length is 2 sin(θ_i/2).
   */
  arcLengthKnots(spline: S3SplineSpec): Float64Array;
  /**
   * Curve-length knots: t_{i+1} = t_i + ∫₀¹ ‖q′_i(τ)‖ dτ, the length on S³ of segment i itself
   * (adaptive Gauss–Legendre quadrature, to about 1e-13 relative); at least the arc-length
   * knots' θ_i, equal when the segment runs monotonically along the great arc.
   */
  curveLengthKnots(spline: S3SplineSpec): Float64Array;
}

type Lib = typeof lib;

const quat = (a: ArrayLike<number>, at = 0): Quat => [a[at]!, a[at + 1]!, a[at + 2]!, a[at + 3]!];
const quats = (a: ArrayLike<number>, from = 0, count = (a.length - from) / 4): Quat[] => Array.from({ length: count }, (_, i) => quat(a, from + 4 * i));
const f64 = (q: Quat): Float64Array => Float64Array.from(q);
const bez = (c: S3BezierSpec): [Float64Array, Float64Array] => [flatQuats(c.points), flatParams(c)];
const spl = (c: S3SplineSpec): [Float64Array, Float64Array, number] => [flatQuats(c.points), flatParams(c), c.tangentScale ?? 1];

/** The S³ constructions over an instantiated library module. */
export function s3ConstructionsOn(l: Lib): S3Constructions {
  const [keyframes, viewerKeyframes, bezierPoints, viewerSamples, maxAbsT] = l.s3Limits() as unknown as number[];
  return {
    limits: { keyframes: keyframes!, viewerKeyframes: viewerKeyframes!, bezierPoints: bezierPoints!, viewerSamples: viewerSamples!, maxAbsT: maxAbsT! },
    product: (p, q) => quat(l.s3QuatProduct(f64(p), f64(q))),
    conjugate: (q) => quat(l.s3QuatConjugate(f64(q))),
    inverse: (q) => quat(l.s3QuatInverse(f64(q))),
    norm: (q) => l.s3QuatNorm(f64(q)),
    log: (q) => quat(l.s3QuatLog(f64(q))),
    exp: (q) => quat(l.s3QuatExp(f64(q))),
    power: (q, t) => quat(l.s3QuatPower(f64(q), t)),
    double: (p, q) => quat(l.s3Double(f64(p), f64(q))),
    bisect: (p, q) => quat(l.s3Bisect(f64(p), f64(q))),
    elevatedPoints: (c) => quats(l.s3ElevatedPoints(...bez(c))),
    deCasteljau(c, t) {
      const flat = l.s3DeCasteljauLevels(...bez(c), t);
      const levels: Quat[][] = [];
      for (let at = 0, len = c.lambdas.length + 2; len > 0; at += 4 * len, len--) levels.push(quats(flat, at, len));
      return levels;
    },
    theorem1Join(first, second, mu) {
      const r = l.s3Theorem1Join(...bez(first), Float64Array.from(second), mu);
      return { q0: quat(r, 0), q1: quat(r, 4) };
    },
    theorem1Check(first, second) {
      const [g0Gap, tangentAngle, mu, offCircle] = l.s3G1Joint(...bez(first), ...bez(second)) as unknown as number[];
      return { g0Gap: g0Gap!, tangentAngle: tangentAngle!, mu: mu!, offCircle: offCircle! };
    },
    innerBezierPoints(s) {
      const r = l.s3SplineInnerPoints(...spl(s));
      const half = r.length / 8;
      return { v: quats(r, 0, half), omega: quats(r, 4 * half, half) };
    },
    segmentEndTangents(s) {
      const r = l.s3SplineEndTangents(...spl(s));
      return Array.from({ length: r.length / 8 }, (_, i) => ({ start: quat(r, 8 * i), end: quat(r, 8 * i + 4) }));
    },
    jointRatios(s) {
      const r = l.s3SplineJointRatios(...spl(s));
      return Array.from({ length: r.length / 2 }, (_, i) => ({ measured: r[2 * i]!, formula: r[2 * i + 1]! }));
    },
    chordLengthKnots: (s) => l.s3Knots(...spl(s)),
    arcLengthKnots: (s) => l.s3ArcLengthKnots(...spl(s)),
    curveLengthKnots: (s) => l.s3CurveLengthKnots(...spl(s)),
  };
}
