/**
 * `updateS3` (web/src/figure/s3actions.ts): the pure step of the S³ figure, with the core's
 * check on a spare sampler (figure/s3check.ts). Properties: a refused action returns the very
 * same state object and a message; an accepted one changes only what it names and shares the
 * rest; antipodal points (a curve undefined, valid input) are accepted; the input is never
 * written; the undo history's diff of a step round-trips.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { S3Api } from '../../web/src/core/s3api';
import { History } from '../../web/src/figure/history';
import { updateS3, type S3Action, type S3Core } from '../../web/src/figure/s3actions';
import { s3Check } from '../../web/src/figure/s3check';
import { buildS3Presets, defaultS3State, type S3Preset } from '../../web/src/presets_s3';
import { fallbackPoints, normalizeQuat, type Quat4, type S3State } from '../../web/src/state/s3';
import { rng } from './rng';
import { loadS3Core } from './wasm';

let api: S3Api;
let core: S3Core;
let presets: readonly S3Preset[];
beforeAll(async () => {
  api = await loadS3Core();
  presets = buildS3Presets(api.examples);
  const check = s3Check();
  core = {
    listSpecs: (kind, count) => api.params(kind, count),
    resample: (points, count) => (points.length === count ? points.map((q) => [...q] as Quat4) : fallbackPoints(count)),
    slerp: (a, b, f) => normalizeQuat(api.slerpPoints(a, b, [f]))!,
    check: check.check,
  };
});

const start = (): S3State => defaultS3State(presets);

/** The paths of the leaves that differ between `a` and `b`. */
function changedPaths(a: unknown, b: unknown, path = '', out: string[] = []): string[] {
  if (Object.is(a, b)) return out;
  if (typeof a === 'object' && a !== null && typeof b === 'object' && b !== null) {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) changedPaths((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], path ? `${path}.${k}` : k, out);
    return out;
  }
  out.push(path);
  return out;
}

