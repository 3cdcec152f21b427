/**
 * The library build of the core (`web/pkg/lib`, cargo feature `api`): both halves of the
 * facade and the batch evaluators of issue 12, for programs that use Shape Splines without
 * the viewer (the viewer's modules `web/pkg/r3` and `web/pkg/s3` stay within their size
 * budget without them; docs/PERFORMANCE.md says what each module holds).
 *
 * ```ts
 * const lib = await loadLibrary();                 // in Node: loadLibrary(wasmBytes)
 * lib.s3.evaluate(curve, ts);                      // the S³ API, evaluate on the fast kernels
 * const b = lib.s3Batch();                         // zero copy: t and output in wasm memory
 * b.setCurve(curve);
 * b.t(n).set(ts);                                  // write n parameters through a view
 * const q = b.evaluate(0, n);                      // view: wxyz per t, valid until the next call
 * ```
 */
import * as lib from '../../pkg/lib/shape_splines_lib.js';
import { flat, shapeSplinesOn, type CurveSpec, type ShapeSplines } from './r3api.js';
import { flatParams, flatQuats, s3ApiOn, type S3Api, type S3CurveSpec } from './s3core.js';
import { r3ConstructionsOn, type R3Constructions } from './r3constructions.js';
import { s3ConstructionsOn, type S3Constructions } from './s3constructions.js';
import { s3ArenaOn, type ArenaInput, type ArenaResult } from './s3arena.js';
import { f64View } from './views.js';
import { WasmModule, type WasmSource } from './wasm.js';

export const libWasm = new WasmModule('library', lib.default, lib.initSync);

/** The parts both batches share: t and the output in wasm memory, read and written through cached views. */
interface Raw {
  tsPtr(count: number): number;
  evaluate(order: number, count: number): number;
  outPtr(): number;
  maxPoints(): number;
  maxParams(): number;
}

class Batch {
  private readonly tsView = f64View(libWasm);
  private readonly outView = f64View(libWasm);
  constructor(protected readonly raw: Raw) {}

  /** A view of room for `count` parameter values t to write into (valid until `evaluate`). */
  t(count: number): Float64Array {
    return this.tsView.get(this.raw.tsPtr(count), count);
  }

  /**
   * Points (order 0) or derivatives at the first `count` t written through `t`: a view on
   * the output, valid until the next call (or until wasm memory grows). Throws a CurveError.
   */
  evaluate(order: number, count: number): Float64Array {
    const len = this.raw.evaluate(order, count);
    return this.outView.get(this.raw.outPtr(), len);
  }

  /** `t` into wasm memory, evaluated there, the output copied out: the copying call. */
  protected copyAt(t: ArrayLike<number>, order: number): Float64Array {
    this.t(t.length).set(t);
    return this.evaluate(order, t.length).slice();
  }

  /** Refuses inputs larger than the buffers in wasm memory (before anything is written). */
  protected fits(points: number, params: number): void {
    if (points > this.raw.maxPoints()) throw new RangeError(`at most ${this.raw.maxPoints()} points; got ${points}`);
    if (params > this.raw.maxParams()) throw new RangeError(`at most ${this.raw.maxParams()} parameters; got ${params}`);
  }
}

/** An R³ curve of any family evaluated at many t in wasm memory (xyz per t). */
export class R3Batching extends Batch {
  private readonly r: lib.R3Batch;
  private readonly control = f64View(libWasm);
  private readonly params = f64View(libWasm);
  constructor(private readonly degreeOf: (c: CurveSpec) => number) {
    const r = new lib.R3Batch();
    super(r);
    this.r = r;
  }

  /** Writes the control points and parameters and builds the curve (validated in the core). */
  setCurve(c: CurveSpec): void {
    const pts = flat(c.points);
    const count = pts.length / 3;
    // A broken coordinate list: the core's own error (the general path checks it).
    if (!Number.isInteger(count)) lib.evaluate(c.family, this.degreeOf(c), Float64Array.from(c.params), pts, new Float64Array(0), 0);
    this.fits(count, c.params.length);
    this.control.get(this.r.controlPtr(), pts.length).set(pts);
    this.params.get(this.r.paramsPtr(), c.params.length).set(c.params);
    this.r.setCurve(c.family, this.degreeOf(c), c.params.length, count);
  }

