/** The S³ half of the wasm core (`web/pkg/s3`: the API of chapter 3 and its samplers). */
import init, { initSync, s3KindNumbers, s3KindText } from '../../pkg/s3/shape_splines_s3.js';
import { readS3Kinds } from './s3kinds';
import { WasmModule } from './wasm';

/** The module; once loaded, the core's kind table is in ./s3kinds.ts. */
export const s3Wasm = new WasmModule('S³', init, initSync, () => readS3Kinds(s3KindNumbers(), s3KindText()));
