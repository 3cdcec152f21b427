/**
 * The R³ constructions of chapters 1–2 in f64 (issue 13), over the library module's
 * `wasm/src/js/r3_constructions.rs`: the Bézier points of every spline family, derivatives of
 * order 1–3, curvature vector and torsion at the global parameter, the segment bases of the
 * spline families, the λμ-B end curvatures of 2.1.2, the Gamma- and Beta-splines' own
 * quantities and labelling, one G² joint by the Beta-constraints, and the joint continuity
 * with named, absolute residuals. Every input is validated in the core (as for the rest of the
 * API) and a bad one throws a `CurveError`.
 *
 * ```ts
 * const lib = await loadLibrary();                  // web/src/core/batch.ts
 * const s = { family: 'beta', points, closed: true }; // parameters: the registry's defaults
 * lib.r3c.bezierPoints(s)[0].controlPoints;         // P0..P3 of segment 0 (f64)
 * lib.r3c.torsion(s, [0.5, 1.5]);                   // τ at the global parameter u
 * lib.r3c.betaSpline(s).joints[0].thesisIndex;      // 1: our joint 0 is the thesis's joint 1
 * ```
 */
import type * as Lib from '../../pkg/lib/shape_splines_lib.js';
import { Registry } from '../families.js';
import { flat, type Vec3 } from './r3api.js';

/**
 * A curve of any registry family with every input the registry knows: the control polygon,
 * open or closed, and the parameters of each scope in registry order. Omitted parameters are
 * the registry's defaults (for every segment / joint).
 */
export interface SplineSpec {
  family: string;
  /** Defaults to the family's default degree. */
  degree?: number;
  /** The control polygon, [x, y, z] triples or flat xyz. */
  points: readonly Vec3[] | Float64Array;
  /** Closed polygon (families that can close). */
  closed?: boolean;
  /** Global parameters (single-curve families). */
  global?: readonly number[];
  /** Per segment, its parameters (e.g. `[λ, μ]`, the Gamma-spline `[λ, μ, Δ]`). */
  segment?: readonly (readonly number[])[];
  /** Per joint, its parameters (e.g. `[β1, β2]`, the Gamma-spline `[r]`). */
  joint?: readonly (readonly number[])[];
}

/** A Gamma- or Beta-spline: the family is implied. */
export type NamedSplineSpec = Omit<SplineSpec, 'family' | 'degree' | 'global'>;

/** One segment's points, in f64, xyz per point. */
export interface SplineSegment {
  segment: number;
  /** Its knot u_i and span Δ_i: it covers [u_i, u_i + Δ_i] of the global parameter. */
  knot: number;
  span: number;
  /** The points its basis weights: P_{3j}..P_{3j+3} for λμ-B segments, d_j.. for B-spline-like ones. */
  controlPoints: Float64Array;
  /** D: 4 for λμ-B segments (and the single curves' staircases n + 1), the family degree for Liu–Tan and Xu–Wang. */
  bezierDegree: number;
  /** Q_0..Q_D of the ordinary Bézier form P(t) = Σ Q_j B_{j,D}(t). */
  bezierPoints: Float64Array;
}

/** The local geometry at each global parameter u (NaN where a quantity is undefined). */
export interface SplineGeometry {
  /** The segment of each u (a joint's u belongs to the outgoing segment) and its local t. */
  segment: Float64Array;
  t: Float64Array;
  /** r(u), r′(u), r″(u), r‴(u): xyz per u; r⁽ᵏ⁾(u) = S_i⁽ᵏ⁾(t)/Δ_iᵏ, r‴ exact. */
  point: Float64Array;
  d1: Float64Array;
  d2: Float64Array;
  d3: Float64Array;
  /** κ = |r′×r″|/|r′|³. */
  curvature: Float64Array;
  /** (r″ − (r″·T)T)/|r′|²: length κ, towards the centre of curvature; xyz per u. */
  curvatureVector: Float64Array;
  /** τ = (r′×r″)·r‴/|r′×r″|². */
  torsion: Float64Array;
}

/** The end curvatures of one λμ-B segment: [κ(0), κ(1)]. */
export interface EndCurvatures {
  segment: number;
  /** κ(0) = 6/(3+λ)²·|ΔP0×ΔP1|/|ΔP0|³, κ(1) = 6/(3+μ)²·|ΔP1×ΔP2|/|ΔP2|³ (2.1.2, from eq. 2-6). */
  formula: Float64Array;
  /** |r′×r″|/|r′|³ of the segment's derivatives. */
  measured: Float64Array;
}

/** A residual in the curve's units and relative to the size of what it compares. */
export interface Residual {
  value: number;
  relative: number;
}

/** One joint of a Gamma-spline (2.1.2): joint i between segments i and i + 1, next to d_{i+2}. */
export interface GammaJoint {
  joint: number;
  vertex: number;
  /** r as given, and read back from the Bézier points on the incoming and the outgoing edge. */
  r: number;
  rIncomingEdge: number;
  rOutgoingEdge: number;
  /** a1/a2 = (3+λ_j)Δ_{j−1}/((3+μ_{j−1})Δ_j) (eq. 2-1), and |b_{3j}−b_{3j−1}|/|b_{3j+1}−b_{3j}|. */
  c1Ratio: number;
  c1RatioMeasured: number;
}

