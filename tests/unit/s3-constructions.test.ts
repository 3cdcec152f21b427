/**
 * The S³ constructions of issue 13 through the public API (`loadLibrary().s3c`, web/pkg/lib),
 * each checked against the mathematics — closed forms, identities of chapter 3, finite
 * differences of the curves, and independent computations written here (a Hamilton product,
 * the sine-ratio slerp (3-3), the degree-elevation weights of 3.1.1, the inner-point formulas
 * of 3.2.2, a quadrature) — never against the implementation itself.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import * as raw from '../../web/pkg/lib/shape_splines_lib.js';
import { loadLibrary, type Library } from '../../web/src/core/batch';
import { isCurveError } from '../../web/src/core/errors';
import type { Quat } from '../../web/src/core/s3api';
import type { S3BezierSpec, S3Constructions, S3SplineSpec } from '../../web/src/core/s3constructions';
import { rng } from './rng';

let lib: Library;
let c: S3Constructions;
beforeAll(async () => {
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
  c = lib.s3c;
});

// ---- An independent quaternion toolbox (scalar first) ----
type Q = readonly number[];
const mul = (a: Q, b: Q): Quat => [
  a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]! - a[3]! * b[3]!,
  a[0]! * b[1]! + a[1]! * b[0]! + a[2]! * b[3]! - a[3]! * b[2]!,
  a[0]! * b[2]! + a[2]! * b[0]! + a[3]! * b[1]! - a[1]! * b[3]!,
  a[0]! * b[3]! + a[3]! * b[0]! + a[1]! * b[2]! - a[2]! * b[1]!,
];
const conj = (a: Q): Quat => [a[0]!, -a[1]!, -a[2]!, -a[3]!];
const dot = (a: Q, b: Q): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
const len = (a: Q): number => Math.hypot(a[0]!, a[1]!, a[2]!, a[3]!);
const add = (a: Q, b: Q): Quat => [a[0]! + b[0]!, a[1]! + b[1]!, a[2]! + b[2]!, a[3]! + b[3]!];
const sub = (a: Q, b: Q): Quat => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!, a[3]! - b[3]!];
const scale = (a: Q, s: number): Quat => [a[0]! * s, a[1]! * s, a[2]! * s, a[3]! * s];
const unit = (a: Q): Quat => scale(a, 1 / len(a));
const dist = (a: Q, b: Q): number => len(sub(a, b));
const len4 = (f: Float64Array, i: number): number => Math.hypot(f[4 * i]!, f[4 * i + 1]!, f[4 * i + 2]!, f[4 * i + 3]!);
/** The angle between unit a and b as points of S³, 2 atan2(‖a−b‖, ‖a+b‖). */
const angle = (a: Q, b: Q): number => 2 * Math.atan2(len(sub(a, b)), len(add(a, b)));
/** Slerp by the sine-ratio form (3-3) with sin(tθ) (MATH.md), any t. */
function slerp(a: Q, b: Q, t: number): Quat {
  const th = angle(a, b);
  if (th === 0) return [...a] as unknown as Quat;
  return add(scale(a, Math.sin((1 - t) * th) / Math.sin(th)), scale(b, Math.sin(t * th) / Math.sin(th)));
}
/** ln of a unit quaternion: the pure θ n. */
function logUnit(a: Q): Quat {
  const s = Math.hypot(a[1]!, a[2]!, a[3]!);
  const th = Math.atan2(s, a[0]!);
  return s === 0 ? [0, 0, 0, 0] : [0, (a[1]! * th) / s, (a[2]! * th) / s, (a[3]! * th) / s];
}
const binom = (n: number, k: number): number => (k === 0 ? 1 : (binom(n, k - 1) * (n - k + 1)) / k);
/** The elevation weight w_k of 3.1.1: (C(n,k) + s_k λ_k)/C(n+1,k), s_k = +1 for k ≤ ⌈n/2⌉. */
const weight = (n: number, k: number, l: number): number => (binom(n, k) + (k <= Math.ceil(n / 2) ? l : -l)) / binom(n + 1, k);