  /** `evaluate` of the R³ API through this batch: points (order 0) or derivatives at each t, copied out. */
  at(c: CurveSpec, t: ArrayLike<number>, order: 0 | 1 | 2): Float64Array {
    this.setCurve(c);
    return this.copyAt(t, order);
  }
}

/** An S³ curve of any kind evaluated at many t in wasm memory (wxyz per t). */
export class S3Batching extends Batch {
  private readonly s: lib.S3Batch;
  private readonly points = f64View(libWasm);
  private readonly params = f64View(libWasm);
  constructor() {
    const s = new lib.S3Batch();
    super(s);
    this.s = s;
  }

  /** Writes the points and parameters and builds the curve (validated in the core). */
  setCurve(c: S3CurveSpec): void {
    const q = flatQuats(c.points);
    const p = flatParams(c);
    // A broken quaternion list: the core's own error (the general path checks it).
    if (q.length % 4 !== 0) lib.s3EvaluateBatch(c.kind, q, p, 1, new Float64Array(0), 0);
    this.fits(q.length / 4, p.length);
    this.points.get(this.s.pointsPtr(), q.length).set(q);
    this.params.get(this.s.paramsPtr(), p.length).set(p);
    this.s.setCurve(c.kind, q.length / 4, p.length, c.kind === 'spline' ? (c.tangentScale ?? 1) : 1);
  }

  /** `evaluate` of the S³ API through this batch: points (order 0) or derivatives at each t, copied out. */
  at(c: S3CurveSpec, t: ArrayLike<number>, order: 0 | 1 | 2): Float64Array {
    this.setCurve(c);
    return this.copyAt(t, order);
  }
}

export interface Library {
  /** The R³ API; `evaluate` and `derivative` through one internal `R3Batching` (t in, the output out: two copies). */
  readonly r3: ShapeSplines;
  /** The S³ API; `evaluate` and `derivative` through one internal `S3Batching` (the batch evaluators, two copies). */
  readonly s3: S3Api;
  /** The R³ constructions of chapters 1–2 in f64 (`r3constructions.ts`: Bézier points, r‴, τ, Gamma/Beta quantities, joints). */
  readonly r3c: R3Constructions;
  /** A new zero-copy R³ batch. */
  r3Batch(): R3Batching;
  /** A new zero-copy S³ batch. */
  s3Batch(): S3Batching;
  /** Every S³ construction of chapter 3 in f64: the algebra on any quaternion, Algorithm 1's levels, Theorem 1, the spline's quantities (./s3constructions.ts). */
  readonly s3c: S3Constructions;
  /** The rotation-spline arena (issue 16): the S³ methods on the same keyframes and times, sampled and measured (./s3arena.ts). */
  arena(input: ArenaInput): ArenaResult;
}

/**
 * Loads the library module (once) and returns its APIs: from `source` if given (bytes, a
 * compiled module, a URL or a `Response`), else from the file beside the glue — in Node the
 * package's loaders read it (web/src/package); here pass the bytes.
 */
export async function loadLibrary(source?: WasmSource): Promise<Library> {
  await libWasm.load(source);
  const base = shapeSplinesOn(lib);
  const degreeOf = (c: CurveSpec): number => c.degree ?? base.registry.family(c.family)?.defaultDegree ?? 3;
  const r3b = new R3Batching(degreeOf);
  const s3b = new S3Batching();
  const s3 = s3ApiOn(lib, lib.s3EvaluateBatch);
  return {
    r3: { ...base, evaluate: (c, t) => r3b.at(c, t, 0), derivative: (c, t, order) => r3b.at(c, t, order) },
    s3: { ...s3, evaluate: (c, t) => s3b.at(c, t, 0), derivative: (c, t, order) => s3b.at(c, t, order) },
    r3c: r3ConstructionsOn(lib),
    r3Batch: () => new R3Batching(degreeOf),
    s3Batch: () => new S3Batching(),
    s3c: s3ConstructionsOn(lib),
    arena: s3ArenaOn(lib),
  };
}
