/** The S³ JS API and sampler against the mathematics, through the real wasm core in Node. */
import { beforeAll, describe, expect, it } from 'vitest';
import { isCurveError } from '../../web/src/core/errors';
import { type Quat, type S3Api, type S3CurveSpec } from '../../web/src/core/s3api';
import { PROBE, S3CurveSampler } from '../../web/src/core/s3sampler';
import { S3UniformSampling } from '../../web/src/core/s3uniform';
import { libWasm, loadLibrary, type Library } from '../../web/src/core/batch';
import { s3Wasm } from '../../web/src/core/wasm_s3';
import { brokenJoints } from '../../web/src/figure/s3joints';
import { buildS3Presets } from '../../web/src/presets_s3';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { loadS3Core } from './wasm';

let s3: S3Api;
/** The library module (web/pkg/lib): the fast uniform sampler lives there. */
let lib: Library;
beforeAll(async () => {
  s3 = await loadS3Core();
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
});

type Q = [number, number, number, number];
const norm = (q: ArrayLike<number>): number => Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
const unit = (q: ArrayLike<number>): Q => {
  const n = norm(q);
  return [q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n];
};
const mul = (a: ArrayLike<number>, b: ArrayLike<number>): Q => [
  a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]! - a[3]! * b[3]!,
  a[0]! * b[1]! + a[1]! * b[0]! + a[2]! * b[3]! - a[3]! * b[2]!,
  a[0]! * b[2]! + a[2]! * b[0]! + a[3]! * b[1]! - a[1]! * b[3]!,
  a[0]! * b[3]! + a[3]! * b[0]! + a[1]! * b[2]! - a[2]! * b[1]!,
];
const conj = (q: ArrayLike<number>): Q => [q[0]!, -q[1]!, -q[2]!, -q[3]!];
const quats = (flat: Float64Array): Q[] => Array.from({ length: flat.length / 4 }, (_, i) => [flat[4 * i]!, flat[4 * i + 1]!, flat[4 * i + 2]!, flat[4 * i + 3]!]);
const dist = (a: ArrayLike<number>, b: ArrayLike<number>): number => Math.hypot(...Array.from({ length: a.length }, (_, k) => a[k]! - b[k]!));

/** A deterministic pseudo-random generator (mulberry32). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** `count` points within `spread` (radians, per step) of each other: a random walk on S³. */
function walk(r: () => number, count: number, step = 0.9): Q[] {
  let q = unit([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]);
  const out = [q];
  for (let i = 1; i < count; i++) {
    const v = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const d = v.reduce((s, x, k) => s + x * q[k]!, 0);
    const u = unit(v.map((x, k) => x - d * q[k]!));
    const a = (0.2 + 0.8 * r()) * step;
    q = unit(q.map((x, k) => Math.cos(a) * x + Math.sin(a) * u[k]!));
    out.push(q);
  }
  return out;
}

const ts = (n: number, lo = 0, hi = 1): number[] => Array.from({ length: n + 1 }, (_, k) => lo + ((hi - lo) * k) / n);

function randomCurves(r: () => number): S3CurveSpec[] {
  const out: S3CurveSpec[] = [];
  for (let n = 1; n <= 10; n++) {
    const specs = s3.params('bezier', n + 1);
    out.push({ kind: 'bezier', points: walk(r, n + 1), lambdas: specs.map((p) => p.min + (p.max - p.min) * r()) });
  }
  for (let m = 1; m <= 6; m++) {
    out.push({ kind: 'spline', points: walk(r, m + 1), lambdas: Array.from({ length: m }, () => [-2.5 + 3.5 * r(), -3 + 6 * r(), -2.5 + 3.5 * r()]), tangentScale: 0.2 + r() });
  }
  out.push({ kind: 'cumulative', points: walk(r, 4), lambda: -3 + 4 * r(), mu: -3 + 4 * r() });
  return out;
}

const domainEnd = (c: S3CurveSpec): number => (c.kind === 'spline' ? s3.knots(c).at(-1)! : 1);

