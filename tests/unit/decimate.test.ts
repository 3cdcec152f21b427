/** M4 decimation of plot polylines (web/src/ui/decimate.ts): the same pixels, ≤ 4 points per column. */
import { describe, expect, it } from 'vitest';
import { m4 } from '../../web/src/ui/decimate';
import { rng } from './rng';

describe('M4 decimation', () => {
  it('keeps first, last, lowest and highest of every pixel column, in order, at most four per column', () => {
    const r = rng(3);
    for (const [count, width] of [[3600, 250], [10_000, 97], [500, 400], [2, 10]] as const) {
      const xs = Array.from({ length: count }, (_, j) => (j / (count - 1)) * width);
      const ys = Array.from({ length: count }, (_, j) => Math.sin(j / 37) + 0.3 * (r() - 0.5) + (j % 613 === 0 ? 5 : 0));
      const out: [number, number][] = [];
      const n = m4(count, (j) => xs[j]!, (j) => ys[j]!, (x, y) => out.push([x, y]));
      expect(n).toBe(out.length);
      expect(out[0]).toEqual([xs[0], ys[0]]);
      expect(out[out.length - 1]).toEqual([xs[count - 1], ys[count - 1]]);
      for (let k = 1; k < out.length; k++) expect(out[k]![0]).toBeGreaterThanOrEqual(out[k - 1]![0]);
      const columns = new Map<number, { ys: number[]; kept: number[] }>();
      xs.forEach((x, j) => {
        const c = Math.floor(x);
        const e = columns.get(c) ?? { ys: [], kept: [] };
        e.ys.push(ys[j]!);
        columns.set(c, e);
      });
      for (const [x, y] of out) columns.get(Math.floor(x))!.kept.push(y);
      for (const [c, e] of columns) {
        expect(e.kept.length, `column ${c}`).toBeLessThanOrEqual(4);
        expect(Math.min(...e.kept)).toBe(Math.min(...e.ys));
        expect(Math.max(...e.kept)).toBe(Math.max(...e.ys));
      }
      expect(out.length).toBeLessThanOrEqual(4 * (width + 1));
    }
  });

  it('skips non-finite values as a canvas path does', () => {
    const ys = [0, NaN, 1, Infinity, 2];
    const out: number[] = [];
    m4(5, (j) => j * 10, (j) => ys[j]!, (_, y) => out.push(y));
    expect(out).toEqual([0, 1, 2]);
  });
});
