/**
 * The library module's batch evaluators (issue 12) against the general path and the
 * mathematics, through the real wasm cores in Node: `loadLibrary` (web/pkg/lib) against the
 * viewer modules' exact `evaluate` (web/pkg/r3, web/pkg/s3).
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines } from '../../web/src/core/api';
import { loadLibrary, libWasm, type Library } from '../../web/src/core/batch';
import { isCurveError } from '../../web/src/core/errors';
import type { Quat, S3Api, S3CurveSpec } from '../../web/src/core/s3api';
import { rng } from './rng';
import { loadCore, loadS3Core } from './wasm';

let lib: Library;
let r3: ShapeSplines;
let s3: S3Api;
beforeAll(async () => {
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
  r3 = await loadCore();
  s3 = await loadS3Core();
});

const maxDiff = (a: ArrayLike<number>, b: ArrayLike<number>): number => {
  expect(a.length).toBe(b.length);
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
};

/** `count` unit quaternions, consecutive ones 0.5 rad apart. */
function walk(r: () => number, count: number): Quat[] {
  const unit = (v: number[]): number[] => v.map((x) => x / Math.hypot(...v));
  let q = unit([1, r() - 0.5, r() - 0.5, r() - 0.5]);
  const out: Quat[] = [q as unknown as Quat];
  for (let i = 1; i < count; i++) {
    let d = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const dot = d.reduce((s, v, k) => s + v * q[k]!, 0);
    d = unit(d.map((v, k) => v - dot * q[k]!));
    q = unit(q.map((v, k) => Math.cos(0.5) * v + Math.sin(0.5) * d[k]!));
    out.push(q as unknown as Quat);
  }
  return out;
}

const sorted = (r: () => number, n: number, end: number): Float64Array => Float64Array.from({ length: n }, () => end * r()).sort();

function curves(r: () => number): S3CurveSpec[] {
  const out: S3CurveSpec[] = [];
  for (let n = 1; n <= 10; n++) out.push({ kind: 'bezier', points: walk(r, n + 1), lambdas: Array.from({ length: n }, () => r() - 0.5) });
  out.push({ kind: 'spline', points: walk(r, 64), lambdas: Array.from({ length: 63 }, () => [r() - 0.5, r() - 0.5, r() - 0.5]) });
  out.push({ kind: 'spline', points: walk(r, 7), lambdas: Array.from({ length: 6 }, () => [0, 0.5, -1]), tangentScale: 1 / 3 });
  out.push({ kind: 'cumulative', points: walk(r, 4), lambda: 0.5, mu: -1 });
  return out;
}

const domainEnd = (c: S3CurveSpec): number => (c.kind === 'spline' ? s3.knots(c).at(-1)! : 1);

