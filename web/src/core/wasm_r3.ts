/** The R³ half of the wasm core (`web/pkg/r3`: the API of chapters 1–2 and the sampler). */
import init, { initSync } from '../../pkg/r3/shape_splines_r3.js';
import { WasmModule } from './wasm';

export const r3Wasm = new WasmModule('R³', init, initSync);