describe('S³ API', () => {
  it('every output is unit, and curves interpolate their end points (splines: every data point at its knot)', () => {
    const r = rng(1);
    for (let round = 0; round < 5; round++) {
      for (const c of randomCurves(r)) {
        const q = s3.evaluate(c, ts(200, 0, domainEnd(c)));
        for (const p of quats(q)) expect(Math.abs(norm(p) - 1)).toBeLessThan(1e-12);
        const pts = c.points as Q[];
        const u = (i: number): Q => unit(pts[i]!);
        if (c.kind === 'spline') {
          const k = s3.knots(c);
          quats(s3.evaluate(c, k)).forEach((p, i) => expect(dist(p, u(i))).toBeLessThan(1e-12));
        } else {
          const [a, b] = quats(s3.evaluate(c, [0, 1]));
          expect(dist(a!, u(0))).toBeLessThan(1e-15);
          expect(dist(b!, u(pts.length - 1))).toBeLessThan(1e-12);
        }
      }
    }
  });

  it('end tangents and derivatives agree with central differences; ω = q⁻¹q′ is pure with |ω| = |q′|', () => {
    const r = rng(2);
    const h = 1e-6;
    for (const c of randomCurves(r)) {
      const end = domainEnd(c);
      const { start, end: last } = s3.endTangents(c);
      if (c.kind !== 'spline') {
        // Through the ends (the curves extrapolate beyond [0, 1]).
        const [a, b] = quats(s3.evaluate(c, [-h, h]));
        const fd0 = a!.map((x, k) => (b![k]! - x) / (2 * h));
        expect(dist(fd0, start)).toBeLessThan(1e-6 * (1 + norm(start)));
        const [c1, d1] = quats(s3.evaluate(c, [1 - h, 1 + h]));
        const fd1 = c1!.map((x, k) => (d1![k]! - x) / (2 * h));
        expect(dist(fd1, last)).toBeLessThan(1e-6 * (1 + norm(last)));
      } else {
        // One-sided at the ends of the spline's domain (u is clamped to it).
        const [a, b, c2] = quats(s3.evaluate(c, [0, h, 2 * h]));
        const fd0 = a!.map((x, k) => (-3 * x + 4 * b![k]! - c2![k]!) / (2 * h));
        expect(dist(fd0, start)).toBeLessThan(1e-5 * (1 + norm(start)));
        const [x0, x1, x2] = quats(s3.evaluate(c, [end - 2 * h, end - h, end]));
        const fd1 = x2!.map((x, k) => (3 * x - 4 * x1![k]! + x0![k]!) / (2 * h));
        expect(dist(fd1, last)).toBeLessThan(1e-5 * (1 + norm(last)));
      }
      for (const t of [0.13, 0.5, 0.77].map((x) => x * end)) {
        const [a, b] = quats(s3.evaluate(c, [t - h, t + h]));
        const d = s3.derivative(c, [t], 1);
        const fd = a!.map((x, k) => (b![k]! - x) / (2 * h));
        expect(dist(fd, d)).toBeLessThan(1e-5 * (1 + norm(d)));
        const q = s3.evaluate(c, [t]);
        const w = s3.angularVelocity(c, [t]);
        const omega = mul(conj(q), d);
        expect(Math.abs(omega[0])).toBeLessThan(1e-12 * (1 + norm(d)));
        expect(dist(omega.slice(1), w)).toBeLessThan(1e-12 * (1 + norm(d)));
        expect(Math.abs(Math.hypot(...w) - norm(d))).toBeLessThan(1e-12 * (1 + norm(d)));
      }
    }
  });

  it('the cumulative curve: end tangents (3+λ)q0 ln(q0⁻¹q1), (3+μ)q3 ln(q2⁻¹q3), and Q″ against differences of Q′', () => {
    const r = rng(3);
    for (let k = 0; k < 20; k++) {
      const c: S3CurveSpec = { kind: 'cumulative', points: walk(r, 4), lambda: -3 + 4 * r(), mu: -3 + 4 * r() };
      const p = (c.points as Q[]).map(unit);
      const ln = (q: Q): Q => {
        const v = Math.hypot(q[1], q[2], q[3]);
        const th = Math.atan2(v, q[0]);
        return [0, (q[1] * th) / v, (q[2] * th) / v, (q[3] * th) / v];
      };
      const e0 = mul(p[0]!, ln(mul(conj(p[0]!), p[1]!))).map((x) => (3 + c.lambda) * x);
      const e1 = mul(p[3]!, ln(mul(conj(p[2]!), p[3]!))).map((x) => (3 + c.mu) * x);
      const { start, end } = s3.endTangents(c);
      expect(dist(start, e0)).toBeLessThan(1e-12);
      expect(dist(end, e1)).toBeLessThan(1e-12);
      const h = 1e-5;
      for (const t of [0.2, 0.5, 0.9]) {
        const d = quats(s3.derivative(c, [t - h, t + h], 1));
        const fd = d[0]!.map((x, i) => (d[1]![i]! - x) / (2 * h));
        const d2 = s3.derivative(c, [t], 2);
        expect(dist(fd, d2)).toBeLessThan(1e-6 * (1 + norm(d2)));
      }
    }
  });

  it('with all λ = 0, Algorithm 1 is the slerp de Casteljau (Shoemake) curve on the Bernstein-elevated points', () => {
    const r = rng(4);
    for (let n = 1; n <= 6; n++) {
      const pts = walk(r, n + 1);
      const c: S3CurveSpec = { kind: 'bezier', points: pts, lambdas: new Array(n).fill(0) };
      // Q⁰_k = Slerp(P_{k−1}, P_k, (n+1−k)/(n+1)), computed through the API's point slerp.
      const elevated: Q[] = [pts[0]!];
      for (let k = 1; k <= n; k++) elevated.push(quats(s3.slerpPoints(pts[k - 1]!, pts[k]!, [(n + 1 - k) / (n + 1)]))[0]!);
      elevated.push(pts[n]!);
      for (const t of [0.1, 0.35, 0.6, 0.95]) {
        let level = elevated;
        while (level.length > 1) level = level.slice(1).map((b, j) => quats(s3.slerpPoints(level[j]!, b, [t]))[0]!);
        expect(dist(s3.evaluate(c, [t]), level[0]!)).toBeLessThan(1e-13);
      }
    }
  });

  it('the thesis examples: interpolation, unit norm and the fourth component as the thesis states', () => {
    const ex = s3.examples;
    for (const e of [ex.example1, ex.example2]) {
      expect(e.sets.map((s) => s.name)).toEqual(['A', 'B (text)', 'B (caption)', 'C', 'D']);
      for (const set of e.sets) {
        const c: S3CurveSpec = { kind: 'bezier', points: e.points, lambdas: set.lambdas };
        const q = quats(s3.evaluate(c, ts(500)));
        for (const p of q) {
          expect(p[3]).toBe(0);
          expect(Math.abs(norm(p) - 1)).toBeLessThan(1e-14);
        }
        expect(dist(q[0]!, unit(e.points[0]!))).toBeLessThan(1e-15);
        expect(dist(q[500]!, unit(e.points[3]!))).toBeLessThan(1e-15);
        // In the w = 0 view the curve lies on the unit sphere of R³: every sampled point, and
        // every control point.
        for (const pts of [q, c.points]) {
          const p = s3.project(pts, 'w0');
          expect(p.length).toBe(3 * pts.length);
          for (let i = 0; i < pts.length; i++) {
            expect(Math.abs(Math.hypot(p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!) - 1), `${e === ex.example1 ? 1 : 2} ${set.name} #${i}`).toBeLessThanOrEqual(1e-12);
          }
        }
      }
    }
    // Outside the box: warnings for 1 B (both readings), 1 D, 2 D; none for 1 A, 1 C.
    const warn = (e: typeof ex.example1, name: string): number => s3.warnings({ kind: 'bezier', points: e.points, lambdas: e.sets.find((s) => s.name === name)!.lambdas }).length;
    expect([warn(ex.example1, 'A'), warn(ex.example1, 'B (text)'), warn(ex.example1, 'B (caption)'), warn(ex.example1, 'C'), warn(ex.example1, 'D')]).toEqual([0, 1, 1, 0, 1]);
    expect(warn(ex.example2, 'D')).toBe(2);
    for (const set of ex.example3.sets) {
      const c: S3CurveSpec = { kind: 'spline', points: ex.example3.points, lambdas: set.segments };
      const k = s3.knots(c);
      expect(k.length).toBe(6);
      quats(s3.evaluate(c, k)).forEach((p, i) => expect(dist(p, unit(ex.example3.points[i]!))).toBeLessThan(1e-15));
      for (const p of quats(s3.evaluate(c, ts(600, 0, k[5]!)))) {
        expect(p[3]).toBe(0);
        expect(Math.abs(norm(p) - 1)).toBeLessThan(1e-12);
      }
      const g = s3.g1Residuals(c);
      expect(g.length).toBe(4);
      for (const x of g) expect(x >= 0 && x <= 1e-9).toBe(true);
    }
    // The cumulative curve of Example 1's points leaves z = 0 (MATH.md: by up to 0.08).
    const z = quats(s3.evaluate({ kind: 'cumulative', points: ex.example1.points, lambda: 0, mu: 0 }, ts(1000))).map((p) => Math.abs(p[3]));
    expect(Math.max(...z)).toBeGreaterThan(0.075);
    expect(Math.max(...z)).toBeLessThan(0.085);
  });

  it('G¹ at every joint of random splines (tangent angle ≤ 1e-9 rad)', () => {
    const r = rng(5);
    for (let k = 0; k < 30; k++) {
      const m = 2 + Math.floor(r() * 6);
      const c: S3CurveSpec = { kind: 'spline', points: walk(r, m + 1, 0.8), lambdas: Array.from({ length: m }, () => [-2.9 + 3.9 * r(), -3 + 6 * r(), -2.9 + 3.9 * r()]), tangentScale: 0.1 + 1.4 * r() };
      for (const x of s3.g1Residuals(c)) expect(x >= 0 && x <= 1e-9).toBe(true);
    }
  });

  it('projections: stereographic round trips from both poles, w = 0 drops z, rotations are l q r', () => {
    const r = rng(6);
    const rotation = s3.rotation([0.3, -0.7, 1.1, 0.2, -0.4, 2.5]);
    for (let k = 0; k < 200; k++) {
      const q = walk(r, 1)[0]!;
      for (const pr of ['stereo-neg', 'stereo-pos'] as const) {
        const p = s3.project([q], pr);
        expect(dist(s3.unproject(p, pr), q)).toBeLessThan(1e-12 * (1 + Math.hypot(...p) ** 2));
        const pr2 = s3.project([q], pr, rotation);
        expect(dist(s3.unproject(pr2, pr, rotation), q)).toBeLessThan(1e-12 * (1 + Math.hypot(...pr2) ** 2));
      }
      expect(dist(s3.project([q], 'w0'), [q[0], q[1], q[2]])).toBeLessThan(1e-15);
      const rotated = mul(mul(rotation.left, q), rotation.right);
      expect(dist(s3.project([q], 'stereo-neg', rotation), s3.project([rotated], 'stereo-neg'))).toBeLessThan(1e-12 * (1 + Math.hypot(...s3.project([rotated], 'stereo-neg'))));
    }
    // Stereographic from −1: identity at the origin, p = (x, y, z)/(1 + w).
    expect(Array.from(s3.project([[1, 0, 0, 0]], 'stereo-neg'))).toEqual([0, 0, 0]);
    const q = unit([0.5, 0.1, -0.2, 0.3]);
    const p = s3.project([q], 'stereo-neg');
    [1, 2, 3].forEach((k, i) => expect(p[i]).toBeCloseTo(q[k]! / (1 + q[0]), 15));
    try {
      s3.project([[-1, 0, 0, 0]], 'stereo-neg');
      expect.unreachable();
    } catch (e) {
      expect(isCurveError(e) && e.code).toBe('projection-pole');
    }
  });

  it('stereographic from a chosen pole: round trip, −P at the origin, P a projection-pole error, P = −1 is stereo-neg', () => {
    const P = unit([0.3, 0.5, -0.2, 0.8]);
    const minusP: Q = [-P[0], -P[1], -P[2], -P[3]];
    const r = s3.rotation([0.2, -0.4, 0.1, 0.3, 0, 0.5]);
    const pts: Q[] = [unit([0.9, -0.1, 0.35, 0.2]), unit([-0.2, 0.7, 0.1, -0.6]), unit([0, 0, 1, 0])];
    for (const rot of [undefined, r]) {
      const p = s3.project(pts, 'stereo-pole', rot, P);
      const back = quats(s3.unproject(p, 'stereo-pole', rot, P));
      back.forEach((q, i) => expect(dist(q, pts[i]!)).toBeLessThan(1e-14));
      const o = s3.project([minusP], 'stereo-pole', rot, P);
      expect(Math.hypot(o[0]!, o[1]!, o[2]!)).toBeLessThan(1e-14);
      let code = '';
      try {
        s3.project([P], 'stereo-pole', rot, P);
      } catch (e) {
        code = isCurveError(e) ? e.code : 'not a CurveError';
      }
      expect(code).toBe('projection-pole');
      // The image is the default projection of −P̄q (the rotation sending P to −1).
      if (!rot) {
        const mp = mul(conj(P).map((c) => -c), pts[0]!);
        const d = s3.project([mp], 'stereo-neg');
        for (let c = 0; c < 3; c++) expect(Math.abs(p[c]! - d[c]!)).toBeLessThan(1e-13);
      }
    }
    expect(Array.from(s3.project(pts, 'stereo-pole', undefined, [-1, 0, 0, 0]))).toEqual(Array.from(s3.project(pts, 'stereo-neg')));
    expect(Array.from(s3.project(pts, 'stereo-pole'))).toEqual(Array.from(s3.project(pts, 'stereo-neg')));
    expect(() => s3.project(pts, 'stereo-pole', undefined, [0, 0, 0, 0])).toThrow();
    // The sampler: a point dragged to the origin becomes −P; the pole keeps after a bad one.
    const s = new S3CurveSampler();
    s.configure('bezier', 4);
    s.setPoints([[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0, 0.8, 0], [0.2, 0.1, 0.3, 0.9]]);
    s.setProjection('stereo-pole');
    s.setPole(P);
    expect(() => s.setPole([0, 0, 0, 0])).toThrow();
    expect(s.movePoint(1, 0, 0, 0)).toBe(true);
    s.update(64);
    const c = s.control;
    expect(c[4 + 3]).toBe(1);
    expect(Math.hypot(c[4]!, c[5]!, c[6]!)).toBeLessThan(1e-6);
  });

  it('non-G¹ joints are measured and named with their cause (λ ≤ −3: cusp; an end leg past π: wrapped)', () => {
    const ex = s3.examples.example3;
    const lam = (): number[][] => ex.sets[0]!.segments.map((seg) => [...seg]);
    const spline = (l: number[][], s = 1, points: readonly Quat[] = ex.points): Extract<S3CurveSpec, { kind: 'spline' }> => ({ kind: 'spline', points, lambdas: l, tangentScale: s });
    expect(brokenJoints(s3.g1Residuals(spline(lam())), lam())).toEqual([]);
    const cusp = lam();
    cusp[2]![0] = -4; // λ1 of segment 2: the joint at q2
    const broken = brokenJoints(s3.g1Residuals(spline(cusp)), cusp);
    expect(broken.map((b) => [b.point, b.cause])).toEqual([[2, 'cusp']]);
    expect(Math.abs(broken[0]!.angle - Math.PI)).toBeLessThan(1e-9);
    cusp[1]![2] = -3.5; // both tangents reversed: G¹ again
    expect(brokenJoints(s3.g1Residuals(spline(cusp)), cusp)).toEqual([]);
    // λ1 = 9 on a long tangent arc: 3·∠ > π on the outgoing side only.
    const pts: Quat[] = [[0, 0, 1, 0], [-0.26857246162196596, 0, 0.9632594836586441, 0], [-0.9738559352518225, 0, 0.2271664970342203, 0]];
    const wide = [[0, 0, 0], [9, 0, 0]];
    const w = brokenJoints(s3.g1Residuals(spline(wide, 1.7555, pts)), wide);
    expect(w.map((b) => [b.point, b.cause])).toEqual([[1, 'wrapped']]);
    expect(brokenJoints(s3.g1Residuals(spline([[0, 0, 0], [1, 0, 0]], 1.7555, pts)), wide)).toEqual([]);
    // Undefined residuals (a vanishing tangent, −1) are not "broken".
    expect(brokenJoints([-1, 0, 2e-9], [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]])).toEqual([{ point: 3, angle: 2e-9, cause: 'wrapped' }]);
  });

  it('antipodal input is a typed error, not NaN; orientations are never antipodal; ranges are enforced', () => {
    const a: Quat = [0.5, 0.5, -0.5, 0.5];
    const b: Quat = [-0.5, -0.5, 0.5, -0.5];
    const code = (f: () => unknown): string | undefined => {
      try {
        f();
      } catch (e) {
        return isCurveError(e) ? e.code : 'untyped';
      }
      return undefined;
    };
    expect(code(() => s3.slerpPoints(a, b, [0.5]))).toBe('antipodal');
    expect(code(() => s3.evaluate({ kind: 'bezier', points: [[1, 0, 0, 0], [0, 1, 0, 0], [0, -1, 0, 0]], lambdas: [0, 0] }, [0.5]))).toBe('antipodal');
    expect(code(() => s3.evaluate({ kind: 'spline', points: [a, b], lambdas: [[0, 0, 0]] }, [0.5]))).toBe('antipodal');
    expect(code(() => s3.evaluate({ kind: 'cumulative', points: [a, a, b, b], lambda: 0, mu: 0 }, [0.5]))).toBe('antipodal');
    const o = s3.slerpOrientations(a, b, [0, 0.5, 1]);
    for (const p of quats(o)) expect(Math.abs(norm(p) - 1)).toBeLessThan(1e-15);
    // Tiny and near-π angles stay finite and unit.
    for (const th of [1e-12, 1e-6, Math.PI - 1e-6]) {
      const s = s3.slerpPoints([1, 0, 0, 0], [Math.cos(th), Math.sin(th), 0, 0], ts(50));
      for (const p of quats(s)) {
        expect(p.every(Number.isFinite)).toBe(true);
        expect(Math.abs(norm(p) - 1)).toBeLessThan(1e-15);
      }
    }
    try {
      s3.evaluate({ kind: 'bezier', points: [a, [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], lambdas: [0, 0, 12] }, [0.5]);
      expect.unreachable();
    } catch (e) {
      expect(isCurveError(e)).toBe(true);
      if (!isCurveError(e)) return;
      expect([e.code, e.param, e.value, e.min, e.max]).toEqual(['param-out-of-range', 'λ3', 12, -11, 9]);
      expect(e.message).toBe('λ3 = 12 is outside the allowed range [-11, 9]');
    }
    expect(s3.params('bezier', 4).map((p) => [p.min, p.max])).toEqual([[-3, 1], [-3, 3], [-3, 1]]);
  });
});

