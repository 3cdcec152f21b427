/** The S³ half of the wasm core (`web/pkg/s3`: the API of chapter 3 and its samplers). */
import init, { initSync } from '../../pkg/s3/shape_splines_s3.js';
import { WasmModule } from './wasm';

export const s3Wasm = new WasmModule('S³', init, initSync);
