/** Shared helpers of the benchmark: timing, formatting, the wasm module in Node. */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));

export async function loadWasm() {
  const mod = await import('../web/pkg/shape_splines.js');
  const out = mod.initSync({ module: readFileSync(`${ROOT}web/pkg/shape_splines_bg.wasm`) });
  return { mod, memory: out.memory };
}

/**
 * Median time of one call of `fn` in nanoseconds: warm up, then repeat batches until
 * `minMs` has passed (at least 5 batches), and take the median batch.
 */
export function time(fn, { minMs = 400, batch = 1 } = {}) {
  for (let i = 0; i < 3; i++) fn();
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
