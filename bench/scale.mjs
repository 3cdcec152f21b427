/**
 * (f) Local edits (issue 15): one edit of a Xu–Wang cubic spline (64 samples per segment),
 * a segment parameter or a control point, which touches at most four segments — the viewer's
 * update (Sampler.update: samples, κ, τ, comb, joints, basis plot) after the edit, against the
 * same update when every segment is resampled (the cost before local updates: a global
 * change), at growing control-point counts. A local edit should cost what it touches: about
 * the same time at 8 and at 16 000 points (the build and the comparison of the segments, O(n)
 * but cheap, remain).
 */
import { fmt, table, time, verdict } from './common.mjs';

const PER = 64;

function spline(mod, memory, points) {
  const s = new mod.Sampler();
  s.setFamily('xu_wang_cubic', 3);
  const segments = s.setTopology(points, false);
  const pts = new Float64Array(memory.buffer, s.controlPtr(), 3 * points);
  for (let i = 0; i < points; i++) pts.set([i * 0.5, Math.sin(i * 0.7) * 3, Math.cos(i * 0.3) * 2], 3 * i);
  new Float64Array(memory.buffer, s.segmentParamsPtr(), segments).fill(1);
  return { s, segments };
}

export function runScale({ mod, memory }) {
  const rows = [];
  let worst = 0;
  for (const points of [8, 1000, 4000, 16_000]) {
    const { s, segments } = spline(mod, memory, points);
    const per = PER * segments <= 400_000 ? PER : Math.floor(400_000 / segments);
    s.update(per, 64, 0, 0.5);
    const mid = Math.floor(segments / 2);
    let flip = 1;
    // One segment parameter: λ of the middle segment, alternated so that each call is an edit.
    const tParam = time(() => {
      flip = -flip;
      s.setParam(1, mid, 0, 1 + 0.25 * flip);
      s.update(per, 64, 0, 0.5);
    });
    const touchedParam = s.changedEnd() - s.changedFirst();
    // One control point in the middle, moved up and down.
    const i = Math.floor(points / 2);
    const y = Math.sin(i * 0.7) * 3;
    const tPoint = time(() => {
      flip = -flip;
      s.setPoint(i, i * 0.5, y + 0.1 * flip, Math.cos(i * 0.3) * 2);
      s.update(per, 64, 0, 0.5);
    });
    const touchedPoint = s.changedEnd() - s.changedFirst();
    // Every segment resampled (the comb scale alternated: a global change).
    const tAll = time(() => {
      flip = -flip;
      s.update(per, 64, 0, 0.5 + 0.01 * flip);
    }, { minMs: 300 });
    s.free();
    const ratio = tAll / Math.max(tParam, tPoint);
    if (points >= 1000) worst = Math.max(worst, Math.max(tParam, tPoint));
    rows.push([points, segments, per === PER ? per : `${per} (cap 400 000 samples)`, fmt(tParam / 1e3), touchedParam, fmt(tPoint / 1e3), touchedPoint, fmt(tAll / 1e3), fmt(ratio)]);
  }
  table(`(f) R³ local edits, Xu–Wang cubic, ${PER} samples per segment (wasm update after one edit; µs)`, ['control points', 'segments', 'samples/segment', 'segment λ', 'resampled', 'point move', 'resampled', 'every segment', 'every / local'], rows);
  console.log(`  one local edit ≤ 2 ms at every size (wasm update; the GPU upload is ranged): ${verdict(worst <= 2e6)}`);
  return { rows };
}
