/**
 * Typed-array views on wasm memory, cached: a view is re-created only when the pointer or
 * length changed or wasm memory grew (which detaches every view on the old buffer). Reading a
 * wasm output through a view copies nothing.
 */
import type { WasmModule } from './wasm.js';

type ArrayCtor<T> = { new (buffer: ArrayBuffer, byteOffset: number, length: number): T };

export class WasmView<T extends Float32Array | Float64Array> {
  private view: T | undefined;
  private ptr = -1;
  private len = -1;

  constructor(
    private readonly ctor: ArrayCtor<T>,
    private readonly module: WasmModule,
  ) {}

  /** The view at `ptr` of `len` elements; the same object while nothing changed. */
  get(ptr: number, len: number): T {
    const buffer = this.module.linearMemory().buffer as ArrayBuffer;
    if (!this.view || this.view.buffer !== buffer || ptr !== this.ptr || len !== this.len) {
      this.view = new this.ctor(buffer, ptr, len);
      this.ptr = ptr;
      this.len = len;
    }
    return this.view;
  }
}

/** A cached `Float32Array` view on the memory of `module`. */
export const f32View = (module: WasmModule): WasmView<Float32Array> => new WasmView(Float32Array, module);
/** A cached `Float64Array` view on the memory of `module`. */
export const f64View = (module: WasmModule): WasmView<Float64Array> => new WasmView(Float64Array, module);
