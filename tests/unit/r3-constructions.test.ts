/**
 * The R³ constructions of issue 13 through the library module (web/pkg/lib), each checked
 * against the mathematics written here — the thesis's formulas (2-6, 2-7, 2-8, the steps of
 * 2.2.2, the bases of 1.2.3 / 1.2.4), finite differences and identities — never against the
 * core's own output for the same quantity.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadLibrary, type Library } from '../../web/src/core/batch';
import { isCurveError } from '../../web/src/core/errors';
import type {
  BetaJointConstruction,
  BetaJointQuantities,
  BetaSegmentLabel,
  EndCurvatures,
  GammaJoint,
  JointContinuity,
  R3Constructions,
  SplineGeometry,
  SplineSegment,
  SplineSpec,
} from '../../web/src/core/r3constructions';
import { CurveSampler } from '../../web/src/core/sampler';
import { rng } from './rng';
import { loadCore } from './wasm';

let lib: Library;
let c: R3Constructions;
beforeAll(async () => {
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
  c = lib.r3c;
  await loadCore(); // the viewer's module, for its joint buffer
});

type V = [number, number, number];
const at = (a: ArrayLike<number>, i: number): V => [a[3 * i]!, a[3 * i + 1]!, a[3 * i + 2]!];
const add = (a: V, b: V): V => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const mul = (s: number, a: V): V => [s * a[0], s * a[1], s * a[2]];
const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: V): number => Math.hypot(...a);
const dist = (a: V, b: V): number => norm(sub(a, b));
const sum = (vs: V[]): V => vs.reduce((s, v) => add(s, v), [0, 0, 0] as V);
const binom = (n: number, k: number): number => (k < 0 || k > n ? 0 : k === 0 ? 1 : (binom(n, k - 1) * (n - k + 1)) / k);

/** A spatial polygon of `n` points. */
function polygon(n: number, seed = 1): V[] {
  const r = rng(seed);
  return Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n + 0.2 * r();
    return [3 * Math.cos(a) + 0.3 * r(), 2 * Math.sin(a) + 0.3 * r(), 0.8 * Math.sin(2 * a) + 0.2 * r()] as V;
  });
}

/** The thesis's segment bases, written here: λμ-B (1.1), Liu–Tan (1.2.3, MATH.md's quartic b1), Xu–Wang (1.2.4, MATH.md's cubic b0). */
const bases: Record<string, (l: number, m: number, t: number) => number[]> = {
  lambdaMu: (l, m, t) => {
    const s = 1 - t;
    return [(1 - l * t) * s ** 3, (3 + l - l * t) * s * s * t, (3 + m * t) * s * t * t, (1 - m + m * t) * t ** 3];
  },
  liu_tan_cubic: (l, _, u) => {
    const s = 1 - u;
    return [0.5 * (1 - l * u) * s * s, 0.5 * (1 + (2 + l) * u * s), 0.5 * (1 - l * s) * u * u];
  },
  liu_tan_quartic: (l, _, u) => {
    const s = 1 - u;
    return [0.5 * (1 - l * u) * s ** 3, 0.5 * (1 + (3 + l - 2 * l * u * s) * u * s), 0.5 * (1 - l + l * u) * u ** 3];
  },
  xu_wang_cubic: (l, _, t) => [
    ((1 - l * t) * (1 - t) ** 2) / 6,
    (4 - (7 - l) * t * t + (4 - l) * t ** 3) / 6,
    (1 + (2 + l) * t + (5 - 2 * l) * t * t - (4 - l) * t ** 3) / 6,
    ((1 - l * (1 - t)) * t * t) / 6,
  ],
  xu_wang_quartic: (l, _, t) => [
    ((1 - l * t) * (1 - t) ** 3) / 6,
    (4 - 6 * t * t + (3 + l) * t ** 3 - l * t ** 4) / 6,
    (1 + (3 + l) * t + 3 * (1 - l) * t * t - 3 * (1 - l) * t ** 3 - l * t ** 4) / 6,
    ((1 - l * (1 - t)) * t ** 3) / 6,
  ],
};

