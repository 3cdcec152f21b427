/** Loads the built wasm core in Node for the unit suites: the R³ and the S³ half. */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { loadShapeSplines, type ShapeSplines } from '../../web/src/core/api';
import { loadS3, type S3Api } from '../../web/src/core/s3api';

const bytes = (half: 'r3' | 's3'): Uint8Array<ArrayBuffer> => new Uint8Array(readFileSync(resolve(import.meta.dirname, `../../web/pkg/${half}/shape_splines_${half}_bg.wasm`)));

/** The R³ API (`web/pkg/r3`). */
export function loadCore(): Promise<ShapeSplines> {
  return loadShapeSplines(bytes('r3'));
}

/** The S³ API (`web/pkg/s3`). */
export function loadS3Core(): Promise<S3Api> {
  return loadS3(bytes('s3'));
}