export interface GammaQuantities {
  /** u_0 = 0, u_{i+1} = u_i + Δ_i. */
  knots: Float64Array;
  joints: GammaJoint[];
}

/** Where a Beta-spline segment comes from (indices mod N when closed). */
export interface BetaSegmentLabel {
  segment: number;
  /** d_j..d_{j+3}. */
  polygon: number[];
  /** The edge d_{j+1} d_{j+2} its inner Bézier points lie on (the thesis's E_{j+1}E_{j+2}). */
  edge: [number, number];
}

/** One joint of a Beta-spline (2.2.2). */
export interface BetaJointQuantities {
  /** Our index i (between segments i and i + 1) and the thesis's, i + 1 (mod N when closed). */
  joint: number;
  thesisIndex: number;
  incoming: number;
  outgoing: number;
  /** The polygon vertex d_{i+2} the joint is next to. */
  vertex: number;
  beta1: number;
  beta2: number;
  muIn: number;
  lambdaOut: number;
  /** γ̃ = 6[3+λ+β1(3+μ)]/[6β1²(3+λ)(1+μ) + 6β1(1+λ)(3+μ) + β2(3+λ)(3+μ)], k = β1(3+μ)/(3+λ). */
  gammaTilde: number;
  k: number;
  /** The joint point P_{3i+3} and E = P_{3i+2} + β1²γ̃(P_{3i+2} − P_{3i+1}) (= d_{i+2}). */
  point: Float64Array;
  e: Float64Array;
  /** |S1(0) − S0(1)|, |S1′(0) − β1S0′(1)|, |S1″(0) − β2S0′(1) − β1²S0″(1)|. */
  constraints: { position: Residual; first: Residual; second: Residual };
}

export interface BetaQuantities {
  segments: BetaSegmentLabel[];
  joints: BetaJointQuantities[];
}

/** One G² joint by the Beta-constraints (2.2.1): the incoming P1, P2, P3 and the parameters. */
export interface BetaJointInput {
  /** P1, P2, P3 of the incoming segment (P0 does not enter). */
  points: readonly [Vec3, Vec3, Vec3];
  /** μ1 of the incoming segment and λ2 of the outgoing one (λ1, μ2 do not enter). */
  mu1: number;
  lambda2: number;
  beta1: number;
  beta2: number;
}

export interface BetaJointConstruction {
  /** P4 = P3 + β1(3+μ1)/(3+λ2)·(P3 − P2) (2-7). */
  p4: Float64Array;
  /** P5 = P4 + (1+λ2)(P4−P3) + β2(3+μ1)/6·(P3−P2) + β1²[(1+μ1)(P3−P2) − (P2−P1)] (2-8, β1² per MATH.md). */
  p5: Float64Array;
  /** E: where the lines P1P2 and P5P4 meet (figure 2-12). */
  e: Float64Array;
  gammaTilde: number;
  k: number;
}

/** The continuity of one joint, absolute and relative (`wasm/src/analysis/continuity.rs`). */
export interface JointContinuity {
  incoming: number;
  outgoing: number;
  /** The joint point, xyz. */
  point: Float64Array;
  /** L: the diagonal of the polygon's bounding box, the scale of the relative residuals. */
  scale: number;
  /** |S1(0) − S0(1)| (relative to L). */
  position: Residual;
  /** ∠(S0′(1), S1′(0)) in radians; NaN where a tangent vanishes. */
  tangentAngle: number;
  /** |ΔS′|, |ΔS″| in the global parameter; null for an invalid span. */
  d1: Residual | null;
  d2: Residual | null;
  /** |k1 − k0| of the curvature vectors; null where a tangent vanishes. */
  curvatureVector: Residual | null;
  /** Highest k with C^k / G^k (null: not even C0 / G0). */
  cLevel: number | null;
  gLevel: number | null;
  /** Why a level could not be decided further, or null. */
  cUndefined: string | null;
  gUndefined: string | null;
}