describe('S3Sampler through views', () => {
  it('the f32 display buffers are the f64 projections rounded once (relative error ≤ 2⁻²⁴)', () => {
    const s = new S3CurveSampler();
    s.configure('bezier', 4);
    const pts: Quat[] = [[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0, 0.8, 0], [0.2, 0.1, 0.3, 0.9]];
    s.setPoints(pts);
    s.setParams([0.5, -1, 0.25]);
    s.setProjection('stereo-neg');
    s.update(128);
    const proj = s3.project(pts, 'stereo-neg');
    const control = s.control;
    let worst = 0;
    for (let i = 0; i < pts.length; i++) {
      expect(control[4 * i + 3]).toBe(1);
      for (let c = 0; c < 3; c++) {
        const exact = proj[3 * i + c]!;
        expect(control[4 * i + c]).toBe(Math.fround(exact));
        if (exact !== 0) worst = Math.max(worst, Math.abs(control[4 * i + c]! - exact) / Math.abs(exact));
      }
    }
    expect(worst).toBeLessThanOrEqual(2 ** -24);
    // The curve's line starts and ends at the projections of the first and last samples.
    const q = s.quats;
    const ends = s3.project(Float64Array.from([...q.slice(0, 4), ...q.slice(-4)]), 'stereo-neg');
    const line = s.line;
    for (let c = 0; c < 3; c++) {
      expect(line[c]).toBe(Math.fround(ends[c]!));
      expect(line[line.length - 3 + c]).toBe(Math.fround(ends[3 + c]!));
    }
  });

  it('a curve through the pole: split, no NaN, no segment longer than the chord, nothing beyond the clip radius', () => {
    const pole = buildS3Presets(s3.examples).find((p) => p.id === 'pole')!;
    const s = new S3CurveSampler();
    s.setClip(12, 0.03);
    s.configure('spline', 5);
    s.setPoints(pole.state.points);
    s.setParams(new Array(12).fill(0));
    s.setProjection('stereo-neg');
    s.update(256);
    expect(s.runs).toBeGreaterThanOrEqual(2);
    const check = (line: Float32Array): void => {
      expect(line.length % 6).toBe(0);
      expect(line.every(Number.isFinite)).toBe(true);
      for (let i = 0; i < line.length; i += 6) {
        const len = Math.hypot(line[i + 3]! - line[i]!, line[i + 4]! - line[i + 1]!, line[i + 5]! - line[i + 2]!);
        expect(len).toBeLessThanOrEqual(0.03 + 1e-6);
        expect(Math.hypot(line[i]!, line[i + 1]!, line[i + 2]!)).toBeLessThanOrEqual(12 + 1e-4);
      }
    };
    check(s.line);
    check(s.polygon);
    check(s.grid);
    // The curve passes through the pole (w = −1 at the knot of q2), which has no image.
    expect(Array.from(s.probe(s.keyTimes[2]!)!.slice(0, 4))).toEqual([-1, 0, 0, 0]);
    expect(s.control[4 * 2 + 3]).toBe(0);
    expect(Array.from(s.control).every(Number.isFinite)).toBe(true);
    const q = quats(s.quats);
    expect(Math.min(...q.map((p) => p[0]))).toBeLessThan(-0.99);
    expect(s.normError).toBeLessThan(1e-15);
    // From the other pole the same curve is one piece.
    s.setProjection('stereo-pos');
    s.update(256);
    expect(s.runs).toBe(1);
    check(s.line);
  });

  it('samples, keyframe times, probe and dragging; views survive memory growth', () => {
    const ex = s3.examples.example3;
    const s = new S3CurveSampler();
    s.configure('spline', 6);
    s.setPoints(ex.points.map(unit));
    s.setParams(ex.sets[2]!.segments.flat());
    s.setProjection('w0');
    s.update(300);
    expect(s.quats.length).toBe(1200);
    expect(s.omega.length).toBe(300);
    expect(Array.from(s.keyTimes)).toEqual(Array.from(s.knots, (k) => k / s.knots[5]!));
    for (let i = 0; i < 6; i++) {
      const p = s.probe(s.keyTimes[i]!)!;
      expect(p).toBeDefined();
      expect(dist([p[PROBE.w]!, p[PROBE.x]!, p[PROBE.y]!, p[PROBE.z]!], unit(ex.points[i]!))).toBeLessThan(1e-12);
      // The probe's projection is the w = 0 image (w, x, y) of q.
      expect(dist([p[PROBE.px]!, p[PROBE.py]!, p[PROBE.pz]!], [p[PROBE.w]!, p[PROBE.x]!, p[PROBE.y]!])).toBeLessThan(1e-15);
    }
    for (const g of s.g1) expect(g).toBeLessThan(1e-9);
    // Dragging in the w = 0 view keeps the point unit and on the unit sphere of R³.
    expect(s.hiddenRadius(2)).toBeCloseTo(1, 12);
    expect(s.movePoint(2, 0.3, 1.7, -0.4)).toBe(true);
    const q = s.point(2);
    expect(Math.abs(norm(q) - 1)).toBeLessThan(1e-15);
    expect(Math.abs(q[3])).toBeLessThan(1e-15);
    expect(dist(unit([q[0], q[1], q[2], 0]), unit([0.3, 1.7, -0.4, 0]))).toBeLessThan(1e-12);
    s.update(300);
    const before = s.line;
    const lineBefore = Array.from(before);
    // Grow wasm memory (a second sampler with many samples): the views are re-acquired.
    const big = new S3CurveSampler();
    big.configure('spline', 6);
    big.setPoints(ex.points.map(unit));
    big.setParams(ex.sets[2]!.segments.flat());
    big.update(8000);
    s.update(300);
    const after = s.line;
    // Memory grew: the old view is detached (length 0), the new one reads the same polyline.
    expect(before.length).toBe(0);
    expect(Array.from(after)).toEqual(lineBefore);
    // An invalid parameter is refused and the outputs are kept.
    const quatsBefore = Array.from(s.quats);
    s.setParams([0, 99, 0, ...ex.sets[2]!.segments.flat().slice(3)]);
    expect(() => s.update(300)).toThrow('segment 0 λ2 = 99 is outside the allowed range [-15, 15]');
    expect(Array.from(s.quats)).toEqual(quatsBefore);
  });

  it('repeated updates (a drag, a slider, the player) reuse the buffers: wasm memory does not grow, views stay the same objects', () => {
    const ex = s3.examples.example3;
    const s = new S3CurveSampler();
    s.configure('spline', 6);
    const pts = ex.points.map(unit);
    s.setPoints(pts);
    s.setParams(ex.sets[2]!.segments.flat());
    s.update(256);
    const warm = (k: number): void => {
      // A point moving on S³, a parameter sweeping, the projection and rotation changing.
      const a = 0.3 * Math.sin(k / 7);
      s.setPoint(2, unit([pts[2]![0] + a, pts[2]![1], pts[2]![2] - a, 0.1 * a]));
      s.setParams(ex.sets[2]!.segments.flat().map((v, i) => (i === 4 ? Math.cos(k / 5) : v)));
      s.setProjection((['stereo-neg', 'stereo-pos', 'w0'] as const)[k % 3]!);
      s.setRotationAngles([0.01 * k, 0, 0.02 * k, 0, 0, 0]);
      s.update(256);
      s.probe((k % 100) / 100);
    };
    for (let k = 0; k < 50; k++) warm(k);
    const bytes = s3Wasm.linearMemory().buffer.byteLength;
    const quatsView = s.quats;
    const omegaView = s.omega;
    for (let k = 50; k < 350; k++) warm(k);
    expect(s3Wasm.linearMemory().buffer.byteLength).toBe(bytes);
    expect(s.quats).toBe(quatsView);
    expect(s.omega).toBe(omegaView);
    expect(s.normError).toBeLessThan(1e-12);
  });

  it('an unchanged sampler does not resample; any input change does', () => {
    const ex = s3.examples.example3;
    const s = new S3CurveSampler();
    s.configure('spline', 6);
    s.setPoints(ex.points.map(unit));
    s.setParams(ex.sets[1]!.segments.flat());
    s.update(128);
    const before = Array.from(s.quats);
    // A write behind the wrapper's back is not seen: proof that nothing was recomputed.
    const q = s.quats;
    q[4] = 42;
    s.update(128);
    expect(s.quats[4]).toBe(42);
    s.setParams(ex.sets[1]!.segments.flat());
    s.update(128);
    expect(Array.from(s.quats)).toEqual(before);
    for (const change of [() => s.setPoint(1, unit([0.6, 0.6, 0.5, 0.1])), () => s.setProjection('w0'), () => s.setTangentScale(0.5), () => s.setRotationAngles([0.1, 0, 0, 0, 0, 0])]) {
      s.quats[4] = 42;
      change();
      s.update(128);
      expect(s.quats[4]).not.toBe(42);
    }
    // Another sample count resamples too.
    s.quats[4] = 42;
    s.update(129);
    expect(s.quats.length).toBe(4 * 129);
    expect(s.quats[4]).not.toBe(42);
  });
});

