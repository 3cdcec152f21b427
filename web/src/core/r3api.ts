/**
 * The programmatic JS API of Shape Splines (documented in README, "API"). Stable: later
 * versions only add to it.
 *
 * ```ts
 * const ss = await loadShapeSplines();
 * const curve = { family: 'lambda_mu', params: [1, 0], points: [[0,0,0],[1,2,0],[3,2,0],[4,0,0]] };
 * ss.evaluate(curve, [0, 0.5, 1]);       // Float64Array of xyz per t
 * ss.derivative(curve, [0], 1);          // P′(0) = (3+λ)(P1 − P0)
 * ss.basis('lambda_mu', 3, [1, 0], [0.5]);
 * ```
 *
 * Every function validates its input in the wasm core and throws a `CurveError` (a JS Error
 * with `code`, and for parameters `param`, `value`, `min`, `max`) instead of returning NaN.
 */
import type * as lib from '../../pkg/lib/shape_splines_lib.js';
import { Registry } from '../families.js';

export type Vec3 = readonly [number, number, number];

/** A curve of one registry family: `degree` defaults to the family's default degree. */
export interface CurveSpec {
  family: string;
  degree?: number;
  params: readonly number[];
  /** n+1 control points, as [x, y, z] triples or flat xyz. */
  points: readonly Vec3[] | Float64Array;
}

export { isCurveError, type CurveError } from './errors.js';

export interface ShapeSplines {
  /** The registry: families, degrees, parameters and their ranges. */
  readonly registry: Registry;
  /** Points of the curve at each t (3 values per t). */
  evaluate(curve: CurveSpec, t: ArrayLike<number>): Float64Array;
  /** First (order 1) or second (order 2) derivative at each t (3 values per t). */
  derivative(curve: CurveSpec, t: ArrayLike<number>, order: 1 | 2): Float64Array;
  /** Curvature κ = |r′×r″|/|r′|³ at each t; NaN where r′ = 0. */
  curvature(curve: CurveSpec, t: ArrayLike<number>): Float64Array;
  /** Basis values (order 0) or derivatives at each t: n+1 values per t. */
  basis(family: string, degree: number, params: readonly number[], t: ArrayLike<number>, order?: 0 | 1 | 2): Float64Array;
  /** Generalized Bernstein degree elevation: the n+2 control points (flat xyz) of the equal ordinary Bézier curve. */
  elevate(degree: number, params: readonly number[], points: CurveSpec['points']): Float64Array;
  /** Messages for parameters outside the non-negativity range (valid, but the basis may go negative). */
  warnings(family: string, degree: number, params: readonly number[]): string[];
}

export function flat(points: CurveSpec['points']): Float64Array {
  if (points instanceof Float64Array) return points;
  const out = new Float64Array(points.length * 3);
  points.forEach((p, i) => out.set(p, 3 * i));
  return out;
}

function f64(a: ArrayLike<number>): Float64Array {
  return a instanceof Float64Array ? a : Float64Array.from(a);
}

/** The functions of the R³ facade the API needs: the viewer module's, or the library's (`web/pkg/lib`). */
export type R3Core = Pick<typeof lib, 'families' | 'evaluate' | 'curvatureAt' | 'basisValues' | 'elevateDegree' | 'paramWarnings'>;

/**
 * The API over an instantiated facade. `evaluate` and `derivative` run in one batch in the core
 * (the λμ-B points on their own kernel, two t per SIMD register; see docs/PERFORMANCE.md).
 */
export function shapeSplinesOn(c: R3Core): ShapeSplines {
  const registry = Registry.fromJson(c.families());
  const degreeOf = (s: CurveSpec): number => s.degree ?? registry.family(s.family)?.defaultDegree ?? 3;
  const params = (p: readonly number[]): Float64Array => Float64Array.from(p);
  return {
    registry,
    evaluate: (s, t) => c.evaluate(s.family, degreeOf(s), params(s.params), flat(s.points), f64(t), 0),
    derivative: (s, t, order) => c.evaluate(s.family, degreeOf(s), params(s.params), flat(s.points), f64(t), order),
    curvature: (s, t) => c.curvatureAt(s.family, degreeOf(s), params(s.params), flat(s.points), f64(t)),
    basis: (family, degree, p, t, order = 0) => c.basisValues(family, degree, params(p), f64(t), order),
    elevate: (degree, p, points) => c.elevateDegree(degree, params(p), flat(points)),
    warnings: (family, degree, p) => c.paramWarnings(family, degree, params(p)),
  };
}