describe('S³ batch evaluation (library module)', () => {
  it('the copying evaluate and the zero-copy batch agree with the exact path to 1e-13, unit', () => {
    const r = rng(12);
    const b = lib.s3Batch();
    for (const c of curves(r)) {
      const ts = sorted(r, 500, domainEnd(c));
      const exact = s3.evaluate(c, ts);
      expect(maxDiff(lib.s3.evaluate(c, ts), exact)).toBeLessThan(1e-13);
      b.setCurve(c);
      b.t(ts.length).set(ts);
      const q = b.evaluate(0, ts.length);
      expect(maxDiff(q, exact)).toBeLessThan(1e-13);
      for (let i = 0; i < ts.length; i++) expect(Math.abs(Math.hypot(q[4 * i]!, q[4 * i + 1]!, q[4 * i + 2]!, q[4 * i + 3]!) - 1)).toBeLessThan(1e-14);
      // Derivatives: the exact path, and central differences of the batch points.
      const d = b.evaluate(1, ts.length).slice();
      expect(maxDiff(d, s3.derivative(c, ts, 1))).toBeLessThan(1e-12);
      const h = 1e-6;
      const inner = Float64Array.from([0.31, 0.52, 0.77].map((f) => f * domainEnd(c)));
      const fd = lib.s3.evaluate(c, inner.map((t) => t + h)).map((p, i) => (p - lib.s3.evaluate(c, inner.map((t) => t - h))[i]!) / (2 * h));
      expect(maxDiff(fd, lib.s3.derivative(c, inner, 1))).toBeLessThan(1e-6);
    }
  });

  it('unsorted t and t beyond the domain give the exact path too', () => {
    const r = rng(5);
    for (const c of curves(r)) {
      const end = domainEnd(c);
      const ts = Float64Array.from([...Array.from({ length: 100 }, () => end * r()), -0.3, end + 0.4, 0, end]);
      expect(maxDiff(lib.s3.evaluate(c, ts), s3.evaluate(c, ts))).toBeLessThan(1e-13);
    }
  });

  it('throws the typed errors of the general path', () => {
    const b = lib.s3Batch();
    expect(() => b.evaluate(0, 1)).toThrow(/setCurve/);
    const pts = walk(rng(1), 4);
    const c: S3CurveSpec = { kind: 'bezier', points: pts, lambdas: [0, 0, 0] };
    b.setCurve(c);
    b.t(3).set([0, 0.5, Number.NaN]);
    for (const [f, code] of [
      [() => b.evaluate(0, 3), 'not-finite'],
      [() => b.evaluate(2, 2), 'count-out-of-range'],
      [() => b.evaluate(0, 10), 'wrong-length'],
      [() => lib.s3.evaluate(c, [1e9]), 'param-out-of-range'],
      [() => b.setCurve({ ...c, lambdas: [99, 0, 0] }), 'param-out-of-range'],
      [() => lib.s3.evaluate({ ...c, points: [...pts.slice(0, 3), [0, 0, 0, 0]] }, [0.5]), 'zero-norm'],
    ] as const) {
      let err: unknown;
      try {
        f();
      } catch (e) {
        err = e;
      }
      expect(isCurveError(err) && err.code).toBe(code);
    }
  });

  it('views stay valid after wasm memory grows', () => {
    const b = lib.s3Batch();
    const c: S3CurveSpec = { kind: 'bezier', points: walk(rng(2), 4), lambdas: [0.2, -0.3, 0.1] };
    b.setCurve(c);
    b.t(2).set([0.25, 0.75]);
    const before = b.evaluate(0, 2).slice();
    const buffer = libWasm.linearMemory().buffer;
    const n = 400_000; // 12.8 MB of t and output: grows the memory
    const big = b.t(n);
    for (let i = 0; i < n; i++) big[i] = i / (n - 1);
    const q = b.evaluate(0, n);
    expect(libWasm.linearMemory().buffer).not.toBe(buffer);
    expect(q.length).toBe(4 * n);
    expect(maxDiff(q.subarray(0, 8), s3.evaluate(c, [0, 1 / (n - 1)]))).toBeLessThan(1e-13);
    b.t(2).set([0.25, 0.75]);
    expect(maxDiff(b.evaluate(0, 2), before)).toBe(0);
  });
});

describe('R³ batch evaluation', () => {
  it('every family and order agrees with the viewer module to 1e-13, copying and zero-copy', () => {
    const r = rng(3);
    const b = lib.r3Batch();
    for (const fam of r3.registry.families) {
      if (fam.topology.kind !== 'single') continue;
      for (let degree = fam.minDegree; degree <= fam.maxDegree; degree++) {
      const count = degree + 1;
      const params = r3.registry.params(fam, degree).map((p) => p.min + (p.max - p.min) * r());
      const spec = { family: fam.id, degree, params, points: Float64Array.from({ length: 3 * count }, () => 10 * r() - 5) };
      const ts = sorted(r, 301, 1);
      for (const order of [0, 1, 2] as const) {
        const exact = order === 0 ? r3.evaluate(spec, ts) : r3.derivative(spec, ts, order);
        const scale = 1 + exact.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
        expect(maxDiff(order === 0 ? lib.r3.evaluate(spec, ts) : lib.r3.derivative(spec, ts, order), exact)).toBeLessThan(1e-13 * scale);
        b.setCurve(spec);
        b.t(ts.length).set(ts);
        expect(maxDiff(b.evaluate(order, ts.length), exact)).toBeLessThan(1e-13 * scale);
      }
      }
    }
  });

  it('the λμ-B points are the basis formula, and bad t throws', () => {
    const [l, m] = [1, -2];
    const P = [[-3, -1, 0.2], [-2, 2, 1.5], [2, 2.4, -1.5], [3, -1, 1]] as const;
    const ts = sorted(rng(9), 1001, 1);
    const q = lib.r3.evaluate({ family: 'lambda_mu', params: [l, m], points: P as unknown as [number, number, number][] }, ts);
    for (let i = 0; i < ts.length; i++) {
      const t = ts[i]!;
      const s = 1 - t;
      const bs = [(1 - l * t) * s ** 3, (3 + l * s) * s * s * t, (3 + m * t) * s * t * t, (1 - m * s) * t ** 3];
      for (let d = 0; d < 3; d++) expect(Math.abs(q[3 * i + d]! - bs.reduce((a, w, k) => a + w * P[k]![d]!, 0))).toBeLessThan(1e-13);
    }
    const b = lib.r3Batch();
    b.setCurve({ family: 'lambda_mu', params: [l, m], points: P as unknown as [number, number, number][] });
    b.t(2).set([0.5, 1.5]);
    expect(() => b.evaluate(0, 2)).toThrow(/outside/);
  });
});
