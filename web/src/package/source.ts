/**
 * Where the package's loaders find the library module (`web/pkg/lib`, the whole API, built
 * with cargo feature `api`). A caller may pass bytes, a compiled module, a URL or a
 * `Response`. Without one, in Node the file beside the package's modules is read from disk
 * (Node's `fetch` does not read `file:` URLs); in a browser or a bundler the loader fetches
 * the same file, which a bundler sees through the `new URL(…, import.meta.url)` below and
 * emits as an asset.
 */
import type { WasmSource } from '../core/wasm.js';

export type { WasmSource } from '../core/wasm.js';

/** The library module's wasm file (`dist-lib/pkg/lib` in the package, `web/pkg/lib` in the repository). */
export const LIBRARY_WASM = new URL('../../pkg/lib/shape_splines_lib_bg.wasm', import.meta.url);

interface NodeProcess {
  versions?: { node?: string };
}

/** True in Node (and runtimes that pose as it). */
export function inNode(): boolean {
  const p = (globalThis as { process?: NodeProcess }).process;
  return typeof p?.versions?.node === 'string';
}

/**
 * The source to instantiate: the caller's, or — in Node, for none or a `file:` URL or a path
 * — the file's bytes; elsewhere the URL of the module beside the package (fetched).
 */
export async function librarySource(source?: WasmSource): Promise<WasmSource> {
  if (!inNode()) return source ?? LIBRARY_WASM;
  const given = source ?? LIBRARY_WASM;
  const file = typeof given === 'string' && /^file:/i.test(given) ? new URL(given) : given;
  const isFile = file instanceof URL ? file.protocol === 'file:' : typeof file === 'string' && !/^[a-z][a-z0-9+.-]*:\/\//i.test(file);
  if (!isFile) return file;
  // A variable specifier: bundlers for the browser leave Node's module alone.
  const fsName = 'node:fs/promises';
  const fs = (await import(/* @vite-ignore */ fsName)) as { readFile(path: URL | string): Promise<Uint8Array> };
  return fs.readFile(file as URL | string);
}