const randQuat = (r: () => number, mag = 1): Quat => scale([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5], mag);
/** `count` unit quaternions, consecutive ones `step` rad apart. */
function walk(r: () => number, count: number, step = 0.5): Quat[] {
  let q = unit(randQuat(r));
  const out: Quat[] = [q];
  for (let i = 1; i < count; i++) {
    const d = randQuat(r);
    const u = unit(sub(d, scale(q, dot(d, q))));
    q = unit(add(scale(q, Math.cos(step)), scale(u, Math.sin(step))));
    out.push(q);
  }
  return out;
}
const at = (f: Float64Array, i = 0): Quat => [f[4 * i]!, f[4 * i + 1]!, f[4 * i + 2]!, f[4 * i + 3]!];
const codeOf = (f: () => unknown): string => {
  try {
    f();
  } catch (e) {
    if (isCurveError(e)) return e.code;
    throw e;
  }
  return 'no error';
};
const errorOf = (f: () => unknown): Record<string, unknown> => {
  try {
    f();
  } catch (e) {
    return e as Record<string, unknown>;
  }
  throw new Error('expected an error');
};

describe('quaternion algebra on any quaternion (1.3.2)', () => {
  const r = rng(1301);
  const samples = Array.from({ length: 200 }, () => [randQuat(r, 10 ** (6 * r() - 3)), randQuat(r, 10 ** (6 * r() - 3)), 6 * r() - 3] as const);

  it('product, conjugate, inverse and norm: the Hamilton product, ‖pq‖ = ‖p‖‖q‖, q q⁻¹ = 1', () => {
    for (const [p, q] of samples) {
      const pq = c.product(p, q);
      const ref = mul(p, q);
      expect(dist(pq, ref)).toBeLessThan(1e-15 * len(p) * len(q) * 4);
      expect(Math.abs(c.norm(pq) - len(p) * len(q))).toBeLessThan(1e-14 * len(p) * len(q));
      expect(Math.abs(c.norm(q) - len(q))).toBeLessThan(1e-15 * len(q));
      expect(c.conjugate(q)).toEqual(conj(q));
      const iq = c.inverse(q);
      expect(dist(mul(q, iq), [1, 0, 0, 0])).toBeLessThan(1e-14);
      expect(dist(mul(iq, q), [1, 0, 0, 0])).toBeLessThan(1e-14);
      expect(dist(iq, scale(conj(q), 1 / dot(q, q)))).toBeLessThan(1e-15 / len(q) * 4);
    }
    // The basis: ij = k, jk = i, ki = j, ji = −k.
    expect(c.product([0, 1, 0, 0], [0, 0, 1, 0])).toEqual([0, 0, 0, 1]);
    expect(c.product([0, 0, 1, 0], [0, 0, 0, 1])).toEqual([0, 1, 0, 0]);
    expect(c.product([0, 0, 0, 1], [0, 1, 0, 0])).toEqual([0, 0, 1, 0]);
    expect(c.product([0, 0, 1, 0], [0, 1, 0, 0])).toEqual([0, 0, 0, -1]);
  });

  it('log and exp: exp(ln q) = q, ln q = (ln‖q‖, v̂ atan2(‖v‖, w)), ‖exp q‖ = e^w, nothing normalised', () => {
    for (const [p, q] of samples) {
      const l = c.log(q);
      expect(dist(c.exp(l), q)).toBeLessThan(1e-14 * len(q));
      const v = Math.hypot(q[1], q[2], q[3]);
      const th = Math.atan2(v, q[0]);
      expect(Math.abs(l[0] - Math.log(len(q)))).toBeLessThan(1e-15 * (1 + Math.abs(Math.log(len(q)))));
      expect(Math.hypot(...[1, 2, 3].map((k) => l[k]! - (q[k]! * th) / v))).toBeLessThan(1e-15 * 4);
      const e = c.exp(scale(p, 1 / len(p)));
      const pu = scale(p, 1 / len(p));
      const pv = Math.hypot(pu[1], pu[2], pu[3]);
      const closed = [Math.cos(pv), ...pu.slice(1).map((x) => (Math.sin(pv) * x) / pv)].map((x) => x * Math.exp(pu[0]));
      expect(dist(e, closed)).toBeLessThan(1e-15 * 4);
      expect(Math.abs(len(e) - Math.exp(pu[0]))).toBeLessThan(1e-15 * 4);
    }
    // A closed form: ln(r (cos a, n sin a)) = (ln r, a n).
    const n = [0, 2 / 7, 3 / 7, 6 / 7];
    for (const [rad, a] of [[2, 0.3], [1e-5, 2.9], [1e8, 1e-9]] as const) {
      const q: Quat = [rad * Math.cos(a), rad * n[1]! * Math.sin(a), rad * n[2]! * Math.sin(a), rad * n[3]! * Math.sin(a)];
      expect(dist(c.log(q), [Math.log(rad), a * n[1]!, a * n[2]!, a * n[3]!])).toBeLessThan(1e-15 * 8);
    }
    expect(c.log([2, 0, 0, 0])).toEqual([Math.log(2), 0, 0, 0]);
  });

  it('power: ‖q^t‖ = ‖q‖ᵗ, q² = q q, q⁻¹, and the slerp identity Slerp(p, q, t) = p (p⁻¹q)ᵗ (3-4)', () => {
    for (const [p, q, t] of samples) {
      const qt = c.power(q, t);
      expect(Math.abs(len(qt) / len(q) ** t - 1)).toBeLessThan(1e-13);
      expect(dist(c.power(q, 2), mul(q, q))).toBeLessThan(1e-14 * dot(q, q));
      expect(dist(c.power(q, -1), scale(conj(q), 1 / dot(q, q)))).toBeLessThan(1e-14 / len(q));
      expect(dist(mul(qt, c.power(q, 1 - t)), q)).toBeLessThan(1e-13 * len(q));
      const [a, b] = [unit(p), unit(q)];
      if (angle(a, b) > 3) continue;
      const s = at(lib.s3.slerpPoints(a, b, [t]));
      expect(dist(c.product(a, c.power(c.product(c.inverse(a), b), t)), s)).toBeLessThan(1e-13);
    }
    expect(c.power([-2, 0, 0, 0], 3)).toEqual([-8, 0, 0, 0]);
  });

  it('Double(p, q) = 2(p·q)q − p and Bisect(p, q) = (p+q)/‖p+q‖; on S³: reflection and arc midpoint', () => {
    for (const [p, q] of samples) {
      expect(dist(c.double(p, q), sub(scale(q, 2 * dot(p, q)), p))).toBeLessThan(1e-15 * 4 * len(p) * (1 + dot(q, q)));
      expect(dist(c.bisect(p, q), unit(add(p, q)))).toBeLessThan(1e-15 * 2);
      const [a, b] = [unit(p), unit(q)];
      if (angle(a, b) > 1.5) continue;
      const d = c.double(a, b);
      expect(Math.abs(angle(a, d) - 2 * angle(a, b))).toBeLessThan(1e-13);
      expect(dist(c.bisect(a, d), b)).toBeLessThan(1e-13);
      expect(dist(c.bisect(a, b), slerp(a, b, 0.5))).toBeLessThan(1e-15 * 4);
    }
  });

  it('typed errors where the algebra is undefined', () => {
    expect(codeOf(() => c.inverse([0, 0, 0, 0]))).toBe('zero-norm');
    expect(codeOf(() => c.log([0, 0, 0, 0]))).toBe('zero-norm');
    expect(errorOf(() => c.log([-3, 0, 0, 0])).index).toBe(1); // negative real: no axis
    expect(codeOf(() => c.power([-3, 0, 0, 0], 0.5))).toBe('zero-norm');
    expect(codeOf(() => c.bisect([1, 2, 3, 4], [-1, -2, -3, -4]))).toBe('zero-norm');
    expect(codeOf(() => c.exp([800, 0, 0, 0]))).toBe('not-finite');
    expect(codeOf(() => c.product([NaN, 0, 0, 0], [1, 0, 0, 0]))).toBe('not-finite');
    expect(codeOf(() => c.power([1, 0, 0, 0], Infinity))).toBe('not-finite');
    expect(codeOf(() => c.norm([1, 0, 0] as unknown as Quat))).toBe('wrong-length');
    // Close to the negative real axis the log is still defined (the data's axis).
    expect(c.log([-1, 1e-300, 0, 0])).toEqual([0, Math.PI, 0, 0]);
  });
});

