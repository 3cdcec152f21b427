/** The global spline parameter of the R³ plots' samples (web/src/figure/globalParameter.ts). */
import { describe, expect, it } from 'vitest';
import { globalParameter } from '../../web/src/figure/globalParameter';

describe('globalParameter', () => {
  it('runs over [0, ΣΔ], each segment over its own span, with the joints shared', () => {
    const spans = [1, 0.5, 2];
    const per = 5;
    const u = globalParameter(per, spans);
    expect(u.length).toBe(15);
    expect(u[0]).toBe(0);
    expect(u[per - 1]).toBeCloseTo(1, 6);
    expect(u[per]).toBeCloseTo(1, 6); // segment 1 starts where segment 0 ends
    expect(u[2 * per - 1]).toBeCloseTo(1.5, 6);
    expect(u[3 * per - 1]).toBeCloseTo(3.5, 6);
    expect(u[2 * per + 2]).toBeCloseTo(1.5 + 0.5 * 2, 6); // t = 1/2 of the span-2 segment
    for (let j = 0; j < spans.length; j++) {
      for (let k = 1; k < per; k++) expect(u[j * per + k]! - u[j * per + k - 1]!).toBeCloseTo(spans[j]! / (per - 1), 6);
    }
  });

  it('gives u = segment index + t for unit spans, and reuses a buffer of the right length', () => {
    const out = new Float32Array(8);
    const u = globalParameter(4, [1, 1], out);
    expect(u).toBe(out);
    expect(Array.from(u)).toEqual([0, 1 / 3, 2 / 3, 1, 1, 4 / 3, 5 / 3, 2].map(Math.fround));
    expect(globalParameter(4, [1, 1, 1], out)).not.toBe(out);
  });
});
