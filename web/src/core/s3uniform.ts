/**
 * Zero-copy uniform sampling of an Algorithm-1 curve (thesis 3.1.2): the control points and λ
 * are written into wasm memory, the curve is sampled there at t_k = k/(samples − 1) by the
 * fast path (`wasm/src/js/uniform.rs`), and the samples are read through a cached
 * `Float64Array` view — no array crosses the boundary, nothing is allocated per call once the
 * buffer has its size.
 *
 * In the library module (`web/pkg/lib`): load it first (`await loadLibrary()`,
 * web/src/core/batch.ts).
 *
 * ```ts
 * await loadLibrary();
 * const u = new S3UniformSampling();
 * u.setCurve(points, lambdas);          // degree n = points.length − 1, n λ's
 * const q = u.sample(1024);             // view: wxyz per sample, valid until the next call
 * ```
 */
import { S3UniformSampler } from '../../pkg/lib/shape_splines_lib.js';
import { libWasm } from './batch.js';
import type { Quat } from './s3core.js';
import { f64View } from './views.js';

/** Most control points (degree 10 + 1). */
export const MAX_UNIFORM_POINTS = 11;

export class S3UniformSampling {
  private readonly s = new S3UniformSampler();
  private readonly pointsIn = f64View(libWasm);
  private readonly paramsIn = f64View(libWasm);
  private readonly out = f64View(libWasm);
  private degree = 0;

  /** Writes the control points (wxyz, normalised by the core) and λ1..λn; n = points − 1. */
  setCurve(points: readonly Quat[] | Float64Array, lambdas: readonly number[]): void {
    const flat = points instanceof Float64Array ? points : Float64Array.from(points.flat());
    const count = flat.length / 4;
    if (!Number.isInteger(count) || count < 2 || count > MAX_UNIFORM_POINTS) {
      throw new RangeError(`an Algorithm-1 curve takes 2 to ${MAX_UNIFORM_POINTS} control points (wxyz each); got ${flat.length} numbers`);
    }
    if (lambdas.length !== count - 1) throw new RangeError(`degree ${count - 1} takes ${count - 1} shape parameters; got ${lambdas.length}`);
    this.pointsIn.get(this.s.pointsPtr(), 4 * MAX_UNIFORM_POINTS).set(flat);
    this.paramsIn.get(this.s.paramsPtr(), MAX_UNIFORM_POINTS - 1).set(lambdas);
    this.degree = count - 1;
  }

  /**
   * Samples the curve at `samples` uniform t (2 ≤ samples ≤ 10⁶) and returns the view on the
   * result (wxyz per sample). Throws a CurveError (bad points, λ out of range, antipodal
   * neighbours). The view stays valid until the next call or until wasm memory grows.
   */
  sample(samples: number): Float64Array {
    if (this.degree === 0) throw new RangeError('setCurve first');
    const len = this.s.sample(this.degree, samples);
    return this.out.get(this.s.outPtr(), len);
  }
}