/** A random Algorithm-1 curve of degree n, λ inside the box widened by a quarter. */
function bezierCurve(r: () => number, n: number, step = 0.5, widen = 0.25): S3BezierSpec {
  const lambdas = Array.from({ length: n }, (_, i) => {
    const k = i + 1;
    const [lo, hi] = k <= Math.ceil(n / 2) ? [-binom(n, k), binom(n, k - 1)] : [-binom(n, k - 1), binom(n, k)];
    return lo + (hi - lo) * ((1 + 2 * widen) * r() - widen);
  });
  return { kind: 'bezier', points: walk(r, n + 1, step), lambdas };
}

describe('Algorithm 1: elevated points and de Casteljau levels (3.1.2, (3-6))', () => {
  it('level 0 = Q⁰ of step 1 computed here, every level the slerp of the one before, the last = evaluate(t)', () => {
    const r = rng(1302);
    for (let n = 1; n <= 10; n++) {
      const curve = bezierCurve(r, n);
      const p = curve.points as Quat[];
      // Q⁰_0 = P0, Q⁰_k = Slerp(P_{k−1}, P_k, w_k), Q⁰_{n+1} = Pn.
      const q0 = [p[0]!, ...Array.from({ length: n }, (_, i) => slerp(p[i]!, p[i + 1]!, weight(n, i + 1, curve.lambdas[i]!))), p[n]!];
      const elevated = c.elevatedPoints(curve);
      expect(elevated.length).toBe(n + 2);
      elevated.forEach((q, k) => expect(dist(q, q0[k]!)).toBeLessThan(1e-14));
      for (const t of [0, 0.17, 0.5, 0.83, 1, -0.2, 1.3]) {
        const levels = c.deCasteljau(curve, t);
        expect(levels.map((l) => l.length)).toEqual(Array.from({ length: n + 2 }, (_, k) => n + 2 - k));
        levels[0]!.forEach((q, k) => expect(dist(q, q0[k]!)).toBeLessThan(1e-14));
        for (let k = 1; k <= n + 1; k++) {
          levels[k]!.forEach((q, i) => expect(dist(q, slerp(levels[k - 1]![i]!, levels[k - 1]![i + 1]!, t))).toBeLessThan(1e-13));
        }
        expect(dist(levels[n + 1]![0]!, at(lib.s3.evaluate(curve, [t])))).toBeLessThan(1e-13);
      }
    }
  });

  it('the nested forms of (3-6) for n = 3: Q_{1,0}(t) = P0 (P0⁻¹P1)^{(3+λ1)t/4}, Q_{1,3}(t) = P2 (P2⁻¹P3)^{(1−λ3+3t+λ3t)/4}', () => {
    const r = rng(1303);
    for (let trial = 0; trial < 20; trial++) {
      const curve = bezierCurve(r, 3);
      const p = curve.points as Quat[];
      const [l1, , l3] = curve.lambdas as [number, number, number];
      const t = r();
      const level1 = c.deCasteljau(curve, t)[1]!;
      const pow = (a: Q, b: Q, e: number): Quat => {
        const v = logUnit(mul(conj(a), b));
        const th = Math.hypot(v[1]!, v[2]!, v[3]!) * e;
        const n = th === 0 ? [0, 0, 0] : v.slice(1).map((x) => (x * e) / th);
        return mul(a, [Math.cos(th), ...n.map((x) => x * Math.sin(th))]);
      };
      expect(dist(level1[0]!, pow(p[0]!, p[1]!, ((3 + l1) * t) / 4))).toBeLessThan(1e-13);
      expect(dist(level1[3]!, pow(p[2]!, p[3]!, (1 - l3 + 3 * t + l3 * t) / 4))).toBeLessThan(1e-13);
    }
  });
});

