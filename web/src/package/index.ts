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
import { librarySource, type WasmSource } from './source.js';

export { isCurveError, type CurveError, type CurveSpec, type ShapeSplines, type Vec3, type R3Core } from '../core/r3api.js';
export type { Registry, FamilySpec, ParamSpec, Scope, Topology } from '../families.js';
export { MAX_POINTS } from '../families.js';
export { R3Batching, type Library } from '../core/batch.js';
export { LIBRARY_WASM, type WasmSource } from './source.js';

/** The R³ API of the package: `evaluate` and `derivative` in one batch on the core's kernels, and zero-copy batches. */
export interface ShapeSplinesLibrary extends ShapeSplines {
  /** A new zero-copy batch (t and the output in wasm memory, read through views). */
  batch(): R3Batching;
}

/**
 * Loads the library module once (from `source`: bytes, a compiled module, a URL or a
 * `Response`; without it the file beside this module) and returns the R³ API.
 */
export async function loadShapeSplines(source?: WasmSource): Promise<ShapeSplinesLibrary> {
  const lib = await loadAll(source);
  return { ...lib.r3, batch: () => lib.r3Batch() };
}

/** Both APIs (`r3`, `s3`) and the batches over the one library module. */
export async function loadAll(source?: WasmSource): Promise<Library> {
  return loadLibrary(await librarySource(source));
}
