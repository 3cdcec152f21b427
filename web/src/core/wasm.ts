/**
 * Loading the wasm core. The facade is built in two halves (`wasm/Cargo.toml`, features
 * `r3` and `s3`): the R³ app loads only `web/pkg/r3`, the S³ app only `web/pkg/s3`, the
 * teaching page each when its first figure of that kind mounts. In the browser a module is
 * fetched next to the bundle (vite emits it as an asset; nothing comes from the network
 * beyond the app's own build). In Node (the vitest suites) the caller passes its bytes; the
 * package's loaders (web/src/package) read the library module's file themselves.
 */

/**
 * Where a module comes from: its bytes or a compiled module (instantiated at once), or a URL,
 * a path or a `Response` (fetched and instantiated by wasm-bindgen's loader).
 */
export type WasmSource = BufferSource | WebAssembly.Module | URL | string | Response;

/** Bytes or a compiled module (instantiated at once), or undefined for a source to fetch. */
function asBytes(s: WasmSource): BufferSource | WebAssembly.Module | undefined {
  return s instanceof ArrayBuffer || ArrayBuffer.isView(s) || s instanceof WebAssembly.Module ? (s as BufferSource | WebAssembly.Module) : undefined;
}

type Init = (options?: { module_or_path?: unknown }) => Promise<{ memory: WebAssembly.Memory }>;
type InitSync = (options: { module: BufferSource | WebAssembly.Module }) => { memory: WebAssembly.Memory };

/** One half of the core: instantiated once, then its linear memory. */
export class WasmModule {
  private memory: WebAssembly.Memory | undefined;
  private pending: Promise<WebAssembly.Memory> | undefined;

  constructor(
    private readonly name: string,
    private readonly init: Init,
    private readonly initSync: InitSync,
    /** Runs once, right after instantiation (the S³ module reads its kind table). */
    private readonly onLoad: () => void = () => {},
  ) {}

  /**
   * Instantiates the module once: from `source` if given (bytes at once; a URL, path or
   * `Response` through wasm-bindgen's fetch), else from the file beside the glue (browser).
   */
  load(source?: WasmSource): Promise<WebAssembly.Memory> {
    if (this.memory) return Promise.resolve(this.memory);
    const bytes = source === undefined ? undefined : asBytes(source);
    if (bytes) {
      this.memory = this.initSync({ module: bytes }).memory;
      this.onLoad();
      return Promise.resolve(this.memory);
    }
    this.pending ??= this.init(source === undefined ? undefined : { module_or_path: source }).then((out) => {
      this.memory = out.memory;
      this.onLoad();
      return out.memory;
    });
    return this.pending;
  }

  /** Size of the module's linear memory in bytes (0 before it is loaded). */
  bytes(): number {
    return this.memory?.buffer.byteLength ?? 0;
  }

  /** The instantiated module's linear memory (throws when `load` has not run). */
  linearMemory(): WebAssembly.Memory {
    if (!this.memory) throw new Error(`the ${this.name} wasm core is not loaded: await its loader first`);
    return this.memory;
  }
}
