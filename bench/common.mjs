/** Shared helpers of the benchmark: timing, formatting, the wasm module in Node. */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));

/** One half of the wasm core (`r3` or `s3`, see scripts/build-wasm.sh), instantiated in Node. */
export async function loadWasm(half) {
  const mod = await import(`../web/pkg/${half}/shape_splines_${half}.js`);
  const out = mod.initSync({ module: readFileSync(`${ROOT}web/pkg/${half}/shape_splines_${half}_bg.wasm`) });
  return { mod, memory: out.memory };
}

/**
 * Median time of one call of `fn` in nanoseconds: warm up (≥ 3 calls and `warmMs`), then repeat batches until
 * `minMs` has passed (at least 5 batches), and take the median batch.
 */
export function time(fn, { minMs = 400, batch = 1, warmMs = 250 } = {}) {
  // Warm-up by time, not by count: V8 first runs wasm in its baseline compiler (Liftoff) and
  // optimizes hot functions on a background thread, which on a loaded 2-core machine can
  // take longer than a few calls (measured: 70 against 61 ns/point for the same sampler).
  const w0 = performance.now();
  for (let i = 0; i < 3 || performance.now() - w0 < warmMs; i++) fn();
  const samples = [];
  const start = performance.now();
  while (samples.length < 5 || performance.now() - start < minMs) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i++) fn();
    samples.push(((performance.now() - t0) * 1e6) / batch);
  }
  samples.sort((a, b) => a - b);
  return samples[Math.floor(samples.length / 2)];
}

export const fmt = (x, digits = 3) => (Number.isFinite(x) ? Number(x.toPrecision(digits)).toString() : String(x));

/** Prints a table of rows (arrays of cells) with a header. */
export function table(title, header, rows) {
  const all = [header, ...rows].map((r) => r.map(String));
  const w = header.map((_, i) => Math.max(...all.map((r) => r[i].length)));
  console.log(`\n${title}`);
  const line = (r) => `  ${r.map((c, i) => c.padEnd(w[i])).join('  ')}`;
  console.log(line(all[0]));
  console.log(`  ${w.map((n) => '-'.repeat(n)).join('  ')}`);
  for (const r of all.slice(1)) console.log(line(r));
}

export const verdict = (ok) => (ok ? 'met' : 'NOT met');

/**
 * Least-squares fit of T = a + b·n to [n, T] pairs, weighted by 1/T (relative residuals):
 * { a, b, worst } with `worst` the largest |T − (a + b·n)| / T.
 */
export function affineFit(xs) {
  let sw = 0, sn = 0, sT = 0, snn = 0, snT = 0;
  for (const [n, T] of xs) {
    const w = 1 / (T * T);
    sw += w; sn += w * n; sT += w * T; snn += w * n * n; snT += w * n * T;
  }
  const b = (sw * snT - sn * sT) / (sw * snn - sn * sn);
  const a = (sT - b * sn) / sw;
  const worst = Math.max(...xs.map(([n, T]) => Math.abs(T - (a + b * n)) / T));
  return { a, b, worst };
}

/**
 * Prints the scaling measurements (rows of [label, [[n, T ns], …]]) with their affine fits,
 * and the verdict "linear within 20 %": every measured T within 20 % of a + b·n.
 */
export function scalingTable(title, series) {
  const fits = series.map(([label, xs]) => ({ label, xs, ...affineFit(xs) }));
  const sizes = fits[0].xs.map(([n]) => n);
  const header = ['n', ...fits.map((f) => `${f.label}: T (µs)`), ...fits.map((f) => `${f.label}: T / n (ns)`)];
  table(title, header, sizes.map((n, i) => [n, ...fits.map((f) => fmt(f.xs[i][1] / 1000)), ...fits.map((f) => fmt(f.xs[i][1] / n))]));
  for (const f of fits) {
    console.log(`  ${f.label}: a = ${fmt(f.a / 1000)} µs fixed + b = ${fmt(f.b)} ns per unit; largest deviation from the fit ${fmt(100 * f.worst, 2)} %`);
  }
  const ok = fits.every((f) => f.worst <= 0.2);
  console.log(`  linear within 20 % (T = a + b·n, n = ${sizes[0]}…${sizes[sizes.length - 1]}): ${verdict(ok)}`);
  return fits.map(({ label, a, b, worst }) => ({ label, a, b, worst }));
}