describe('updateS3', () => {
  it('refuses λ beyond its hard range, a zero quaternion and a zero pole: the same state object and a message', () => {
    const s = start();
    const copy = structuredClone(s);
    const spec = api.params(s.kind, s.kind === 'spline' ? 2 : s.points.length)[0]!;
    for (const action of [
      { kind: 'param', index: 0, value: spec.hardMax + 10 },
      { kind: 'movePoint', index: 0, to: [0, 0, 0, 0] },
      { kind: 'pole', pole: [0, 0, 0, 0] },
      { kind: 'label', text: '<b>x</b>' },
    ] as S3Action[]) {
      const out = updateS3(s, action, core);
      expect(out.ok, action.kind).toBe(false);
      expect(out.state).toBe(s);
      expect(out.ok ? '' : out.message).toMatch(/\S/);
    }
    expect(s).toEqual(copy);
  });

  it('a rotation changes one angle only; points and sets are shared', () => {
    const s = start();
    const out = updateS3(s, { kind: 'rotation', plane: 2, degrees: 33.3 }, core);
    expect(out.ok).toBe(true);
    if (!out.ok) return;
    expect(changedPaths(s, out.state)).toEqual(['rotation.2']);
    expect(out.state.points).toBe(s.points);
    expect(out.state.sets).toBe(s.sets);
    expect(out.change.view).toBe(true);
  });

  it('a moved point is normalised; the other points and the sets are the same objects', () => {
    const s = start();
    const out = updateS3(s, { kind: 'movePoint', index: 1, to: [2, 0, 0, 2] }, core);
    expect(out.ok).toBe(true);
    if (!out.ok) return;
    expect(Math.hypot(...out.state.points[1]!)).toBeCloseTo(1, 5);
    out.state.points.forEach((q, i) => i !== 1 && expect(q).toBe(s.points[i]));
    expect(out.state.sets).toBe(s.sets);
    expect(out.change.points).toEqual([1]);
  });

  it('accepts antipodal neighbours (valid points, the curve undefined)', () => {
    const s = start();
    const p0 = s.points[0]!;
    const out = updateS3(s, { kind: 'movePoint', index: 1, to: p0.map((x) => -x) }, core);
    expect(out.ok).toBe(true);
  });

  it('spline points: insert and delete keep one parameter list per segment', () => {
    const s = updateS3(start(), { kind: 'curveKind', curve: 'spline' }, core).state;
    expect(s.kind).toBe('spline');
    const ins = updateS3(s, { kind: 'editPoints', edit: 'insert', at: 0 }, core);
    expect(ins.ok).toBe(true);
    if (!ins.ok) return;
    expect(ins.state.points.length).toBe(s.points.length + 1);
    for (const set of ins.state.sets) expect(set.params.length).toBe(ins.state.points.length - 1);
    const bezier = updateS3(start(), { kind: 'curveKind', curve: 'bezier' }, core).state;
    expect(bezier.kind).toBe('bezier');
    expect(updateS3(bezier, { kind: 'editPoints', edit: 'add', at: 0 }, core)).toMatchObject({ ok: false, state: bezier });
  });

  it('never writes its input, and the history diff of every accepted step undoes and redoes exactly', () => {
    const rand = rng(3);
    const pick = <T>(xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
    let s = start();
    const h = new History<S3State>();
    h.reset(s);
    let accepted = 0;
    for (let n = 0; n < 150; n++) {
      const q = (): number[] => [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5];
      const actions: S3Action[] = [
        { kind: 'movePoint', index: Math.floor(rand() * s.points.length), to: q() },
        { kind: 'selectPoint', index: Math.floor(rand() * s.points.length) },
        { kind: 'param', index: Math.floor(rand() * 2), value: rand() * 6 - 3 },
        { kind: 'tangentScale', value: rand() * 5 },
        { kind: 'segment', index: Math.floor(rand() * Math.max(1, s.points.length - 1)) },
        { kind: 'allAtOnce', all: rand() < 0.5 },
        { kind: 'addSet' },
        { kind: 'removeSet' },
        { kind: 'activeSet', index: Math.floor(rand() * s.sets.length) },
        { kind: 'label', text: pick(['B', 'λ = 1', 'x<y']) },
        { kind: 'editPoints', edit: pick(['add', 'insert', 'delete'] as const), at: Math.floor(rand() * s.points.length) },
        { kind: 'curveKind', curve: pick(['bezier', 'spline', 'cumulative'] as const) },
        { kind: 'degree', degree: pick([2, 3, 4]) },
        { kind: 'projection', projection: pick(['stereo-neg', 'stereo-pos', 'w0', 'stereo-pole'] as const) },
        { kind: 'rotation', plane: Math.floor(rand() * 6), degrees: rand() * 360 - 180 },
        { kind: 'resetRotation' },
        { kind: 'pole', pole: q() },
        { kind: 'display', change: { grid: rand() < 0.5, net: rand() < 0.5 } },
        { kind: 'samples', samples: 16 + Math.floor(rand() * 300) },
        { kind: 'preset', preset: pick(presets) },
      ];
      const action = pick(actions);
      const before = s;
      const frozen = structuredClone(s);
      const out = updateS3(s, action, core);
      expect(s, action.kind).toEqual(frozen);
      if (!out.ok) {
        expect(out.state).toBe(before);
        continue;
      }
      accepted++;
      const after = out.state;
      if (h.commit(after)) {
        const back = h.undo(after)!;
        // The views' cameras are not part of a step (a preset may bring its own).
        expect({ ...back, camera: frozen.camera }, `undo ${action.kind}`).toEqual(frozen);
        h.settle(back);
        expect(h.redo(back), `redo ${action.kind}`).toEqual({ ...after, camera: back.camera });
        h.settle(after);
      }
      s = after;
    }
    expect(accepted).toBeGreaterThan(60);
  });
});
