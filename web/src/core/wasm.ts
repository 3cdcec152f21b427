/**
 * Loading the wasm core. In the browser the module is fetched next to the bundle (vite emits
 * it as an asset; nothing comes from the network beyond the app's own build). In Node (the
 * vitest suites) the caller passes the bytes of `web/pkg/shape_splines_bg.wasm`.
 */
import init, { initSync } from '../../pkg/shape_splines.js';

let memory: WebAssembly.Memory | undefined;

/** Instantiates the wasm module once (browser: fetches it; Node: pass its bytes). */
export async function loadWasm(bytes?: BufferSource): Promise<WebAssembly.Memory> {
  if (memory) return memory;
  const out = bytes ? initSync({ module: bytes }) : await init();
  memory = out.memory;
  return memory;
}

/** The instantiated module's linear memory (throws when `loadWasm` has not run). */
export function wasmMemory(): WebAssembly.Memory {
  if (!memory) throw new Error('the wasm core is not loaded: await loadShapeSplines() first');
  return memory;
}