export interface R3Constructions {
  /** Per segment: its control points and its ordinary Bézier points Q_0..Q_D in f64 (2.1, 2.2, 1.2.3, 1.2.4). */
  bezierPoints(s: SplineSpec): SplineSegment[];
  /** Point, r′, r″, r‴, κ, curvature vector and τ at each global parameter u ∈ [0, Σ Δ_i]. */
  geometry(s: SplineSpec, u: ArrayLike<number>): SplineGeometry;
  /** r⁽ᵏ⁾(u) = S_i⁽ᵏ⁾(t)/Δ_iᵏ, order 1, 2 or 3 (r‴ exact from the segment's Bézier form): xyz per u. */
  derivative(s: SplineSpec, u: ArrayLike<number>, order: 1 | 2 | 3): Float64Array;
  /** The curvature vector (r″ − (r″·T)T)/|r′|² at each u: xyz per u (NaN where r′ = 0). */
  curvatureVector(s: SplineSpec, u: ArrayLike<number>): Float64Array;
  /** τ = (r′×r″)·r‴/|r′×r″|² at each u (NaN where r′×r″ = 0). */
  torsion(s: SplineSpec, u: ArrayLike<number>): Float64Array;
  /** One segment's basis values (order 0) or derivatives at each t from that segment's parameters (Liu–Tan 1.2.3, Xu–Wang 1.2.4, λμ-B segments): a row per t. */
  segmentBasis(family: string, degree: number, params: readonly number[], t: ArrayLike<number>, order?: 0 | 1 | 2): Float64Array;
  /** The λμ-B end curvatures of every segment by the formulas of 2.1.2 (from eq. 2-6) beside the measured ones. */
  endCurvatures(s: SplineSpec): EndCurvatures[];
  /** The Gamma-spline's knots, r read back on both edges, and the C¹ ratio of eq. 2-1 (2.1.2). */
  gammaSpline(s: NamedSplineSpec): GammaQuantities;
  /** The Beta-spline's labelling, γ̃, k, E and Beta-constraint residuals per joint (2.2.2). */
  betaSpline(s: NamedSplineSpec): BetaQuantities;
  /** P4, P5 and E of one G² joint by the Beta-constraints (2.2.1, eqs. 2-7, 2-8). */
  betaJoint(j: BetaJointInput): BetaJointConstruction;
  /** Every joint's continuity with named absolute and relative residuals. */
  joints(s: SplineSpec): JointContinuity[];
}

type LibModule = typeof Lib;

/** The flat registry inputs of a spline, the omitted parameters filled with the registry's defaults. */
function flatInputs(registry: Registry, s: SplineSpec): [string, number, Float64Array, boolean, Float64Array, Float64Array, Float64Array] {
  const pts = flat(s.points);
  const closed = s.closed ?? false;
  const f = registry.family(s.family);
  const degree = s.degree ?? f?.defaultDegree ?? 3;
  const defaults = (scope: 'global' | 'segment' | 'joint'): number[] => (f ? registry.scoped(f, degree, scope).map((p) => p.default) : []);
  const points = pts.length / 3;
  const valid = f !== undefined && Number.isInteger(points) && registry.validPointCount(f, degree, points, closed);
  // An invalid polygon: no defaults to fill in (the core names what is wrong).
  const segments = valid ? registry.segmentCount(f, degree, points, closed) : 0;
  const joints = valid && f.topology.kind === 'spline' ? registry.jointCount(segments, closed) : 0;
  const per = (given: readonly (readonly number[])[] | undefined, scope: 'segment' | 'joint', count: number): Float64Array =>
    Float64Array.from((given ?? Array.from({ length: count }, () => defaults(scope))).flat());
  return [s.family, degree, pts, closed, Float64Array.from(s.global ?? defaults('global')), per(s.segment, 'segment', segments), per(s.joint, 'joint', joints)];
}

const f64 = (a: ArrayLike<number>): Float64Array => (a instanceof Float64Array ? a : Float64Array.from(a));

/** The R³ constructions over the library module (`web/pkg/lib`, loaded). */
export function r3ConstructionsOn(lib: LibModule): R3Constructions {
  const registry = Registry.fromJson(lib.families());
  /** `f` on the spline `s` (validated and built once in wasm), freed after. */
  const on = <T>(s: SplineSpec, f: (spline: Lib.R3Spline) => unknown): T => {
    const spline = new lib.R3Spline(...flatInputs(registry, s));
    try {
      return f(spline) as T;
    } finally {
      spline.free();
    }
  };
  const geometry = (s: SplineSpec, u: ArrayLike<number>): SplineGeometry => on(s, (c) => c.geometry(f64(u)));
  /** A Gamma- or Beta-spline: cubic, no global parameters. */
  const named = (family: 'gamma' | 'beta', s: NamedSplineSpec): SplineSpec => ({ ...s, family, degree: 3, global: [] });
  return {
    bezierPoints: (s) => on(s, (c) => c.bezierPoints()),
    geometry,
    derivative: (s, u, order) => geometry(s, u)[(['d1', 'd2', 'd3'] as const)[order - 1]!],
    curvatureVector: (s, u) => geometry(s, u).curvatureVector,
    torsion: (s, u) => geometry(s, u).torsion,
    segmentBasis: (family, degree, params, t, order = 0) => lib.segmentBasisValues(family, degree, Float64Array.from(params), f64(t), order),
    endCurvatures: (s) => on(s, (c) => c.endCurvatures()),
    gammaSpline: (s) => on(named('gamma', s), (c) => c.gammaQuantities()),
    betaSpline: (s) => on(named('beta', s), (c) => c.betaQuantities()),
    betaJoint: (j) => lib.betaJoint(flat(j.points), j.mu1, j.lambda2, j.beta1, j.beta2) as BetaJointConstruction,
    joints: (s) => on(s, (c) => c.continuity()),
  };
}