/** Central differences of a curve's point at t (extrapolating beyond [0, 1]). */
function fdTangent(curve: S3BezierSpec, t: number, h = 1e-6): Quat {
  const q = lib.s3.evaluate(curve, [t - h, t + h]);
  return scale(sub(at(q, 1), at(q, 0)), 1 / (2 * h));
}
const tangentAngle = (a: Q, b: Q, at: Q): number => {
  const ta = sub(a, scale(at, dot(a, at)));
  const tb = sub(b, scale(at, dot(b, at)));
  return angle(unit(ta), unit(tb));
};

describe('Theorem 1: G¹ joining of two spherical Bézier curves (3.2.1, (3-12))', () => {
  it('the joined second curve is G¹ with ratio μ, measured by finite differences of both curves', () => {
    const r = rng(1304);
    let joined = 0;
    for (let trial = 0; trial < 60; trial++) {
      const n = 1 + Math.floor(r() * 4);
      const n2 = 1 + Math.floor(r() * 4);
      const first = bezierCurve(r, n, 0.4);
      const secondLambdas = bezierCurve(r, n2).lambdas;
      const mu = 0.3 + 2 * r();
      let join;
      try {
        join = c.theorem1Join(first, secondLambdas, mu);
      } catch (e) {
        // Only where a leg of the construction would reach π (or a tangent reverse).
        expect(isCurveError(e) && ['param-out-of-range', 'not-positive', 'antipodal'].includes(e.code)).toBe(true);
        continue;
      }
      const p = first.points as Quat[];
      expect(dist(join.q0, p[n]!)).toBeLessThan(1e-15);
      // The geometric meaning: P_{n−1}, Pn, Q1 on one great circle, Q1 beyond Pn.
      const u = unit(sub(p[n - 1]!, scale(p[n]!, dot(p[n - 1]!, p[n]!))));
      expect(len(sub(sub(join.q1, scale(p[n]!, dot(join.q1, p[n]!))), scale(u, dot(join.q1, u))))).toBeLessThan(1e-14);
      // Q2..Qn′ are free: a random continuation.
      const rest = walk(r, n2, 0.4).map((q) => q);
      const second: S3BezierSpec = { kind: 'bezier', points: [join.q0, join.q1, ...rest.slice(0, n2 - 1)], lambdas: secondLambdas };
      const dp = fdTangent(first, 1);
      const dq = fdTangent(second, 0);
      expect(tangentAngle(dp, dq, p[n]!)).toBeLessThan(1e-7);
      expect(Math.abs(len(dq) / len(dp) - mu)).toBeLessThan(1e-7 * mu);
      // The check agrees with the finite differences.
      const check = c.theorem1Check(first, second);
      expect(check.g0Gap).toBeLessThan(1e-15);
      expect(check.tangentAngle).toBeLessThan(1e-9);
      expect(Math.abs(check.mu - mu)).toBeLessThan(1e-9 * mu);
      expect(check.offCircle).toBeLessThan(1e-14);
      // A second curve off the great circle: the check measures the angle the differences see.
      const bent: S3BezierSpec = { ...second, points: [join.q0, unit(add(join.q1, [0, 0.05, -0.05, 0.05])), ...rest.slice(0, n2 - 1)] };
      const bentCheck = c.theorem1Check(first, bent);
      expect(Math.abs(bentCheck.tangentAngle - tangentAngle(dp, fdTangent(bent, 0), p[n]!))).toBeLessThan(1e-7);
      expect(bentCheck.offCircle).toBeGreaterThan(1e-3);
      joined++;
    }
    expect(joined).toBeGreaterThan(25);
  });

  it('the thesis’s form for cubics: P3 = Q1 (Q1⁻¹P2)^{μ(3+λ3)/((3+λ3)μ+3+λ1)}', () => {
    const r = rng(1305);
    for (let trial = 0; trial < 20; trial++) {
      // Inside the box (λ1, λ3 > −3: Theorem 1's hypothesis).
      const first = bezierCurve(r, 3, 0.4, -0.05);
      // λ1′ ≥ 0: the arc μ(3+λ3)/(3+λ1′)·θ from P3 to Q1 stays short of π.
      const second = [r(), -3 + 6 * r(), -2.5 + 3.5 * r()];
      const [l3, l1, mu] = [first.lambdas[2]!, second[0]!, 0.5 + r()];
      const { q1 } = c.theorem1Join(first, second, mu);
      const p = first.points as Quat[];
      const e = (mu * (3 + l3)) / ((3 + l3) * mu + 3 + l1);
      expect(dist(slerp(q1, p[2]!, e), p[3]!)).toBeLessThan(1e-13);
    }
  });

  it('typed errors where the theorem does not hold, with the largest μ', () => {
    const first: S3BezierSpec = { kind: 'bezier', points: [[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0, 0.8, 0], [0, 0, 1, 0]], lambdas: [0, 0, 0] };
    expect(codeOf(() => c.theorem1Join(first, [0, 0, 0], 0))).toBe('not-positive');
    expect(codeOf(() => c.theorem1Join(first, [-3, 0, 0], 1))).toBe('not-positive');
    expect(codeOf(() => c.theorem1Join({ ...first, lambdas: [0, 0, -3] }, [0, 0, 0], 1))).toBe('not-positive');
    expect(codeOf(() => c.theorem1Join(first, [], 1))).toBe('degree-out-of-range');
    expect(codeOf(() => c.theorem1Join(first, [0, 99, 0], 1))).toBe('param-out-of-range');
    // λ = 0: a = b = 3, so the arc μθ from P3 to Q1 must stay below π, θ = ∠(P2, P3).
    const theta = angle([0.6, 0, 0.8, 0], [0, 0, 1, 0]);
    const e = errorOf(() => c.theorem1Join(first, [0, 0, 0], 4 / theta));
    expect(e.code).toBe('param-out-of-range');
    expect(Math.abs((e.max as number) - Math.PI / theta)).toBeLessThan(1e-12);
  });
});