/** Eq. 2-6: P′(0), P′(1), P″(0), P″(1) of the λμ-B segment P0..P3. */
function ends(p: V[], l: number, m: number): { d0: V; d1: V; dd0: V; dd1: V } {
  return {
    d0: mul(3 + l, sub(p[1]!, p[0]!)),
    d1: mul(3 + m, sub(p[3]!, p[2]!)),
    dd0: mul(6, sub(sub(p[2]!, p[1]!), mul(1 + l, sub(p[1]!, p[0]!)))),
    dd1: mul(6, sub(mul(1 + m, sub(p[3]!, p[2]!)), sub(p[2]!, p[1]!))),
  };
}

const points = (a: Float64Array): V[] => Array.from({ length: a.length / 3 }, (_, i) => at(a, i));

/** Every spline family with non-default parameters, open and (where it can) closed. */
function splines(): SplineSpec[] {
  const r = rng(7);
  const out: SplineSpec[] = [];
  const lm = (n: number, extra: number[] = []) => Array.from({ length: n }, () => [-0.8 + 1.6 * r(), -0.8 + 1.6 * r(), ...extra]);
  for (const closed of [false, true]) {
    const n = 7;
    const segs = closed ? n : n - 3;
    const joints = closed ? n : segs - 1;
    out.push({ family: 'beta', points: polygon(n), closed, segment: lm(segs), joint: Array.from({ length: joints }, () => [0.5 + r(), -2 + 4 * r()]) });
    out.push({ family: 'gamma', points: polygon(n, 2), closed, segment: Array.from({ length: segs }, () => [-0.8 + 1.6 * r(), -0.8 + 1.6 * r(), 0.5 + 2 * r()]), joint: Array.from({ length: joints }, () => [0.5 + r()]) });
    for (const family of ['liu_tan_cubic', 'liu_tan_quartic', 'xu_wang_cubic', 'xu_wang_quartic']) {
      const window = family.startsWith('liu') ? 3 : 4;
      const count = closed ? n : n - window + 1;
      out.push({ family, points: polygon(n, 3), closed, segment: Array.from({ length: count }, () => [-1.5 + 2.5 * r()]) });
    }
  }
  out.push({ family: 'lambda_mu_g1', points: polygon(8, 4), segment: lm(3), joint: [[0.7], [1.6]] });
  out.push({ family: 'lambda_mu_g2', points: polygon(6, 5), segment: lm(3), joint: [[0.7, 1.5], [1.6, -2]] });
  return out;
}

const lambdaMuFamilies = new Set(['beta', 'gamma', 'lambda_mu_g1', 'lambda_mu_g2']);

