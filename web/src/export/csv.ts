/** CSV of the sampled points of every parameter set: set, segment, t, x, y, z, κ, τ, arc length. */
import type { CurveSampler } from '../core/sampler';
import { SET_NAMES, type ViewState } from '../state/schema';

export function sampledCsv(s: ViewState, samplers: readonly CurveSampler[]): string {
  const rows = ['set,segment,t,x,y,z,curvature,torsion,arclength'];
  s.sets.forEach((_, k) => {
    const sm = samplers[k];
    if (!sm) return;
    const p = sm.points;
    const kappa = sm.curvature;
    const tau = sm.torsion;
    const arc = sm.arclen;
    const per = s.samples;
    const count = p.length / 3;
    for (let i = 0; i < count; i++) {
      const seg = Math.floor(i / per);
      const t = (i % per) / (per - 1);
      // f64 points at full precision (shortest round-trip text); f32 analysis values as stored.
      rows.push([SET_NAMES[k], seg, t, p[3 * i], p[3 * i + 1], p[3 * i + 2], kappa[i], tau[i], arc[i]].join(','));
    }
  });
  return `${rows.join('\n')}\n`;
}

/** Parses the CSV written by `sampledCsv` back into per-set point arrays (for tests and tools). */
export function parseSampledCsv(text: string): Map<string, number[]> {
  const out = new Map<string, number[]>();
  for (const line of text.trim().split('\n').slice(1)) {
    const f = line.split(',');
    const key = f[0]!;
    const arr = out.get(key) ?? [];
    arr.push(Number(f[3]), Number(f[4]), Number(f[5]));
    out.set(key, arr);
  }
  return out;
}
