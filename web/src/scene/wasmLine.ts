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

  constructor(color: string, linewidth: number, opts: { opacity?: number } = {}) {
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

  /** Points the line at `segments` (6 floats per segment: start xyz, end xyz). */
  update(segments: Float32Array): void {
    if (!this.buffer || this.buffer.array !== segments) {
      // Drop the GPU buffers of the old attributes before replacing them.
      if (this.buffer) this.geometry.dispose();
      this.buffer = new InstancedInterleavedBuffer(segments, 6, 1);
      this.geometry.setAttribute('instanceStart', new InterleavedBufferAttribute(this.buffer, 3, 0));
      this.geometry.setAttribute('instanceEnd', new InterleavedBufferAttribute(this.buffer, 3, 3));
    } else {
      this.buffer.needsUpdate = true;
    }
    this.geometry.instanceCount = segments.length / 6;
  }

  setResolution(width: number, height: number): void {
    this.material.resolution.set(width, height);
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