/** A random G¹ spline with λ1, λ3 ∈ (−2.5, 1), λ2 ∈ (−3, 3). */
function splineCurve(r: () => number, count: number, tangentScale = 1): S3SplineSpec {
  const lambdas = Array.from({ length: count - 1 }, () => [-2.5 + 3.5 * r(), -3 + 6 * r(), -2.5 + 3.5 * r()]);
  return { kind: 'spline', points: walk(r, count, 0.2 + 0.6 * r()), lambdas, tangentScale };
}

describe('the G¹ spline (3.2.2): inner Bézier points, end tangents, μ_i, knots', () => {
  const r = rng(1306);
  const splines = [splineCurve(r, 2), splineCurve(r, 6), splineCurve(r, 9, 1 / 3), splineCurve(r, 7, 1.4)];

  it('inner Bézier points v_i, ω_i by the thesis’s formulas, computed here', () => {
    for (const s of splines) {
      const q = s.points as Quat[];
      const m = q.length - 1;
      const { v, omega } = c.innerBezierPoints(s);
      expect([v.length, omega.length]).toEqual([m + 1, m + 1]);
      const qq = (i: number): Quat => q[Math.min(Math.max(i, 0), m)]!;
      for (let i = 0; i <= m; i++) {
        // v_i = (2(q_{i−1}·q_i)q_i − q_{i−1} + q_{i+1})/‖…‖, ω_i = 2(v_i·q_i)q_i − v_i, then Slerp(q_i, ·, s).
        const vi = unit(add(sub(scale(qq(i), 2 * dot(qq(i - 1), qq(i))), qq(i - 1)), qq(i + 1)));
        const wi = sub(scale(qq(i), 2 * dot(vi, qq(i))), vi);
        expect(dist(v[i]!, slerp(qq(i), vi, s.tangentScale!))).toBeLessThan(1e-14);
        expect(dist(omega[i]!, slerp(qq(i), unit(wi), s.tangentScale!))).toBeLessThan(1e-14);
      }
      // q_i is the arc midpoint of ω_i and v_i (the reason for G¹).
      for (let i = 1; i < m; i++) expect(dist(slerp(omega[i]!, v[i]!, 0.5), q[i]!)).toBeLessThan(1e-13);
    }
  });

  it('segment end tangents: (3+λ1) q_i ln(q_i⁻¹v_i), (3+λ3) q_{i+1} ln(ω_{i+1}⁻¹q_{i+1}), and one-sided differences × span', () => {
    for (const s of splines) {
      const q = s.points as Quat[];
      const { v, omega } = c.innerBezierPoints(s);
      const ends = c.segmentEndTangents(s);
      const knots = c.chordLengthKnots(s);
      expect(ends.length).toBe(q.length - 1);
      ends.forEach(({ start, end }, i) => {
        const [l1, , l3] = s.lambdas[i] as [number, number, number];
        expect(dist(start, scale(mul(q[i]!, logUnit(mul(conj(q[i]!), v[i]!))), 3 + l1))).toBeLessThan(1e-13);
        expect(dist(end, scale(mul(q[i + 1]!, logUnit(mul(conj(omega[i + 1]!), q[i + 1]!))), 3 + l3))).toBeLessThan(1e-13);
        // Second-order one-sided differences inside the segment, in u, times the span.
        const span = knots[i + 1]! - knots[i]!;
        const h = 1e-5 * span;
        const a = lib.s3.evaluate(s, [knots[i]!, knots[i]! + h, knots[i]! + 2 * h]);
        const b = lib.s3.evaluate(s, [knots[i + 1]! - 2 * h, knots[i + 1]! - h, knots[i + 1]!]);
        const fdStart = scale(add(sub(scale(at(a, 1), 4), scale(at(a, 0), 3)), scale(at(a, 2), -1)), span / (2 * h));
        const fdEnd = scale(add(sub(scale(at(b, 2), 3), scale(at(b, 1), 4)), at(b, 0)), span / (2 * h));
        expect(dist(fdStart, start)).toBeLessThan(1e-6 * (1 + len(start)));
        expect(dist(fdEnd, end)).toBeLessThan(1e-6 * (1 + len(end)));
      });
    }
  });

  it('joint ratios μ_i: measured by finite differences, by the formula (3+λ1⁽ⁱ⁾)/(3+λ3⁽ⁱ⁻¹⁾)', () => {
    for (const s of splines) {
      const ratios = c.jointRatios(s);
      const knots = c.chordLengthKnots(s);
      expect(ratios.length).toBe(Math.max(0, s.points.length - 2));
      ratios.forEach(({ measured, formula }, k) => {
        const i = k + 1;
        expect(formula).toBeCloseTo((3 + s.lambdas[i]![0]!) / (3 + s.lambdas[i - 1]![2]!), 14);
        // Local tangents from either side of the knot t_i (the global derivative jumps there).
        const [left, right] = [knots[i]! - knots[i - 1]!, knots[i + 1]! - knots[i]!];
        const h = 1e-5 * Math.min(left, right);
        const p = lib.s3.evaluate(s, [knots[i]! - 2 * h, knots[i]! - h, knots[i]!, knots[i]! + h, knots[i]! + 2 * h]);
        const incoming = scale(add(sub(scale(at(p, 2), 3), scale(at(p, 1), 4)), at(p, 0)), left / (2 * h));
        const outgoing = scale(add(sub(scale(at(p, 3), 4), scale(at(p, 2), 3)), scale(at(p, 4), -1)), right / (2 * h));
        const fd = dot(outgoing, incoming) / dot(incoming, incoming);
        expect(Math.abs(fd - formula)).toBeLessThan(1e-6 * formula);
        expect(Math.abs(measured - formula)).toBeLessThan(1e-9 * formula);
        expect(tangentAngle(incoming, outgoing, at(p, 2))).toBeLessThan(1e-6);
      });
    }
  });

  it('arc-length knots: the great-circle angles (closed form and a quadrature of |d/dt Slerp|), chord-length knots the R⁴ chords', () => {
    for (const s of splines) {
      const q = s.points as Quat[];
      const arc = c.arcLengthKnots(s);
      const chord = c.chordLengthKnots(s);
      expect([arc[0], chord[0]]).toEqual([0, 0]);
      for (let i = 0; i + 1 < q.length; i++) {
        expect(Math.abs(arc[i + 1]! - arc[i]! - Math.acos(Math.min(1, dot(q[i]!, q[i + 1]!))))).toBeLessThan(1e-7);
        // Arc length of the great arc from q_i to q_{i+1}: composite Simpson over the
        // central-difference speed of the slerp of the API.
        const N = 64;
        const h = 1e-6;
        let sum = 0;
        for (let k = 0; k <= N; k++) {
          const t = k / N;
          const w = k === 0 || k === N ? 1 : k % 2 ? 4 : 2;
          const pts = lib.s3.slerpPoints(q[i]!, q[i + 1]!, [t - h, t + h]);
          sum += (w * dist(at(pts, 1), at(pts, 0))) / (2 * h);
        }
        expect(Math.abs(arc[i + 1]! - arc[i]! - sum / (3 * N))).toBeLessThan(1e-8);
        expect(Math.abs(chord[i + 1]! - chord[i]! - dist(q[i]!, q[i + 1]!))).toBeLessThan(1e-15);
      }
    }
  });
});

