/**
 * (a) S³ Algorithm-1 sampling, 10⁵ points (thesis Example 1, λ = (−2.8, −2.6, −2.6)): wasm
 * (`s3Evaluate`, f64, including the boundary copies of t in and wxyz out) against what a
 * three.js user would write (Quaternion.slerpQuaternions in the same de Casteljau scheme)
 * and a plain-JS f64 port with a careful slerp; accuracy against the plain-JS reference.
 */
import { Quaternion } from 'three';
import { fmt, scalingTable, table, time, verdict } from './common.mjs';

// Example 1 control points (w, x, y, z), normalised, and set A.
const RAW = [[12, 3, 1, 0], [4, 2, 4, 0], [-1, 1, 1, 0], [-2, 5, 1, 0]];
const P = RAW.map((q) => {
  const n = Math.hypot(...q);
  return q.map((v) => v / n);
});
const LAMBDA = [-2.8, -2.6, -2.6];
/** Degree-elevation weights of the generalized Bernstein basis, n = 3 (MATH.md). */
const W = [(3 + LAMBDA[0]) / 4, (3 + LAMBDA[1]) / 6, (1 - LAMBDA[2]) / 4];

/** Plain-JS f64 slerp of points of S³ (no hemisphere flip), series form near 0. */
function slerp(a, b, t, out) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  d = Math.min(1, Math.max(-1, d));
  const th = Math.acos(d);
  let ka;
  let kb;
  if (th < 1e-8) {
    ka = 1 - t;
    kb = t;
  } else {
    const s = Math.sin(th);
    ka = Math.sin((1 - t) * th) / s;
    kb = Math.sin(t * th) / s;
  }
  for (let i = 0; i < 4; i++) out[i] = ka * a[i] + kb * b[i];
  return out;
}

/** Algorithm 1 (n = 3): first level fixed, then the degree-4 slerp de Casteljau, into out. */
function algorithm1Js(n, out) {
  const q0 = [P[0], slerp(P[0], P[1], W[0], [0, 0, 0, 0]), slerp(P[1], P[2], W[1], [0, 0, 0, 0]), slerp(P[2], P[3], W[2], [0, 0, 0, 0]), P[3]];
  const level = Array.from({ length: 5 }, () => [0, 0, 0, 0]);
  const tmp = [0, 0, 0, 0];
  for (let i = 0; i < n; i++) {
    const t = i / (n - 1);
    for (let k = 0; k < 5; k++) for (let c = 0; c < 4; c++) level[k][c] = q0[k][c];
    for (let m = 4; m > 0; m--) {
      for (let k = 0; k < m; k++) {
        slerp(level[k], level[k + 1], t, tmp);
        for (let c = 0; c < 4; c++) level[k][c] = tmp[c];
      }
    }
    for (let c = 0; c < 4; c++) out[4 * i + c] = level[0][c];
  }
  return out;
}

/** The same with three.js quaternions (x, y, z, w) and slerpQuaternions. */
function algorithm1Three(n, out) {
  const q = (a) => new Quaternion(a[1], a[2], a[3], a[0]);
  const p = P.map(q);
  const q0 = [p[0], new Quaternion().slerpQuaternions(p[0], p[1], W[0]), new Quaternion().slerpQuaternions(p[1], p[2], W[1]), new Quaternion().slerpQuaternions(p[2], p[3], W[2]), p[3]];
  const level = Array.from({ length: 5 }, () => new Quaternion());
  for (let i = 0; i < n; i++) {
    const t = i / (n - 1);
    for (let k = 0; k < 5; k++) level[k].copy(q0[k]);
    for (let m = 4; m > 0; m--) for (let k = 0; k < m; k++) level[k].slerpQuaternions(level[k], level[k + 1], t);
    const r = level[0];
    out[4 * i] = r.w;
    out[4 * i + 1] = r.x;
    out[4 * i + 2] = r.y;
    out[4 * i + 3] = r.z;
  }
  return out;
}

/** The zero-copy path: inputs and output in wasm memory, read through views. */
function zeroCopy(mod, memory, n) {
  const s = new mod.S3UniformSampler();
  new Float64Array(memory.buffer, s.pointsPtr(), 16).set(P.flat());
  new Float64Array(memory.buffer, s.paramsPtr(), 3).set(LAMBDA);
  const run = () => {
    const len = s.sample(3, n);
    return new Float64Array(memory.buffer, s.outPtr(), len);
  };
  return run;
}

