/**
 * (b) R³ λμ-B sampling of 10⁵ points: wasm (Sampler.samplePoints into wasm memory) against
 * plain-JS Float64Array code and three.js CubicBezierCurve3.getPoints (λ = μ = 0, where the
 * λμ-B curve is the cubic Bézier curve); and (e) scaling against samples and segments.
 */
import { CubicBezierCurve3, Vector3 } from 'three';
import { fmt, scalingTable, table, time, verdict } from './common.mjs';

const P = [
  [-3, -1, 0.2],
  [-2, 2, 1.5],
  [2, 2.4, -1.5],
  [3, -1, 1],
];

/** Plain JS, f64: the λμ-B basis in the same factored form as the core. */
export function lambdaMuJs(points, lambda, mu, n, out) {
  const [p0, p1, p2, p3] = points;
  const step = 1 / (n - 1);
  for (let i = 0; i < n; i++) {
    const t = i * step;
    const s = 1 - t;
    const b0 = (1 - lambda * t) * s * s * s;
    const b1 = (3 + lambda * s) * s * s * t;
    const b2 = (3 + mu * t) * s * t * t;
    const b3 = (1 - mu * s) * t * t * t;
    out[3 * i] = b0 * p0[0] + b1 * p1[0] + b2 * p2[0] + b3 * p3[0];
    out[3 * i + 1] = b0 * p0[1] + b1 * p1[1] + b2 * p2[1] + b3 * p3[1];
    out[3 * i + 2] = b0 * p0[2] + b1 * p1[2] + b2 * p2[2] + b3 * p3[2];
  }
  return out;
}

function wasmSampler(mod, memory, family, points, global, segment = [], joint = []) {
  const s = new mod.Sampler();
  s.setFamily(family, 3);
  s.setTopology(points.length, false);
  new Float64Array(memory.buffer, s.controlPtr(), 3 * points.length).set(points.flat());
  new Float64Array(memory.buffer, s.paramsPtr(), global.length).set(global);
  if (segment.length) new Float64Array(memory.buffer, s.segmentParamsPtr(), segment.length).set(segment);
  if (joint.length) new Float64Array(memory.buffer, s.jointParamsPtr(), joint.length).set(joint);
  return s;
}

export function runR3({ mod, memory }) {
  const N = 100_000;
  const results = {};
  // (b) one λμ-B curve, 10⁵ points.
  for (const [lambda, mu] of [[0, 0], [1, -2]]) {
    const s = wasmSampler(mod, memory, 'lambda_mu', P, [lambda, mu]);
    const out = new Float64Array(3 * N);
    const tw = time(() => s.samplePoints(N));
    const tj = time(() => lambdaMuJs(P, lambda, mu, N, out));
    const wasmPts = new Float64Array(memory.buffer, s.pointsPtr(), s.pointsLen());
    let err = 0;
    for (let i = 0; i < out.length; i++) err = Math.max(err, Math.abs(out[i] - wasmPts[i]));
    const row = { wasm: tw / N, js: tj / N, err };
    if (lambda === 0 && mu === 0) {
      const c = new CubicBezierCurve3(...P.map((p) => new Vector3(...p)));
      row.three = time(() => c.getPoints(N - 1)) / N;
    }
    results[`${lambda},${mu}`] = row;
    s.free();
  }
  const r0 = results['0,0'];
  const r1 = results['1,-2'];
  table('(b) R³ λμ-B sampling, 10⁵ points (ns per point)', ['case', 'wasm', 'plain JS f64', 'three.js getPoints', 'JS/wasm', 'three/wasm', 'max |Δ| vs JS', 'target ≥ 2× JS'], [
    ['λ = μ = 0', fmt(r0.wasm), fmt(r0.js), fmt(r0.three), fmt(r0.js / r0.wasm), fmt(r0.three / r0.wasm), fmt(r0.err, 2), verdict(r0.js / r0.wasm >= 2)],
    ['λ = 1, μ = −2', fmt(r1.wasm), fmt(r1.js), '—', fmt(r1.js / r1.wasm), '—', fmt(r1.err, 2), verdict(r1.js / r1.wasm >= 2)],
  ]);

  // (e) scaling: total cost T(n) of one call against samples of one curve, and against
  // segments of a spline (Xu–Wang cubic, 16 samples each), fitted by T = a + b·n.
  const SIZES = [10, 32, 100, 316, 1000, 3162, 10_000];
  const perSample = SIZES.map((n) => {
    const s = wasmSampler(mod, memory, 'lambda_mu', P, [1, -2]);
    const t = time(() => s.samplePoints(n), { batch: Math.max(1, Math.floor(20_000 / n)) });
    s.free();
    return [n, t];
  });
  const perSegment = SIZES.map((k) => {
    const pts = Array.from({ length: k + 3 }, (_, i) => [i * 0.5, Math.sin(i), Math.cos(i * 0.3)]);
    const s = wasmSampler(mod, memory, 'xu_wang_cubic', pts, [], Array.from({ length: k }, () => 1));
    const t = time(() => s.samplePoints(16), { batch: Math.max(1, Math.floor(2000 / k)) });
    s.free();
    return [k, t];
  });
  const fits = scalingTable('(e) R³ scaling (wasm): total time of one call, fitted by T = a + b·n', [
    ['samples of one λμ-B curve', perSample],
    ['segments of a Xu–Wang spline (16 samples each)', perSegment],
  ]);
  return { b: results, e: fits };
}
