/**
 * The S³ API on the viewer's module (`web/pkg/s3`): `loadS3`. The API itself — its types and
 * `s3ApiOn` — is ./s3core.ts, which the package (`shape-splines/s3`, over the library module)
 * shares.
 */
import * as core from '../../pkg/s3/shape_splines_s3.js';
import { s3ApiOn, type S3Api } from './s3core';
import { s3Wasm } from './wasm_s3';

export * from './s3core';

/** Loads the wasm core (once) and returns the S³ API. In Node pass the wasm bytes. */
export async function loadS3(wasmBytes?: BufferSource): Promise<S3Api> {
  await s3Wasm.load(wasmBytes);
  return s3ApiOn(core);
}
