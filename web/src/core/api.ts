/**
 * The R³ API on the viewer's module (`web/pkg/r3`): `loadShapeSplines`. The API itself —
 * its types and `shapeSplinesOn` — is ./r3api.ts, which the package (`shape-splines`, over
 * the library module) shares.
 */
import * as core from '../../pkg/r3/shape_splines_r3.js';
import { shapeSplinesOn, type ShapeSplines } from './r3api';
import { r3Wasm } from './wasm_r3';

export * from './r3api';

/** Loads the wasm core (once) and returns the API. In Node pass the wasm bytes. */
export async function loadShapeSplines(wasmBytes?: BufferSource): Promise<ShapeSplines> {
  await r3Wasm.load(wasmBytes);
  return shapeSplinesOn(core);
}