describe('R³ constructions (library module)', () => {
  it('Bézier points of every spline family: the segment by the thesis basis on its control points = Σ Q_j B_{j,D}', () => {
    for (const s of splines()) {
      const segs = c.bezierPoints(s);
      const poly = s.points as V[];
      segs.forEach((g, j) => {
        const cp = points(g.controlPoints);
        const q = points(g.bezierPoints);
        const D = g.bezierDegree;
        expect(q.length).toBe(D + 1);
        const basis = lambdaMuFamilies.has(s.family) ? bases.lambdaMu! : bases[s.family]!;
        if (!lambdaMuFamilies.has(s.family)) {
          // The B-spline-like window d_j.. (mod N).
          cp.forEach((p, k) => expect(dist(p, poly[(j + k) % poly.length]!)).toBe(0));
          expect(D).toBe(s.family.endsWith('quartic') ? 4 : 3);
        } else expect(D).toBe(4);
        const [l, m] = s.segment![j]!;
        for (let k = 0; k <= 20; k++) {
          const t = k / 20;
          const curve = sum(basis(l!, m!, t).map((b, i) => mul(b, cp[i]!)));
          const bern = sum(q.map((p, i) => mul(binom(D, i) * t ** i * (1 - t) ** (D - i), p)));
          expect(dist(curve, bern)).toBeLessThan(1e-12);
        }
      });
      // Consecutive segments share their end points (the curve is one curve).
      const n = segs.length;
      for (let j = 0; j + 1 < n || (s.closed && j < n); j++) {
        const a = points(segs[j]!.bezierPoints);
        expect(dist(a.at(-1)!, points(segs[(j + 1) % n]!.bezierPoints)[0]!)).toBeLessThan(1e-12);
      }
    }
  });

  it('the Beta-spline reduces to the uniform cubic B-spline (β1 = 1, β2 = 0, λ = μ = 0)', () => {
    const d = polygon(6);
    const segs = c.bezierPoints({ family: 'beta', points: d, closed: true, segment: Array(6).fill([0, 0]), joint: Array(6).fill([1, 0]) });
    segs.forEach((g, j) => {
      const p = points(g.controlPoints);
      const e = (k: number) => d[(j + k) % 6]!;
      expect(dist(p[0]!, mul(1 / 6, add(add(e(0), mul(4, e(1))), e(2))))).toBeLessThan(1e-14);
      expect(dist(p[1]!, mul(1 / 3, add(mul(2, e(1)), e(2))))).toBeLessThan(1e-14);
      expect(dist(p[2]!, mul(1 / 3, add(e(1), mul(2, e(2)))))).toBeLessThan(1e-14);
    });
  });

  it('derivatives of order 1–3 at the global parameter are finite differences of each other; κ, curvature vector and τ by their definitions', () => {
    const h = 1e-5;
    for (const s of splines()) {
      const knots = c.bezierPoints(s).map((g) => g.knot);
      const end = knots.at(-1)! + c.bezierPoints(s).at(-1)!.span;
      // Inside segments (away from the joints, where r′, r″ in u may jump).
      const us = knots.flatMap((k, i) => [0.3, 0.71].map((f) => k + f * ((knots[i + 1] ?? end) - k)));
      const g = c.geometry(s, us.flatMap((u) => [u - h, u, u + h]));
      us.forEach((_, i) => {
        const [lo, mid, hi] = [3 * i, 3 * i + 1, 3 * i + 2];
        const pairs: [Float64Array, Float64Array][] = [
          [g.point, g.d1],
          [g.d1, g.d2],
          [g.d2, g.d3],
        ];
        for (const [f, df] of pairs) {
          const fd = mul(1 / (2 * h), sub(at(f, hi), at(f, lo)));
          expect(dist(fd, at(df, mid))).toBeLessThan(1e-5 * (1 + norm(fd)));
        }
        const [d1, d2, d3] = [at(g.d1, mid), at(g.d2, mid), at(g.d3, mid)];
        const T = mul(1 / norm(d1), d1);
        const k = mul(1 / dot(d1, d1), sub(d2, mul(dot(d2, T), T)));
        expect(dist(at(g.curvatureVector, mid), k)).toBeLessThan(1e-12 * (1 + norm(k)));
        expect(Math.abs(g.curvature[mid]! - norm(cross(d1, d2)) / norm(d1) ** 3)).toBeLessThan(1e-12 * (1 + g.curvature[mid]!));
        const b = cross(d1, d2);
        expect(Math.abs(g.torsion[mid]! - dot(b, d3) / dot(b, b))).toBeLessThan(1e-9 * (1 + Math.abs(g.torsion[mid]!)));
      });
      // The convenience methods are the same columns.
      expect(c.torsion(s, [us[0]!])[0]).toBe(g.torsion[1]);
      expect(Array.from(c.derivative(s, [us[0]!], 3))).toEqual(Array.from(at(g.d3, 1)));
      expect(Array.from(c.curvatureVector(s, [us[0]!]))).toEqual(Array.from(at(g.curvatureVector, 1)));
    }
  });

  it('r′ in u is the closed form (3+λ)(P1 − P0)/Δ at a Gamma-spline segment start; a planar spline has τ = 0; the curvature vector is continuous at G² joints', () => {
    const s = splines().find((x) => x.family === 'gamma' && !x.closed)!;
    const segs = c.bezierPoints(s);
    const g = c.geometry(s, segs.map((x) => x.knot));
    segs.forEach((x, j) => {
      const p = points(x.controlPoints);
      const expected = mul((3 + s.segment![j]![0]!) / s.segment![j]![2]!, sub(p[1]!, p[0]!));
      expect(dist(at(g.d1, j), expected)).toBeLessThan(1e-12 * norm(expected));
      expect(g.segment[j]).toBe(j);
    });
    const planar = { ...s, points: (s.points as V[]).map((p) => [p[0], p[1], 0] as V) };
    const tau = c.torsion(planar, [0.2, 1.3, 2.9]);
    for (const v of tau) expect(Math.abs(v)).toBeLessThan(1e-9);
    // G²: the curvature vector just before a joint tends to the one at the joint.
    for (const x of segs.slice(1)) {
      const k = c.geometry(s, [x.knot - 1e-7, x.knot]).curvatureVector;
      expect(dist(at(k, 0), at(k, 1))).toBeLessThan(1e-5);
    }
  });

  it('segment bases of Liu–Tan and Xu–Wang: values by the thesis formulas, derivatives by finite differences', () => {
    const h = 1e-5;
    for (const family of ['liu_tan_cubic', 'liu_tan_quartic', 'xu_wang_cubic', 'xu_wang_quartic']) {
      const degree = family.endsWith('quartic') ? 4 : 3;
      for (const l of [-1.7, 0, 0.6]) {
        const ts = [0.1, 0.45, 0.9];
        const v = c.segmentBasis(family, degree, [l], ts);
        const k = bases[family]!(l, 0, 0).length;
        ts.forEach((t, i) => bases[family]!(l, 0, t).forEach((b, j) => expect(Math.abs(v[i * k + j]! - b)).toBeLessThan(1e-14)));
        for (const order of [1, 2] as const) {
          const d = c.segmentBasis(family, degree, [l], ts, order);
          ts.forEach((t, i) => {
            const f = (x: number) => (order === 1 ? bases[family]!(l, 0, x) : Array.from(c.segmentBasis(family, degree, [l], [x], 1)));
            const fd = f(t + h).map((b, j) => (b - f(t - h)[j]!) / (2 * h));
            fd.forEach((e, j) => expect(Math.abs(d[i * k + j]! - e)).toBeLessThan(1e-7));
            // Partition of unity: the derivatives sum to 0.
            expect(Math.abs(fd.reduce((a, b) => a + b, 0))).toBeLessThan(1e-8);
          });
        }
      }
    }
    // A λμ-B segment of a Beta-spline too.
    const v = c.segmentBasis('beta', 3, [0.5, -1], [0.3]);
    bases.lambdaMu!(0.5, -1, 0.3).forEach((b, j) => expect(Math.abs(v[j]! - b)).toBeLessThan(1e-15));
  });

  it('λμ-B end curvatures: the formula of 2.1.2 = κ of the eq. 2-6 derivatives; equal on both sides of every Beta/Gamma joint (G²)', () => {
    const single: SplineSpec = { family: 'lambda_mu', points: [[0, 0, 0], [1, 2, 0.5], [3, 2.5, -1], [4, 0, 1]], global: [1.5, -2] };
    for (const s of [single, ...splines().filter((x) => lambdaMuFamilies.has(x.family))]) {
      const e = c.endCurvatures(s);
      const segs = c.bezierPoints(s);
      e.forEach((x, j) => {
        const p = points(segs[j]!.controlPoints);
        const [l, m] = s.global ?? s.segment![j]!;
        const { d0, d1, dd0, dd1 } = ends(p, l!, m!);
        const k0 = norm(cross(d0, dd0)) / norm(d0) ** 3;
        const k1 = norm(cross(d1, dd1)) / norm(d1) ** 3;
        const f0 = (6 / (3 + l!) ** 2) * (norm(cross(sub(p[1]!, p[0]!), sub(p[2]!, p[1]!))) / norm(sub(p[1]!, p[0]!)) ** 3);
        const pairs: [number, number][] = [
          [x.formula[0]!, f0],
          [x.formula[0]!, k0],
          [x.measured[0]!, k0],
          [x.formula[1]!, k1],
          [x.measured[1]!, k1],
        ];
        for (const [got, want] of pairs) expect(Math.abs(got - want)).toBeLessThan(1e-12 * (1 + want));
      });
      if (s.family === 'beta' || s.family === 'gamma') {
        const n = e.length;
        for (let j = 0; j + 1 < n || (s.closed && j < n); j++) expect(Math.abs(e[j]!.formula[1]! - e[(j + 1) % n]!.formula[0]!)).toBeLessThan(1e-10 * e[j]!.formula[1]!);
      }
    }
    expect(code(() => c.endCurvatures({ family: 'liu_tan_cubic', points: polygon(5) }))).toBe('unknown-family');
  });

  it('the Beta-spline’s γ̃, k, E and constraint residuals; its labelling against the thesis’s steps (2)–(3) of 2.2.2', () => {
    for (const s of splines().filter((x) => x.family === 'beta')) {
      const d = s.points as V[];
      const N = d.length;
      const q = c.betaSpline(s);
      const segs = c.bezierPoints(s);
      const P = (j: number, k: number): V => at(segs[j]!.controlPoints, k);
      for (const j of q.joints) {
        const [b1, b2, m, l] = [j.beta1, j.beta2, j.muIn, j.lambdaOut];
        expect([b1, b2]).toEqual(s.joint![j.joint]);
        expect([m, l]).toEqual([s.segment![j.incoming]![1], s.segment![j.outgoing]![0]]);
        // The thesis's rearranged γ̃ (valid away from μ = −1) and k.
        const rearranged = ((6 / (3 + l)) * ((3 + l) / (3 + m) + b1)) / (b2 + ((b1 * 6 * (1 + m)) / (3 + m)) * (((1 + l) * (3 + m)) / ((3 + l) * (1 + m)) + b1));
        expect(Math.abs(j.gammaTilde - rearranged)).toBeLessThan(1e-12 * Math.abs(rearranged));
        expect(Math.abs(j.k - (b1 * (3 + m)) / (3 + l))).toBeLessThan(1e-14);
        // E is the polygon vertex, on the lines of both inner legs.
        expect(dist(at(j.e, 0), d[j.vertex]!)).toBeLessThan(1e-12);
        expect(norm(cross(sub(at(j.e, 0), P(j.outgoing, 1)), sub(P(j.outgoing, 2), P(j.outgoing, 1))))).toBeLessThan(1e-11);
        // The constraints by eq. 2-6 here, and the reported residuals.
        const s0 = ends([0, 1, 2, 3].map((k) => P(j.incoming, k)), s.segment![j.incoming]![0]!, m);
        const s1 = ends([0, 1, 2, 3].map((k) => P(j.outgoing, k)), l, s.segment![j.outgoing]![1]!);
        expect(dist(s1.d0, mul(b1, s0.d1))).toBeLessThan(1e-11);
        expect(dist(s1.dd0, add(mul(b2, s0.d1), mul(b1 * b1, s0.dd1)))).toBeLessThan(1e-10);
        for (const r of [j.constraints.position, j.constraints.first, j.constraints.second]) expect(r.relative).toBeLessThan(1e-13);
        expect(dist(at(j.point, 0), P(j.outgoing, 0))).toBe(0);
      }
      // Labelling: segment j's inner points on the edge d_{j+1} d_{j+2}; our joint i is the thesis's i + 1.
      q.segments.forEach((g) => expect(g.edge).toEqual([(g.segment + 1) % N, (g.segment + 2) % N]));
      const thesis = (k: number) => q.joints.find((j) => j.thesisIndex === k);
      q.joints.forEach((j) => expect(j.thesisIndex).toBe(s.closed ? (j.joint + 1) % N : j.joint + 1));
      // Closed: every segment; open (clamped): the segments with a joint at both ends.
      const n = segs.length;
      const inner = s.closed ? Array.from({ length: N }, (_, i) => i) : Array.from({ length: n - 2 }, (_, i) => i + 1);
      expect(inner.length).toBeGreaterThan(0);
      for (const i of inner) {
        // Step (2): P_{3i+1} = [(1 + β²_{1,i+1} γ̃_{i+1}) E_{i+1} + γ̃_i E_{i+2}] / (1 + γ̃_i + β²_{1,i+1} γ̃_{i+1}).
        const [gi, next] = [thesis(i)!.gammaTilde, thesis(s.closed ? (i + 1) % N : i + 1)!];
        const right = next.beta1 ** 2 * next.gammaTilde;
        const [e1, e2] = [d[(i + 1) % N]!, d[(i + 2) % N]!];
        const p1 = mul(1 / (1 + gi + right), add(mul(1 + right, e1), mul(gi, e2)));
        const p2 = mul(1 / (1 + gi + right), add(mul(right, e1), mul(1 + gi, e2)));
        expect(dist(P(i, 1), p1)).toBeLessThan(1e-12);
        expect(dist(P(i, 2), p2)).toBeLessThan(1e-12);
        // Step (3): P_{3i} = (P_{3i+1} + β_{1,i} k P_{3i−1}) / (1 + β_{1,i} k), k of the thesis's joint i.
        const k = thesis(i)!.k;
        const p0 = mul(1 / (1 + k), add(P(i, 1), mul(k, P((i + N - 1) % N, 2))));
        expect(dist(P(i, 0), p0)).toBeLessThan(1e-12);
      }
    }
  });

  it('the Gamma-spline’s r read back on both edges, the C¹ ratio of eq. 2-1, C¹ in the global parameter', () => {
    for (const s of splines().filter((x) => x.family === 'gamma')) {
      const q = c.gammaSpline(s);
      const segs = c.bezierPoints(s);
      expect(Array.from(q.knots)).toEqual([...segs.map((g) => g.knot), segs.at(-1)!.knot + segs.at(-1)!.span]);
      const n = segs.length;
      for (const j of q.joints) {
        expect(j.r).toBe(s.joint![j.joint]![0]);
        expect(Math.abs(j.rIncomingEdge - j.r)).toBeLessThan(1e-12);
        expect(Math.abs(j.rOutgoingEdge - j.r)).toBeLessThan(1e-12);
        const [a, b] = [j.joint, (j.joint + 1) % n];
        const want = ((3 + s.segment![b]![0]!) * s.segment![a]![2]!) / ((3 + s.segment![a]![1]!) * s.segment![b]![2]!);
        expect(Math.abs(j.c1Ratio - want)).toBeLessThan(1e-14 * want);
        const pa = points(segs[a]!.controlPoints);
        const pb = points(segs[b]!.controlPoints);
        expect(Math.abs(dist(pa[2]!, pa[3]!) / dist(pb[0]!, pb[1]!) - want)).toBeLessThan(1e-12 * want);
        // C¹: (3+μ_a)(P3 − P2)/Δ_a = (3+λ_b)(Q1 − Q0)/Δ_b.
        const left = mul((3 + s.segment![a]![1]!) / s.segment![a]![2]!, sub(pa[3]!, pa[2]!));
        const right = mul((3 + s.segment![b]![0]!) / s.segment![b]![2]!, sub(pb[1]!, pb[0]!));
        expect(dist(left, right)).toBeLessThan(1e-12 * norm(left));
      }
    }
  });

  it('one G² joint by the Beta-constraints: P4, P5 satisfy them for any λ1, μ2 and P6; E is on both lines', () => {
    const r = rng(3);
    for (let k = 0; k < 50; k++) {
      const p = polygon(4, k + 10);
      const [mu1, lambda2, beta1, beta2] = [-2 + 4 * r(), -2 + 4 * r(), 0.2 + 3 * r(), -5 + 10 * r()];
      const j = c.betaJoint({ points: [p[1]!, p[2]!, p[3]!], mu1, lambda2, beta1, beta2 });
      const [p4, p5, e] = [at(j.p4, 0), at(j.p5, 0), at(j.e, 0)];
      const [l1, m2] = [-2 + 4 * r(), -2 + 4 * r()];
      const s0 = ends(p, l1, mu1);
      const s1 = ends([p[3]!, p4, p5, [r(), r(), r()]], lambda2, m2);
      const scale = 1 + norm(s0.d1) + norm(s0.dd1) * beta1 * beta1 + Math.abs(beta2) * norm(s0.d1);
      expect(dist(s1.d0, mul(beta1, s0.d1))).toBeLessThan(1e-12 * scale);
      expect(dist(s1.dd0, add(mul(beta2, s0.d1), mul(beta1 * beta1, s0.dd1)))).toBeLessThan(1e-12 * scale);
      // E on the line P1P2 and on the line P5P4 (figure 2-12), and the thesis's E − P4 = γ̃(P4 − P5).
      const size = 1 + norm(e);
      expect(norm(cross(sub(e, p[1]!), sub(p[2]!, p[1]!)))).toBeLessThan(1e-10 * size);
      expect(norm(cross(sub(e, p4), sub(p5, p4)))).toBeLessThan(1e-10 * size * (1 + dist(p5, p4)));
      expect(dist(sub(e, p4), mul(j.gammaTilde, sub(p4, p5)))).toBeLessThan(1e-10 * size);
      expect(Math.abs(j.k - (beta1 * (3 + mu1)) / (3 + lambda2))).toBeLessThan(1e-14);
    }
    expect(code(() => c.betaJoint({ points: [[0, 0, 0], [1, 0, 0], [1, 1, 0]], mu1: 0, lambda2: 0, beta1: 0, beta2: 0 }))).toBe('not-positive');
    expect(code(() => c.betaJoint({ points: [[0, 0, 0], [1, 0, 0], [1, 1, 0]], mu1: 0, lambda2: 0, beta1: 1, beta2: -4 }))).toBe('zero-denominator');
    expect(code(() => c.betaJoint({ points: [[0, 0, 0], [1, 0, 0], [1, 1, 0]], mu1: 9, lambda2: 0, beta1: 1, beta2: 0 }))).toBe('param-out-of-range');
  });

  it('joint residuals as absolute quantities: a G¹ chain jumps in r′ by exactly (β1 − 1)(3+μ)|P3 − P2|', () => {
    const s = splines().find((x) => x.family === 'lambda_mu_g1')!;
    const segs = c.bezierPoints(s);
    const joints = c.joints(s);
    expect(joints.length).toBe(2);
    joints.forEach((j, i) => {
      expect([j.incoming, j.outgoing]).toEqual([i, i + 1]);
      const p = points(segs[i]!.controlPoints);
      const want = Math.abs(s.joint![i]![0]! - 1) * (3 + s.segment![i]![1]!) * dist(p[3]!, p[2]!);
      expect(Math.abs(j.d1!.value - want)).toBeLessThan(1e-12 * want);
      expect(j.position.value).toBe(0);
      expect(j.tangentAngle).toBeLessThan(1e-12);
      expect(dist(at(j.point, 0), p[3]!)).toBe(0);
      expect(j.gLevel).toBeGreaterThanOrEqual(1);
      expect(j.cLevel).toBe(0);
      // The relative residual is the value over its scale (continuity.rs): max |r_u|.
      const d = ends(p, s.segment![i]![0]!, s.segment![i]![1]!).d1;
      expect(Math.abs(j.d1!.relative - want / Math.max(norm(d), s.joint![i]![0]! * norm(d)))).toBeLessThan(1e-12);
    });
    // A closed Beta-spline: G² at every joint, curvature-vector jump ≈ 0 in absolute terms.
    for (const j of c.joints(splines().find((x) => x.family === 'beta' && x.closed)!)) {
      expect(j.gLevel).toBe(2);
      expect(j.curvatureVector!.value).toBeLessThan(1e-12);
      expect(j.cUndefined).toBeNull();
    }
  });

  it('the viewer’s joint buffer, read through its named layout, is the library’s joint continuity', () => {
    for (const s of splines().filter((x) => ['beta', 'gamma', 'lambda_mu_g1', 'xu_wang_cubic'].includes(x.family))) {
      const v = new CurveSampler();
      v.setFamily(s.family, 3);
      const pts = s.points as V[];
      v.setTopology(pts.length, s.closed ?? false);
      v.setPoints(pts);
      v.setSegmentParams(s.segment ?? []);
      v.setJointParams(s.joint ?? []);
      v.update(64, 16);
      const records = v.jointRecords;
      const joints = c.joints(s);
      expect(records.length).toBe(joints.length);
      records.forEach((r, i) => {
        const j = joints[i]!;
        expect(dist(r.position as V, at(j.point, 0))).toBe(0);
        expect([r.gap, r.angle, r.d1, r.d2, r.curvatureVector]).toEqual([j.position.relative, j.tangentAngle, j.d1?.relative ?? -1, j.d2?.relative ?? -1, j.curvatureVector?.relative ?? -1]);
        expect([r.cLevel, r.gLevel, r.incoming]).toEqual([j.cLevel ?? -1, j.gLevel ?? -1, j.incoming]);
      });
    }
  });

  it('every output has exactly the fields its TypeScript type declares (the types cannot drift from the core)', () => {
    // `fields<T>()({...})` compiles only when the object lists every key of T and no other.
    const fields =
      <T>() =>
      <K extends Record<keyof T, true>>(k: K & Record<Exclude<keyof K, keyof T>, never>): string[] =>
        Object.keys(k).sort();
    const keys = (o: object): string[] => Object.keys(o).sort();
    const beta = splines().find((x) => x.family === 'beta' && x.closed)!;
    const gamma = splines().find((x) => x.family === 'gamma')!;
    expect(keys(c.bezierPoints(beta)[0]!)).toEqual(fields<SplineSegment>()({ segment: true, knot: true, span: true, controlPoints: true, bezierDegree: true, bezierPoints: true }));
    expect(keys(c.geometry(beta, [0.5]))).toEqual(fields<SplineGeometry>()({ segment: true, t: true, point: true, d1: true, d2: true, d3: true, curvature: true, curvatureVector: true, torsion: true }));
    expect(keys(c.endCurvatures(beta)[0]!)).toEqual(fields<EndCurvatures>()({ segment: true, formula: true, measured: true }));
    const q = c.betaSpline(beta);
    expect(keys(q)).toEqual(['joints', 'segments']);
    expect(keys(q.segments[0]!)).toEqual(fields<BetaSegmentLabel>()({ segment: true, polygon: true, edge: true }));
    expect(keys(q.joints[0]!)).toEqual(
      fields<BetaJointQuantities>()({ joint: true, thesisIndex: true, incoming: true, outgoing: true, vertex: true, beta1: true, beta2: true, muIn: true, lambdaOut: true, gammaTilde: true, k: true, point: true, e: true, constraints: true }),
    );
    expect(keys(q.joints[0]!.constraints)).toEqual(['first', 'position', 'second']);
    const g = c.gammaSpline(gamma);
    expect(keys(g)).toEqual(['joints', 'knots']);
    expect(keys(g.joints[0]!)).toEqual(fields<GammaJoint>()({ joint: true, vertex: true, r: true, rIncomingEdge: true, rOutgoingEdge: true, c1Ratio: true, c1RatioMeasured: true }));
    expect(keys(c.betaJoint({ points: [[0, 0, 0], [1, 0, 0], [1, 1, 0]], mu1: 0, lambda2: 0, beta1: 1, beta2: 0 }))).toEqual(fields<BetaJointConstruction>()({ p4: true, p5: true, e: true, gammaTilde: true, k: true }));
    expect(keys(c.joints(beta)[0]!)).toEqual(
      fields<JointContinuity>()({ incoming: true, outgoing: true, point: true, scale: true, position: true, tangentAngle: true, d1: true, d2: true, curvatureVector: true, cLevel: true, gLevel: true, cUndefined: true, gUndefined: true }),
    );
    expect(keys(c.joints(beta)[0]!.position)).toEqual(['relative', 'value']);
  });

  it('throws typed CurveErrors for bad input', () => {
    const s = splines()[0]!;
    for (const [f, want] of [
      [() => c.geometry(s, [99]), 'param-out-of-range'],
      [() => c.geometry(s, [Number.NaN]), 'not-finite'],
      [() => c.bezierPoints({ ...s, points: polygon(2) }), 'point-count'],
      [() => c.bezierPoints({ ...s, segment: s.segment!.map(() => [9, 0]) }), 'param-out-of-range'],
      [() => c.bezierPoints({ family: 'nope', points: polygon(4) }), 'unknown-family'],
      [() => c.segmentBasis('liu_tan_cubic', 3, [99], [0.5]), 'param-out-of-range'],
      [() => c.segmentBasis('liu_tan_cubic', 3, [0], [1.5]), 'param-out-of-range'],
      [() => c.betaSpline({ points: polygon(7), joint: [[0, 0], [1, 0], [1, 0]] }), 'param-out-of-range'],
      [() => c.bezierPoints({ family: 'gen_bernstein', degree: 7, points: polygon(8) }), 'count-out-of-range'],
    ] as const) expect(code(f)).toBe(want);
  });
});

function code(f: () => unknown): string | undefined {
  try {
    f();
  } catch (e) {
    return isCurveError(e) ? e.code : `not a CurveError: ${String(e)}`;
  }
  return undefined;
}
