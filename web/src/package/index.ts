/**
 * `shape-splines`: the R³ API of the package (thesis chapters 1–2), over the library build of
 * the core (the whole API, outside the viewer modules' size budgets). `shape-splines/s3` is
 * the S³ API (./s3.ts); both share one instance of the module.
 *
 * ```ts
 * import { loadShapeSplines } from 'shape-splines';
 * const ss = await loadShapeSplines();          // Node: reads the wasm beside the module
 * ss.evaluate({ family: 'lambda_mu', params: [1, 0], points: [[0,0,0],[1,2,0],[3,2,0],[4,0,0]] }, [0, 0.5, 1]);
 * ```
 */
import { loadLibrary, R3Batching, type Library } from '../core/batch.js';
import type { ShapeSplines } from '../core/r3api.js';
import type { R3Constructions, SplineSpec } from '../core/r3constructions.js';
export type { SplineSpec, NamedSplineSpec, SplineSegment, SplineGeometry, EndCurvatures, Residual, GammaJoint, GammaQuantities, BetaSegmentLabel, BetaJointQuantities, BetaQuantities, BetaJointInput, BetaJointConstruction, JointContinuity, R3Constructions } from '../core/r3constructions.js';
export type { S3Constructions } from '../core/s3constructions.js';
import type { Points3, R3Curve, R3FamilyId, R3SingleFamilyId, R3SplineCurve } from '../core/families.gen.js';
import { librarySource, type WasmSource } from './source.js';

export { isCurveError, type CurveError, type CurveSpec, type ShapeSplines, type Vec3 } from '../core/r3api.js';
export type { Registry, FamilySpec, ParamSpec, Scope, Topology } from '../families.js';
export { MAX_POINTS } from '../families.js';
export { R3Batching, type Library } from '../core/batch.js';
export { LIBRARY_WASM, type WasmSource } from './source.js';
export { R3_PARAM_NAMES, type Points3, type R3Curve, type R3FamilyId, type R3SingleFamilyId, type R3SplineFamilyId, type R3SplineCurve } from '../core/families.gen.js';

/**
 * The R³ API of the package: `evaluate` and `derivative` in one batch on the core's kernels,
 * and zero-copy batches. Curves are typed by family and degree (`R3Curve`, generated from the
 * registry: web/src/core/families.gen.ts), so a wrong parameter count is a type error.
 */
export interface ShapeSplinesLibrary extends Omit<ShapeSplines, 'evaluate' | 'derivative' | 'curvature' | 'basis' | 'elevate' | 'warnings'> {
  /** Points of the curve at each t ∈ [0, 1] (3 values per t). */
  evaluate(curve: R3Curve, t: ArrayLike<number>): Float64Array;
  /** P′(t) (order 1) or P″(t) (order 2) at each t (3 values per t). */
  derivative(curve: R3Curve, t: ArrayLike<number>, order: 1 | 2): Float64Array;
  /** Curvature κ = |r′×r″|/|r′|³ at each t; NaN where r′ = 0. */
  curvature(curve: R3Curve, t: ArrayLike<number>): Float64Array;
  /** Basis values (order 0) or derivatives at each t: n+1 values per t. */
  basis(family: R3SingleFamilyId, degree: number, params: readonly number[], t: ArrayLike<number>, order?: 0 | 1 | 2): Float64Array;
  /** Generalized Bernstein degree elevation (3.1.1): the n+2 control points (flat xyz) of the equal ordinary Bézier curve. */
  elevate(degree: number, params: readonly number[], points: Points3): Float64Array;
  /** Messages for parameters outside the non-negativity range (valid, but the basis may go negative). */
  warnings(family: R3FamilyId, degree: number, params: readonly number[]): string[];
  /** A new zero-copy batch (t and the output in wasm memory, read through views). */
  batch(): R3Batching;
  /**
   * Every construction of chapters 1–2 in f64: spline families' Bézier points, derivatives,
   * curvature vector and torsion, segment bases, end curvatures (2-6), Gamma/Beta quantities,
   * one G² joint (2-7, 2-8), joint residuals. Splines are typed by family (`R3SplineCurve`).
   */
  readonly constructions: TypedR3Constructions;
}

/** A curve the constructions take: a spline typed by its family, or a single curve with its `global` parameters. */
export type R3ConstructionInput = R3SplineCurve | (SplineSpec & { family: R3SingleFamilyId });

/** `R3Constructions` with every curve argument typed by family (the generated `R3SplineCurve`). */
export type TypedR3Constructions = {
  [K in keyof R3Constructions]: R3Constructions[K] extends (s: SplineSpec, ...rest: infer A) => infer R ? (s: R3ConstructionInput, ...rest: A) => R : R3Constructions[K];
};

/**
 * Loads the library module once (from `source`: bytes, a compiled module, a URL or a
 * `Response`; without it the file beside this module) and returns the R³ API.
 */
export async function loadShapeSplines(source?: WasmSource): Promise<ShapeSplinesLibrary> {
  const lib = await loadAll(source);
  return { ...lib.r3, constructions: lib.r3c, batch: () => lib.r3Batch() };
}

/** Both APIs (`r3`, `s3`) and the batches over the one library module. */
export async function loadAll(source?: WasmSource): Promise<Library> {
  return loadLibrary(await librarySource(source));
}