describe('curve-length knots: the length of each segment itself', () => {
  it('a quadrature written here (Simpson over the speed ‖dq/du‖ of the API’s derivative), ≥ the arc-length knots, = them for two keyframes', () => {
    const r = rng(1308);
    for (const s of [splineCurve(r, 2), splineCurve(r, 5), splineCurve(r, 6, 0.6)]) {
      const len = c.curveLengthKnots(s);
      const arc = c.arcLengthKnots(s);
      const knots = c.chordLengthKnots(s);
      expect(len.length).toBe(s.points.length);
      for (let i = 0; i + 1 < s.points.length; i++) {
        // ∫ ‖dq/du‖ du over [t_i, t_{i+1}]: the same length in the global parameter.
        const N = 2000;
        const us = Float64Array.from({ length: N + 1 }, (_, k) => knots[i]! + ((knots[i + 1]! - knots[i]!) * k) / N);
        // Inside the segment at both ends (the derivative jumps at the knots).
        us[0] = us[0]! + 1e-12 * (knots[i + 1]! - knots[i]!);
        us[N] = us[N]! - 1e-12 * (knots[i + 1]! - knots[i]!);
        const d = lib.s3.derivative(s, us, 1);
        let sum = 0;
        for (let k = 0; k <= N; k++) sum += (k === 0 || k === N ? 1 : k % 2 ? 4 : 2) * len4(d, k);
        const simpson = (sum * (knots[i + 1]! - knots[i]!)) / (3 * N);
        const L = len[i + 1]! - len[i]!;
        expect(Math.abs(L - simpson)).toBeLessThan(1e-9 * L);
        expect(L).toBeGreaterThanOrEqual(arc[i + 1]! - arc[i]! - 1e-15);
      }
      if (s.points.length === 2) expect(Math.abs(len[1]! - arc[1]!)).toBeLessThan(1e-13);
    }
  });
});

