/**
 * A line fed from wasm memory survives memory growth (scene/wasmLine.ts `revive`): growth
 * detaches every view on the old buffer — here a transfer detaches it — and before the next
 * draw the line takes a fresh view of the same data from its source, so it does not upload an
 * empty buffer (the blank curve seen with ten figures on one page).
 */
import { describe, expect, it } from 'vitest';
import type { InterleavedBufferAttribute } from 'three';
import { WasmLine } from '../../web/src/scene/wasmLine';

const attr = (l: WasmLine) => l.geometry.getAttribute('instanceStart') as InterleavedBufferAttribute;

describe('WasmLine', () => {
  it('takes a fresh view from its source when its view was detached, and only then', () => {
    let memory = new ArrayBuffer(48);
    const data = [0, 0, 0, 1, 2, 3, 1, 2, 3, 4, 5, 6];
    new Float32Array(memory).set(data);
    const view = () => new Float32Array(memory, 0, 12);
    const line = new WasmLine('#000', 1);
    line.update(view(), view);
    const first = attr(line).data.array;
    line.revive();
    expect(attr(line).data.array).toBe(first); // not detached: nothing to do
    // "Memory grows": the old buffer is detached, its contents live on in a new one.
    const grown = new ArrayBuffer(96);
    new Uint8Array(grown).set(new Uint8Array(memory));
    structuredClone(memory, { transfer: [memory] });
    expect(first.byteLength).toBe(0);
    memory = grown;
    line.revive();
    const revived = attr(line).data.array as Float32Array;
    expect(revived === first).toBe(false);
    expect(Array.from(revived)).toEqual(data);
    expect(line.geometry.instanceCount).toBe(2);
    line.dispose();
  });

  it('a hidden line or one without a source is left alone', () => {
    const memory = new ArrayBuffer(24);
    const line = new WasmLine('#000', 1);
    line.update(new Float32Array(memory, 0, 6));
    structuredClone(memory, { transfer: [memory] });
    line.revive();
    expect(attr(line).data.array.byteLength).toBe(0);
    line.dispose();
  });
});
