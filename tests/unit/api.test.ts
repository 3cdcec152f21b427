/** The documented JS API against the mathematics (through the real wasm core in Node). */
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines, Vec3 } from '../../web/src/core/api';
import { isCurveError } from '../../web/src/core/api';
import { CurveSampler } from '../../web/src/core/sampler';
import { loadCore } from './wasm';

let ss: ShapeSplines;
beforeAll(async () => {
  ss = await loadCore();
});

const P: Vec3[] = [
  [0, 0, 0],
  [1, 2, 0.5],
  [3, 2, -0.5],
  [4, 0, 1],
];
const sub = (a: Vec3, b: Vec3): number[] => a.map((x, i) => x - b[i]!);

describe('JS API', () => {
  it('evaluates λμ-B end points and the end derivatives of eq. (2-6)', () => {
    const c = { family: 'lambda_mu', params: [0.7, -1.3], points: P };
    const pts = ss.evaluate(c, [0, 1]);
    expect(Array.from(pts)).toEqual([...P[0]!, ...P[3]!]);
    const d1 = ss.derivative(c, [0, 1], 1);
    sub(P[1]!, P[0]!).forEach((v, i) => expect(d1[i]).toBeCloseTo(3.7 * v, 12));
    sub(P[3]!, P[2]!).forEach((v, i) => expect(d1[3 + i]).toBeCloseTo(1.7 * v, 12));
    const d2 = ss.derivative(c, [0], 2);
    const e = sub(P[2]!, P[1]!).map((v, i) => 6 * (v - 1.7 * sub(P[1]!, P[0]!)[i]!));
    e.forEach((v, i) => expect(d2[i]).toBeCloseTo(v, 11));
  });

  it('basis values sum to one and match λμ-B closed forms', () => {
    const t = [0, 0.25, 0.5, 0.9];
    const b = ss.basis('lambda_mu', 3, [1, -2], t);
    t.forEach((x, j) => {
      const row = Array.from(b.slice(4 * j, 4 * j + 4));
      expect(row.reduce((a, v) => a + v, 0)).toBeCloseTo(1, 14);
      expect(row[0]).toBeCloseTo((1 - x) ** 3 * (1 - x), 14);
      expect(row[3]).toBeCloseTo((1 + 2 - 2 * x) * x ** 3, 14);
    });
  });

  it('curvature of a planar arc is finite; degenerate polygons give NaN, not garbage', () => {
    const k = ss.curvature({ family: 'lambda_mu', params: [0, 0], points: P }, [0, 0.5, 1]);
    expect(Array.from(k).every((v) => Number.isFinite(v) && v > 0)).toBe(true);
    const flat: Vec3[] = [P[0]!, P[0]!, P[0]!, P[0]!];
    const k0 = ss.curvature({ family: 'lambda_mu', params: [0, 0], points: flat }, [0.5]);
    expect(Number.isNaN(k0[0])).toBe(true);
  });

  it('degree elevation: n+2 points whose Bézier curve equals the original', () => {
    const params = [0.5, -1, 2, 0.3];
    const pts: Vec3[] = [[0, 0, 0], [1, 3, 0], [2, -1, 1], [3, 2, 2], [4, 0, 0]];
    const q = ss.elevate(4, params, pts);
    expect(q.length).toBe(18);
    // de Casteljau on Q at t = 0.37 versus the generalized Bernstein curve.
    const t = 0.37;
    let level: number[][] = [];
    for (let i = 0; i < 6; i++) level.push(Array.from(q.slice(3 * i, 3 * i + 3)));
    while (level.length > 1) level = level.slice(1).map((b, i) => b.map((v, k) => (1 - t) * level[i]![k]! + t * v));
    const p = ss.evaluate({ family: 'gen_bernstein', degree: 4, params, points: pts }, [t]);
    level[0]!.forEach((v, k) => expect(p[k]).toBeCloseTo(v, 12));
  });

  it('throws CurveErrors naming parameter, value and range', () => {
    try {
      ss.evaluate({ family: 'lambda_mu', params: [9, 0], points: P }, [0.5]);
      expect.unreachable();
    } catch (e) {
      expect(isCurveError(e)).toBe(true);
      if (!isCurveError(e)) return;
      expect(e.message).toBe('λ = 9 is outside the allowed range [-7, 5]');
      expect([e.code, e.param, e.value, e.min, e.max]).toEqual(['param-out-of-range', 'λ', 9, -7, 5]);
    }
    expect(() => ss.evaluate({ family: 'x', params: [], points: [] }, [0])).toThrow('unknown curve family "x"');
    expect(() => ss.evaluate({ family: 'lambda_mu', params: [0, 0], points: P.slice(0, 3) }, [0])).toThrow(
      'control point coordinates: expected 12 values, got 9',
    );
  });

  it('warns beyond the non-negativity range', () => {
    expect(ss.warnings('lambda_mu', 3, [3, 0])).toEqual([
      'λ = 3 is outside [-3, 1], where the basis is non-negative: the curve may leave the convex hull of its control polygon',
    ]);
    expect(ss.warnings('gen_bernstein', 3, [1, 3, -3])).toEqual([]);
  });

  it('the registry describes both families with the spec ranges', () => {
    const gb = ss.registry.family('gen_bernstein')!;
    expect([gb.minDegree, gb.maxDegree]).toEqual([1, 10]);
    expect(ss.registry.params(gb, 3).map((p) => [p.min, p.max])).toEqual([[-3, 1], [-3, 3], [-3, 1]]);
    expect(ss.registry.params(gb, 10).length).toBe(10);
  });
});

describe('f32 display path', () => {
  // What three.js draws is f32 (`Line2` positions): the core computes in f64 and rounds each
  // coordinate once when it writes a display buffer, so the drawn polyline is within 2⁻²⁴
  // (6·10⁻⁸) relative of the f64 curve — about 0.06 px on a 10⁶ px-wide view.
  it('the R³ line is the f64 samples rounded once to f32 (relative error ≤ 2⁻²⁴)', () => {
    const s = new CurveSampler();
    s.setFamily('lambda_mu', 3);
    s.setTopology(4, false);
    s.setPoints([
      [0.1, 1e-3, 0],
      [1.7, 2.3, 0.5],
      [3.3, 2.9, -0.5],
      [4.1, 0.01, 1.3],
    ]);
    s.setParams([0.7, -1.3]);
    s.update(200, 64);
    const p = s.points;
    const line = s.line;
    const n = p.length / 3;
    expect(n).toBe(200);
    expect(line.length).toBe(6 * (n - 1));
    let worst = 0;
    for (let k = 0; k + 1 < n; k++) {
      for (let c = 0; c < 3; c++) {
        for (const [at, i] of [[6 * k + c, 3 * k + c], [6 * k + 3 + c, 3 * (k + 1) + c]] as const) {
          expect(line[at]).toBe(Math.fround(p[i]!));
          worst = Math.max(worst, Math.abs(line[at]! - p[i]!) / Math.max(Math.abs(p[i]!), 1e-300));
        }
      }
    }
    expect(worst).toBeGreaterThan(0);
    expect(worst).toBeLessThanOrEqual(2 ** -24);
  });
});