describe('uniform sampling of Algorithm 1 (the fast path, library module)', () => {
  it('sampleUniform (library: fast; viewer module: evaluate) and the zero-copy S3UniformSampling equal the viewer module\'s evaluate at t_k = k/(N − 1) to 1e-13, for every degree', () => {
    const r = rng(7);
    for (let n = 1; n <= 10; n++) {
      const points = Array.from({ length: n + 1 }, (_, i) => unit([1 + 0.3 * i, r() - 0.5, r() - 0.5, 0.5 * (r() - 0.5)]));
      const lambdas = Array.from({ length: n }, () => -0.5 + r());
      const c = { kind: 'bezier', points, lambdas } as const;
      const N = 257;
      const ts = Array.from({ length: N }, (_, k) => k / (N - 1));
      const exact = s3.evaluate(c, ts);
      const copied = lib.s3.sampleUniform(c, N);
      const viewer = s3.sampleUniform(c, N);
      const u = new S3UniformSampling();
      u.setCurve(points, lambdas);
      const view = u.sample(N);
      let worst = 0;
      for (let i = 0; i < exact.length; i++) worst = Math.max(worst, Math.abs(copied[i]! - exact[i]!), Math.abs(view[i]! - exact[i]!), Math.abs(viewer[i]! - exact[i]!));
      expect(worst, `degree ${n}`).toBeLessThan(1e-13);
      for (let k = 0; k < N; k++) expect(Math.abs(norm(view.subarray(4 * k, 4 * k + 4)) - 1)).toBeLessThan(1e-12);
    }
  });

  it('S3UniformSampling reuses its buffer and view, and refuses bad input with a typed error', () => {
    const ex = s3.examples.example1;
    const u = new S3UniformSampling();
    u.setCurve(ex.points.map(unit), ex.sets[0]!.lambdas);
    const first = u.sample(4096);
    const bytes = libWasm.linearMemory().buffer.byteLength;
    for (let k = 0; k < 20; k++) expect(u.sample(4096)).toBe(first);
    expect(libWasm.linearMemory().buffer.byteLength).toBe(bytes);
    // Both modules refuse a bad sample count with the same typed error.
    for (const api of [s3, lib.s3]) {
      let e: unknown;
      try {
        api.sampleUniform({ kind: 'bezier', points: ex.points.map(unit), lambdas: ex.sets[0]!.lambdas }, 1);
      } catch (x) {
        e = x;
      }
      expect(isCurveError(e) && e.code).toBe('count-out-of-range');
    }
    u.setCurve(ex.points.map(unit), [99, 0, 0]);
    let err: unknown;
    try {
      u.sample(16);
    } catch (e) {
      err = e;
    }
    expect(isCurveError(err) && err.code).toBe('param-out-of-range');
    u.setCurve([[1, 0, 0, 0], [-1, 0, 0, 0]], [0]);
    expect(() => u.sample(16)).toThrow(/antipodal/);
    expect(() => u.setCurve([[1, 0, 0, 0]], [])).toThrow(RangeError);
  });
});
