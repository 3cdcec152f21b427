/**
 * (f) The general entry points of issue 12 at 10⁵ random sorted t, each against its peer in
 * the same run, with the agreement (max |Δ|, target ≤ 1e-12) and the targets printed:
 * R³ λμ-B (`R3Batching` zero copy, the library's `ShapeSplines.evaluate` copied) against the
 * same formula in plain JS; S³ Algorithm 1 of degree 3 and 6 and the G¹ spline of 64
 * keyframes (`S3Batching` zero copy, the library's `S3Api.evaluate` copied) against the same
 * construction written with three.js `slerpQuaternions`; and `S3UniformSampler` against
 * three.js for every degree 1..10. Control points: a random walk on S³ with 0.5 rad steps
 * (seeded), so that three.js's hemisphere flip never triggers. Agreement is measured against
 * the exact path (`s3Evaluate` of the viewer module); three.js's own deviation is printed
 * beside it (three.js 0.187, the version here, lerps and normalises below 0.0316 rad instead
 * of slerping, which the spline's short tangent legs meet: ≈ 1e-6 there).
 */
import { readFileSync, unlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'rolldown';
import { Quaternion } from 'three';
import { ROOT, fmt, table, time, verdict } from './common.mjs';

/**
 * The library API as users call it: web/src/core/batch.ts bundled for Node (rolldown, the
 * bundler vite uses), loaded on the bytes of web/pkg/lib.
 */
async function loadLibraryApi() {
  const file = join(tmpdir(), `shape-splines-bench-${process.pid}.mjs`);
  await build({ input: `${ROOT}web/src/core/batch.ts`, platform: 'node', logLevel: 'silent', output: { file, format: 'esm' } });
  const m = await import(pathToFileURL(file).href);
  unlinkSync(file);
  return m.loadLibrary(readFileSync(`${ROOT}web/pkg/lib/shape_splines_lib_bg.wasm`));
}

const N = 100_000;
/**
 * A longer warm-up than the default: the copying calls allocate a fresh output array per call
 * and were measured 6× slower in the first 250 ms than after 1 s (V8's heap sizing and tier-up).
 */
const WARM = { warmMs: 1000 };

/** xorshift64, seeded: the same inputs in every run. */
export function rng(seed) {
  let s = BigInt(seed);
  const M = (1n << 64n) - 1n;
  return () => {
    s ^= (s << 13n) & M;
    s ^= s >> 7n;
    s ^= (s << 17n) & M;
    return Number(s >> 11n) / 2 ** 53;
  };
}

/** `count` unit quaternions (wxyz), consecutive ones 0.5 rad apart on S³ in random directions. */
export function walk(r, count) {
  let q = [1, r() - 0.5, r() - 0.5, r() - 0.5];
  const unit = (v) => v.map((x) => x / Math.hypot(...v));
  q = unit(q);
  const out = [q];
  for (let i = 1; i < count; i++) {
    // A random unit direction tangent at q, then the great-circle step of 0.5 rad.
    let d = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const dot = d.reduce((s, v, k) => s + v * q[k], 0);
    d = unit(d.map((v, k) => v - dot * q[k]));
    q = unit(q.map((v, k) => Math.cos(0.5) * v + Math.sin(0.5) * d[k]));
    out.push(q);
  }
  return out;
}

const binom = (n, k) => (k < 0 || k > n ? 0 : k === 0 ? 1 : (binom(n - 1, k - 1) * n) / k);
/** Random λ_k inside the non-negativity box of the generalized Bernstein basis (3.1.1). */
export function lambdas(r, n) {
  return Array.from({ length: n }, (_, i) => {
    const k = i + 1;
    const [lo, hi] = k <= Math.ceil(n / 2) ? [-binom(n, k), binom(n, k - 1)] : [-binom(n, k - 1), binom(n, k)];
    return lo + (hi - lo) * (0.1 + 0.8 * r());
  });
}
/** Elevation weights w_k = (C(n,k) + s_k λ_k)/C(n+1,k) (MATH.md). */
const weights = (n, lam) => lam.map((l, i) => (binom(n, i + 1) + (i + 1 <= Math.ceil(n / 2) ? 1 : -1) * l) / binom(n + 1, i + 1));

const tq = (a) => new Quaternion(a[1], a[2], a[3], a[0]);

/** Algorithm 1 with three.js: the elevated points Q⁰, then de Casteljau by slerpQuaternions. */
class ThreeBezier {
  constructor(points, lam) {
    const p = points.map(tq);
    const n = p.length - 1;
    const w = weights(n, lam);
    this.q0 = [p[0], ...w.map((wk, i) => new Quaternion().slerpQuaternions(p[i], p[i + 1], wk)), p[n]];
    this.level = this.q0.map(() => new Quaternion());
  }
  /** q(t) into out at offset 4i (wxyz). */
  at(t, out, i) {
    const { q0, level } = this;
    const m = q0.length;
    for (let k = 0; k < m; k++) level[k].copy(q0[k]);
    for (let len = m - 1; len > 0; len--) for (let k = 0; k < len; k++) level[k].slerpQuaternions(level[k], level[k + 1], t);
    const r = level[0];
    out[4 * i] = r.w;
    out[4 * i + 1] = r.x;
    out[4 * i + 2] = r.y;
    out[4 * i + 3] = r.z;
  }
}

function threeBezierAt(points, lam, ts, out) {
  const c = new ThreeBezier(points, lam);
  for (let i = 0; i < ts.length; i++) c.at(ts[i], out, i);
  return out;
}

/** The G¹ spline of 3.2 with three.js: Double, Bisect, chord-length knots, Algorithm-1 segments (s = 1). */
export function threeSplineAt(data, lam, ts, out) {
  const q = data.map(tq);
  const m = q.length - 1;
  const at = (i) => q[Math.min(m, Math.max(0, i))];
  const double = (a, b) => {
    const d = 2 * a.dot(b);
    return new Quaternion(d * b.x - a.x, d * b.y - a.y, d * b.z - a.z, d * b.w - a.w);
  };
  const bisect = (a, b) => new Quaternion(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w).normalize();
  const v = [];
  const w = [];
  for (let i = 0; i <= m; i++) {
    v.push(bisect(double(at(i - 1), q[i]), at(i + 1)));
    w.push(double(v[i], q[i]).normalize());
  }
  const wxyz = (a) => [a.w, a.x, a.y, a.z];
  const segs = [];
  const knots = [0];
  for (let i = 0; i < m; i++) {
    segs.push(new ThreeBezier([q[i], v[i], w[i + 1], q[i + 1]].map(wxyz), lam.slice(3 * i, 3 * i + 3)));
    const d = [q[i + 1].x - q[i].x, q[i + 1].y - q[i].y, q[i + 1].z - q[i].z, q[i + 1].w - q[i].w];
    knots.push(knots[i] + Math.hypot(...d));
  }
  let s = 0;
  for (let i = 0; i < ts.length; i++) {
    const u = Math.min(knots[m], Math.max(0, ts[i]));
    while (s < m - 1 && u >= knots[s + 1]) s++;
    while (s > 0 && u < knots[s]) s--;
    segs[s].at(Math.min(1, Math.max(0, (u - knots[s]) / (knots[s + 1] - knots[s]))), out, i);
  }
  return out;
}

const maxDiff = (a, b) => a.reduce((m, x, i) => Math.max(m, Math.abs(x - b[i])), 0);
const sortedT = (r, end) => Float64Array.from({ length: N }, () => end * r()).sort();

/** The zero-copy batch (`S3Batching`): the curve and t written once, each call evaluates in place. */
function s3ZeroCopy(api, spec, ts) {
  const b = api.s3Batch();
  b.setCurve(spec);
  b.t(ts.length).set(ts);
  return () => b.evaluate(0, ts.length);
}

function lambdaMuJsAt(p, l, m, ts, out) {
  const [p0, p1, p2, p3] = p;
  for (let i = 0; i < ts.length; i++) {
    const t = ts[i];
    const s = 1 - t;
    const b0 = (1 - l * t) * s * s * s;
    const b1 = (3 + l * s) * s * s * t;
    const b2 = (3 + m * t) * s * t * t;
    const b3 = (1 - m * s) * t * t * t;
    out[3 * i] = b0 * p0[0] + b1 * p1[0] + b2 * p2[0] + b3 * p3[0];
    out[3 * i + 1] = b0 * p0[1] + b1 * p1[1] + b2 * p2[1] + b3 * p3[1];
    out[3 * i + 2] = b0 * p0[2] + b1 * p1[2] + b2 * p2[2] + b3 * p3[2];
  }
  return out;
}

function r3Rows(api, r) {
  const P = [[-3, -1, 0.2], [-2, 2, 1.5], [2, 2.4, -1.5], [3, -1, 1]];
  const [l, m] = [1, -2];
  const ts = sortedT(r, 1);
  const spec = { family: 'lambda_mu', degree: 3, params: [l, m], points: P };
  const b = api.r3Batch();
  b.setCurve(spec);
  b.t(N).set(ts);
  const zc = () => b.evaluate(0, N);
  const copy = () => api.r3.evaluate(spec, ts);
  const out = new Float64Array(3 * N);
  const js = () => lambdaMuJsAt(P, l, m, ts, out);
  // For reference, not a target: the same loop returning a fresh array per call, as the
  // copying call does (its cost is allocating and first touching 2.4 MB; docs/PERFORMANCE.md).
  const jsFresh = () => lambdaMuJsAt(P, l, m, ts, new Float64Array(3 * N));
  const ref = Float64Array.from(js());
  const e = Math.max(maxDiff(zc(), ref), maxDiff(copy(), ref), maxDiff(jsFresh(), ref));
  const [tz, tc, tj, tf] = [time(zc, WARM), time(copy, WARM), time(js, WARM), time(jsFresh, WARM)].map((x) => x / N);
  const rows = [['zero copy (R3Batching)', tz, 2], ['copied (library ShapeSplines.evaluate)', tc, 1], ['plain JS f64, a fresh output per call', tf, null]];
  return { label: 'R³ λμ-B (λ = 1, μ = −2)', peer: 'plain JS f64 (same formula, output reused)', rows, tp: tj, e, e3: 0 };
}

function s3Rows(api, viewer, r, kind, count) {
  const pts = walk(r, count);
  const flat = Float64Array.from(pts.flat());
  const n = count - 1;
  const lam = kind === 'bezier' ? lambdas(r, n) : Array.from({ length: n }, () => lambdas(r, 3)).flat();
  const params = Float64Array.from(lam);
  const spec = kind === 'bezier' ? { kind, points: pts, lambdas: lam } : { kind, points: pts, lambdas: Array.from({ length: n }, (_, i) => lam.slice(3 * i, 3 * i + 3)) };
  const end = kind === 'bezier' ? 1 : api.s3.knots(spec).at(-1);
  const ts = sortedT(r, end);
  const out = new Float64Array(4 * N);
  const three = kind === 'bezier' ? () => threeBezierAt(pts, lam, ts, out) : () => threeSplineAt(pts, lam, ts, out);
  const exact = () => viewer.mod.s3Evaluate(kind, flat, params, 1, ts, 0);
  const ref = exact();
  const zc = s3ZeroCopy(api, spec, ts);
  const copy = () => api.s3.evaluate(spec, ts);
  const e = Math.max(maxDiff(zc(), ref), maxDiff(copy(), ref));
  const e3 = maxDiff(three(), ref);
  const opts = { ...WARM, minMs: 800 };
  const [tz, tc, tx, tt] = [time(zc, opts), time(copy, opts), time(exact, opts), time(three, opts)].map((x) => x / N);
  const label = kind === 'bezier' ? `S³ Algorithm 1, degree ${n}` : `S³ G¹ spline, ${count} keyframes`;
  const rows =
    kind === 'bezier'
      ? [['zero copy (S3Batching)', tz, 4], ['copied (library S3Api.evaluate)', tc, 3], ['exact path (s3Evaluate, viewer module)', tx, null]]
      : [['zero copy (S3Batching)', tz, 3], ['copied (library S3Api.evaluate)', tc, 3], ['exact path (s3Evaluate, viewer module)', tx, null]];
  return { label, peer: 'three.js slerpQuaternions', rows, tp: tt, e, e3 };
}

/** S3UniformSampler against three.js at uniform t, degrees 1..10, 10⁵ samples. */
function uniformRows({ mod, memory }, r) {
  const s = new mod.S3UniformSampler();
  const ts = Float64Array.from({ length: N }, (_, i) => i / (N - 1));
  const out = new Float64Array(4 * N);
  const rows = [];
  for (let n = 1; n <= 10; n++) {
    const pts = walk(r, n + 1);
    const lam = lambdas(r, n);
    new Float64Array(memory.buffer, s.pointsPtr(), 4 * (n + 1)).set(pts.flat());
    new Float64Array(memory.buffer, s.paramsPtr(), n).set(lam);
    const zc = () => {
      const len = s.sample(n, N);
      return new Float64Array(memory.buffer, s.outPtr(), len);
    };
    const three = () => threeBezierAt(pts, lam, ts, out);
    const ref = mod.s3Evaluate('bezier', Float64Array.from(pts.flat()), Float64Array.from(lam), 1, ts, 0);
    const e3 = maxDiff(three(), ref);
    const e = maxDiff(zc(), ref);
    const tz = time(zc, { minMs: 500 }) / N;
    const tt = time(three, { minMs: 500 }) / N;
    rows.push({ n, tz, tt, e, e3 });
  }
  return rows;
}

export async function runGeneral(s3) {
  const api = await loadLibraryApi();
  const r = rng(0x2545f4914f6cdd1d);
  const cases = [r3Rows(api, r), s3Rows(api, s3, r, 'bezier', 4), s3Rows(api, s3, r, 'bezier', 7), s3Rows(api, s3, r, 'spline', 64)];
  const rows = [];
  const verdicts = [];
  for (const c of cases) {
    for (const [impl, tn, target] of c.rows) {
      const ratio = c.tp / tn;
      const ok = target === null ? '—' : verdict(ratio >= target && c.e <= 1e-12);
      if (target !== null) verdicts.push(ratio >= target && c.e <= 1e-12);
      rows.push([c.label, impl, fmt(tn), fmt(ratio), target === null ? '—' : `≥ ${target}×`, fmt(c.e, 2), ok]);
    }
    rows.push([c.label, c.peer, fmt(c.tp), '1', '', fmt(c.e3, 2), '']);
  }
  table('(f) general entry points at 10⁵ random sorted t (ns per t; library API web/src/core/batch.ts on web/pkg/lib)', ['curve', 'implementation', 'ns / t', 'peer / this', 'target', 'max |Δ| vs exact', 'met'], rows);
  const uni = uniformRows(s3, r);
  table('(f) S3UniformSampler (library module) against three.js at 10⁵ uniform t, random-walk points, every degree', ['degree', 'zero copy ns / point', 'three.js ns / point', 'three.js / this', 'max |Δ| vs exact', 'three.js max |Δ|', 'target ≥ 5×'], uni.map((u) => [u.n, fmt(u.tz), fmt(u.tt), fmt(u.tt / u.tz), fmt(u.e, 2), fmt(u.e3, 2), verdict(u.tt / u.tz >= 5 && u.e <= 1e-12)]));
  const allUni = uni.every((u) => u.tt / u.tz >= 5 && u.e <= 1e-12);
  console.log(`  uniform sampler ≥ 5× three.js for every degree 1..10: ${verdict(allUni)} (lowest ${fmt(Math.min(...uni.map((u) => u.tt / u.tz)))}×)`);
  console.log(`  general entry points, every target: ${verdict(verdicts.every(Boolean))}`);
  return { cases, uni };
}