describe('limits, the same in every layer or stated', () => {
  it('the library takes the core’s 4096 keyframes and refuses 4097; the viewer’s sampler holds 64', () => {
    expect(c.limits).toEqual({ keyframes: 4096, viewerKeyframes: 64, bezierPoints: 11, viewerSamples: 8192, maxAbsT: 1000 });
    expect(new raw.S3Sampler().maxPoints()).toBe(c.limits.viewerKeyframes);
    const r = rng(1307);
    const big = splineCurve(r, c.limits.keyframes);
    expect(c.arcLengthKnots(big).length).toBe(4096);
    expect(c.jointRatios(big).length).toBe(4094);
    expect(c.innerBezierPoints(big).v.length).toBe(4096);
    const tooBig: S3SplineSpec = { ...big, points: [...(big.points as Quat[]), (big.points as Quat[])[0]!], lambdas: [...big.lambdas, [0, 0, 0]] };
    const e = errorOf(() => c.arcLengthKnots(tooBig));
    expect([e.code, e.given, e.expected]).toEqual(['point-count', 4097, '2 to 4096 data points']);
    // Algorithm 1: 11 control points (degree 10) in every layer.
    expect(c.elevatedPoints({ kind: 'bezier', points: walk(r, 11), lambdas: Array(10).fill(0) }).length).toBe(12);
    expect(codeOf(() => c.elevatedPoints({ kind: 'bezier', points: walk(r, 12), lambdas: Array(11).fill(0) }))).toBe('point-count');
  });
});
