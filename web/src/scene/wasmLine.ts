/**
 * A thick line (three's `Line2` + `LineMaterial`) whose vertex data is a `Float32Array` view
 * on wasm memory in segment layout. The GPU uploads straight from the view: no copy into a
 * JS array. The attribute objects are replaced only when the view itself changes (sample
 * count grew, or wasm memory grew); otherwise an update just flags the buffer.
 */
import { InstancedInterleavedBuffer, InterleavedBufferAttribute } from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

export class WasmLine {
  readonly geometry = new LineGeometry();
  readonly material: LineMaterial;
  readonly object: Line2;
  private buffer: InstancedInterleavedBuffer | undefined;
  /** Where the view came from (a sampler's getter): asked again when the view was detached. */
  private source: (() => Float32Array) | undefined;
  /** A whole upload is flagged and the GPU has not taken it yet (a range must not narrow it). */
  private wholePending = false;
  /** The width asked for (pixels) and the factor it is drawn with (projector mode: > 1). */
  private base: number;
  private factor = 1;

  constructor(color: string, linewidth: number, opts: { opacity?: number } = {}) {
    this.base = linewidth;
    this.material = new LineMaterial({
      color,
      linewidth,
      transparent: opts.opacity !== undefined,
      opacity: opts.opacity ?? 1,
    });
    this.object = new Line2(this.geometry, this.material);
    // The bounding sphere is not recomputed per update (that would walk the data in JS).
    this.object.frustumCulled = false;
  }

  /**
   * Points the line at `segments` (6 floats per segment: start xyz, end xyz); `source` gives
   * the same data again as a fresh view (see {@link revive}). `changed`, the floats
   * [start, end) rewritten since the last update (a local edit), uploads only those: three's
   * `addUpdateRange`, unless a whole upload is still pending; an empty range uploads nothing.
   */
  update(segments: Float32Array, source?: () => Float32Array, changed?: readonly [number, number]): void {
    this.source = source;
    if (!this.buffer || this.buffer.array !== segments) {
      // Drop the GPU buffers of the old attributes before replacing them.
      if (this.buffer) this.geometry.dispose();
      this.buffer = new InstancedInterleavedBuffer(segments, 6, 1);
      this.buffer.onUpload(() => {
        this.wholePending = false;
      });
      this.wholePending = true;
      this.geometry.setAttribute('instanceStart', new InterleavedBufferAttribute(this.buffer, 3, 0));
      this.geometry.setAttribute('instanceEnd', new InterleavedBufferAttribute(this.buffer, 3, 3));
    } else if (changed && !this.wholePending) {
      if (changed[1] > changed[0]) {
        this.buffer.addUpdateRange(changed[0], changed[1] - changed[0]);
        this.buffer.needsUpdate = true;
      }
    } else {
      this.buffer.clearUpdateRanges();
      this.wholePending = true;
      this.buffer.needsUpdate = true;
    }
    this.geometry.instanceCount = segments.length / 6;
  }

  /**
   * Before a draw: when wasm memory grew since the last update (any figure's allocation on
   * the page detaches every view on the old buffer), the GPU would upload from a detached,
   * empty view and draw nothing. The data are still in wasm memory at the same place: the
   * line takes a fresh view of them from its source.
   */
  revive(): void {
    if (!this.source || !this.buffer || !this.object.visible || this.buffer.array.byteLength !== 0) return;
    const fresh = this.source();
    if (fresh.length) this.update(fresh, this.source);
  }

  /** The line's width in pixels (before the factor of {@link setWidthFactor}). */
  setWidth(px: number): void {
    this.base = px;
    this.material.linewidth = px * this.factor;
  }

  /** Draws the line `factor` times as wide (projector mode); 1 is the normal width. */
  setWidthFactor(factor: number): void {
    this.factor = factor;
    this.material.linewidth = this.base * factor;
  }

  setResolution(width: number, height: number): void {
    this.material.resolution.set(width, height);
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