export function runS3({ mod, memory }) {
  const N = 100_000;
  const ts = Float64Array.from({ length: N }, (_, i) => i / (N - 1));
  const flat = Float64Array.from(P.flat());
  const params = Float64Array.from(LAMBDA);
  const ref = algorithm1Js(N, new Float64Array(4 * N));
  const three = algorithm1Three(N, new Float64Array(4 * N));
  const wasm = mod.s3Evaluate('bezier', flat, params, 1, ts, 0);
  const err = (a) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - ref[i])), 0);
  const fast = mod.s3SampleBezier(flat, params, N);
  const zc = zeroCopy(mod, memory, N);
  const zcOut = Float64Array.from(zc());
  const tw = time(() => mod.s3Evaluate('bezier', flat, params, 1, ts, 0), { minMs: 800 }) / N;
  const tf = time(() => mod.s3SampleBezier(flat, params, N), { minMs: 800 }) / N;
  const tz = time(zc, { minMs: 800 }) / N;
  const tj = time(() => algorithm1Js(N, new Float64Array(4 * N)), { minMs: 800 }) / N;
  const tt = time(() => algorithm1Three(N, new Float64Array(4 * N)), { minMs: 800 }) / N;
  table('(a) S³ Algorithm-1 sampling, 10⁵ points (ns per point)', ['implementation', 'ns / point', 'three.js / this', 'max |Δ| vs plain-JS f64'], [
    ['wasm, zero copy (S3UniformSampler)', fmt(tz), fmt(tt / tz), fmt(err(zcOut), 2)],
    ['wasm fast path (s3SampleBezier, copied)', fmt(tf), fmt(tt / tf), fmt(err(fast), 2)],
    ['wasm general path (s3Evaluate at given t)', fmt(tw), fmt(tt / tw), fmt(err(wasm), 2)],
    ['plain JS f64', fmt(tj), fmt(tt / tj), '0'],
    ['three.js slerpQuaternions', fmt(tt), '1', fmt(err(three), 2)],
  ]);
  console.log(`  target ≥ 5× three.js (${fmt(tt / 5)} ns/point) at ≤ 1e-12: ${verdict(tt / tz >= 5 && err(zcOut) <= 1e-12)} (measured ${fmt(tt / tz)}×, error ${fmt(err(zcOut), 2)})`);

  // (e) on S³: the zero-copy sampler against samples, and the G¹ spline (s3Evaluate at 16
  // parameters per segment) against keyframes.
  const SIZES = [10, 32, 100, 316, 1000, 3162, 10_000];
  const perSample = SIZES.map((n) => {
    const run = zeroCopy(mod, memory, n);
    return [n, time(run, { batch: Math.max(1, Math.floor(20_000 / n)) })];
  });
  const KEYS = [10, 32, 100, 316, 1000, 2048, 4095]; // at most 4096 data points
  const perKey = KEYS.map((k) => {
    const keys = Float64Array.from({ length: 4 * (k + 1) }, (_, i) => {
      const j = Math.floor(i / 4);
      const a = 0.4 * j;
      return [Math.cos(a), Math.sin(a) * 0.6, Math.sin(a) * 0.8 * Math.cos(0.3 * j), 0.1 * Math.sin(0.7 * j)][i % 4];
    });
    const params = new Float64Array(3 * k);
    const knots = mod.s3Knots(keys, params, 1);
    const end = knots[knots.length - 1];
    const ts = Float64Array.from({ length: 16 * k }, (_, i) => (end * i) / (16 * k - 1));
    return [k, time(() => mod.s3Evaluate('spline', keys, params, 1, ts, 0), { batch: Math.max(1, Math.floor(2000 / k)) })];
  });
  const scaling = [
    ...scalingTable('(e) S³ scaling (wasm): samples of the zero-copy Algorithm-1 sampler, T = a + b·n', [['samples', perSample]]),
    ...scalingTable('(e) S³ scaling (wasm): segments of a G¹ spline (s3Evaluate, 16 t per segment), T = a + b·n', [['segments', perKey]]),
  ];
  return { wasm: tw, fast: tf, zeroCopy: tz, js: tj, three: tt, err: err(zcOut), scaling };
}
