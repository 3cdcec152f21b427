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
import { flat, shapeSplinesOn, type CurveSpec, type ShapeSplines } from './api';
import { flatParams, flatQuats, s3ApiOn, type S3Api, type S3CurveSpec } from './s3api';
import { f64View } from './views';
import { WasmModule } from './wasm';

export const libWasm = new WasmModule('library', lib.default, lib.initSync);

/** Most control points of an R³ curve (the largest family), most points of an S³ curve. */
export const MAX_R3_POINTS = 11;
export const MAX_S3_POINTS = 4096;

/** The parts both batches share: t and the output in wasm memory, read and written through cached views. */
interface Raw {
  tsPtr(count: number): number;
  evaluate(order: number, count: number): number;
  outPtr(): number;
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
    if (pts.length > 3 * MAX_R3_POINTS) throw new RangeError(`at most ${MAX_R3_POINTS} control points; got ${pts.length / 3}`);
    this.control.get(this.r.controlPtr(), pts.length).set(pts);
    this.params.get(this.r.paramsPtr(), c.params.length).set(c.params);
    this.r.setCurve(c.family, this.degreeOf(c), c.params.length);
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
    if (q.length > 4 * MAX_S3_POINTS) throw new RangeError(`at most ${MAX_S3_POINTS} points; got ${q.length / 4}`);
    const p = flatParams(c);
    this.points.get(this.s.pointsPtr(), q.length).set(q);
    this.params.get(this.s.paramsPtr(), p.length).set(p);
    this.s.setCurve(c.kind, q.length / 4, c.kind === 'spline' ? (c.tangentScale ?? 1) : 1);
  }
}

export interface Library {
  /** The R³ API (evaluate in one batch in the core). */
  readonly r3: ShapeSplines;
  /** The S³ API, with evaluate and derivative on the batch evaluator `s3EvaluateBatch`. */
  readonly s3: S3Api;
  /** A new zero-copy R³ batch. */
  r3Batch(): R3Batching;
  /** A new zero-copy S³ batch. */
  s3Batch(): S3Batching;
}

/** Loads the library module (once) and returns its APIs. In Node pass the wasm bytes. */
export async function loadLibrary(wasmBytes?: BufferSource): Promise<Library> {
  await libWasm.load(wasmBytes);
  const r3 = shapeSplinesOn(lib);
  const degreeOf = (c: CurveSpec): number => c.degree ?? r3.registry.family(c.family)?.defaultDegree ?? 3;
  return {
    r3,
    s3: s3ApiOn(lib, lib.s3EvaluateBatch),
    r3Batch: () => new R3Batching(degreeOf),
    s3Batch: () => new S3Batching(),
  };
}
