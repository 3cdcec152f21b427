/**
 * `updateR3` (web/src/figure/r3actions.ts): the pure step of the R³ figure, with the core's
 * check on a spare sampler (figure/r3check.ts). Properties: a refused action returns the very
 * same state object and a message; an accepted one changes only what it names and shares the
 * rest (the same objects); the input state is never written; the undo history's diff of a
 * step round-trips.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines } from '../../web/src/core/api';
import { History } from '../../web/src/figure/history';
import { updateR3, type R3Action } from '../../web/src/figure/r3actions';
import { r3Check } from '../../web/src/figure/r3check';
import { PRESETS } from '../../web/src/presets';
import { defaultPoints, defaultStateFor, fitSet, type ViewState } from '../../web/src/state/schema';
import { rng } from './rng';
import { loadCore } from './wasm';

let ss: ShapeSplines;
let core: ReturnType<typeof r3Check>;
beforeAll(async () => {
  ss = await loadCore();
  core = r3Check(ss.registry);
});

const stateOf = (id: string): ViewState => defaultStateFor(ss.registry, ss.registry.family(id)!);

/** The paths of the leaves that differ between `a` and `b`. */
function changedPaths(a: unknown, b: unknown, path = '', out: string[] = []): string[] {
  if (Object.is(a, b)) return out;
  if (typeof a === 'object' && a !== null && typeof b === 'object' && b !== null && Array.isArray(a) === Array.isArray(b)) {
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    for (const k of keys) changedPaths((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], path ? `${path}.${k}` : k, out);
    return out;
  }
  out.push(path);
  return out;
}

describe('updateR3', () => {
  it('refuses a typed value beyond the hard range: the same state object, a message, nothing written', () => {
    const s = stateOf('lambda_mu');
    const copy = structuredClone(s);
    const spec = ss.registry.scoped(ss.registry.family('lambda_mu')!, 3, 'global')[0]!;
    const out = updateR3(s, { kind: 'param', scope: 'global', index: 0, value: spec.hardMax + 5 }, core);
    expect(out.ok).toBe(false);
    expect(out.state).toBe(s);
    expect(out.ok ? '' : out.message).toMatch(/\S/);
    expect(s).toEqual(copy);
  });

  it('refuses a non-finite coordinate, and a coordinate beyond the core bound', () => {
    const s = stateOf('lambda_mu');
    for (const bad of [Number.NaN, 1e13]) {
      const out = updateR3(s, { kind: 'movePoint', index: 1, to: [bad, 0, 0] }, core);
      expect(out.ok).toBe(false);
      expect(out.state).toBe(s);
    }
  });

  it('a slider of one set changes that value only; the other sets and the points are the same objects', () => {
    const s0 = updateR3(stateOf('lambda_mu'), { kind: 'addSet' }, core).state;
    const s = updateR3(s0, { kind: 'activeSet', index: 0 }, core).state;
    const out = updateR3(s, { kind: 'param', scope: 'global', index: 1, value: 0.25 }, core);
    expect(out.ok).toBe(true);
    if (!out.ok) return;
    expect(changedPaths(s, out.state)).toEqual(['sets.0.global.1']);
    expect(out.state.sets[1]).toBe(s.sets[1]);
    expect(out.state.points).toBe(s.points);
    expect(out.state.display).toBe(s.display);
    expect(out.change.sets).toEqual([0]);
    expect(out.change.points).toEqual([]);
    expect(out.change.layout).toBe(false);
  });

  it('a drag moves one point: the other points and every set are shared', () => {
    const s = stateOf('gamma');
    const out = updateR3(s, { kind: 'movePoint', index: 2, to: [0.5, 1.25, -0.75] }, core);
    expect(out.ok).toBe(true);
    if (!out.ok) return;
    expect(changedPaths(s, out.state).sort()).toEqual(['points.2.0', 'points.2.1', 'points.2.2']);
    expect(out.state.points[2]).toEqual([0.5, 1.25, -0.75]);
    out.state.points.forEach((p, i) => i !== 2 && expect(p).toBe(s.points[i]));
    expect(out.state.sets).toBe(s.sets);
    expect(out.change.points).toEqual([2]);
  });

  it('per-segment values: only the selected segment, or all at once', () => {
    const f = ss.registry.family('gamma')!;
    const k = ss.registry.scoped(f, 3, 'segment').length;
    expect(k).toBeGreaterThan(0);
    const base = updateR3(updateR3(stateOf('gamma'), { kind: 'allAtOnce', all: false }, core).state, { kind: 'select', what: 'segment', index: 1 }, core).state;
    const one = updateR3(base, { kind: 'param', scope: 'segment', index: 0, value: 1.5 }, core);
    expect(one.ok && changedPaths(base, one.state)).toEqual(['sets.0.segment.1.0']);
    if (one.ok) expect(one.state.sets[0]!.segment[0]).toBe(base.sets[0]!.segment[0]);
    const every = updateR3({ ...base, allAtOnce: true }, { kind: 'param', scope: 'segment', index: 0, value: 1.5 }, core);
    expect(every.ok && every.state.sets[0]!.segment.every((l) => l[0] === 1.5)).toBe(true);
  });

  it('refuses to close a single curve and to delete with no selection; inserts keep the polygon valid', () => {
    const single = stateOf('lambda_mu');
    expect(updateR3(single, { kind: 'closed', closed: true }, core)).toMatchObject({ ok: false, state: single });
    const spline = stateOf('gamma');
    expect(updateR3(spline, { kind: 'editPoints', edit: 'delete' }, core)).toMatchObject({ ok: false, state: spline });
    const f = ss.registry.family('gamma')!;
    const ins = updateR3({ ...spline, point: 1 }, { kind: 'editPoints', edit: 'insert' }, core);
    expect(ins.ok).toBe(true);
    if (!ins.ok) return;
    expect(ins.state.points.length).toBeGreaterThan(spline.points.length);
    expect(ss.registry.validPointCount(f, ins.state.degree, ins.state.points.length, ins.state.closed)).toBe(true);
    const segments = ss.registry.segmentCount(f, ins.state.degree, ins.state.points.length, ins.state.closed);
    expect(ins.state.sets[0]!.segment.length).toBe(segments);
    expect(ins.change.layout).toBe(true);
  });

  it('refuses a sample count the core cannot take for this many segments (the state keeps the old count)', () => {
    const f = ss.registry.family('gamma')!;
    const base = stateOf('gamma');
    const points = defaultPoints(200, true);
    const s: ViewState = { ...base, points, sets: [fitSet(ss.registry, f, base.degree, base.sets[0]!, points.length, false)] };
    const out = updateR3(s, { kind: 'samples', samples: 4000 }, core);
    expect(out.ok).toBe(false);
    expect(out.state).toBe(s);
    expect(updateR3(s, { kind: 'samples', samples: 64 }, core).ok).toBe(true);
  });

  it('never writes its input, and the history diff of every accepted step undoes and redoes exactly', () => {
    const rand = rng(14);
    const pick = <T>(xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)]!;
    let s = stateOf('gamma');
    const h = new History<ViewState>();
    h.reset(s);
    let accepted = 0;
    for (let n = 0; n < 300; n++) {
      const specs = ss.registry.params(ss.registry.familyOrDefault(s.family), s.degree);
      const spec = specs.length ? pick(specs) : undefined;
      const actions: R3Action[] = [
        { kind: 'movePoint', index: Math.floor(rand() * s.points.length), to: [rand() * 6 - 3, rand() * 4 - 2, rand() - 0.5] },
        { kind: 'selectPoint', index: Math.floor(rand() * s.points.length) },
        ...(spec ? [{ kind: 'param' as const, scope: spec.scope, index: specs.filter((p) => p.scope === spec.scope).indexOf(spec), value: spec.hardMin + rand() * (spec.hardMax - spec.hardMin) * 1.2 }] : []),
        { kind: 'editPoints', edit: pick(['add', 'insert', 'delete'] as const) },
        { kind: 'addSet' },
        { kind: 'removeSet' },
        { kind: 'activeSet', index: Math.floor(rand() * s.sets.length) },
        { kind: 'allAtOnce', all: rand() < 0.5 },
        { kind: 'select', what: 'segment', index: Math.floor(rand() * s.sets[0]!.segment.length) },
        { kind: 'closed', closed: rand() < 0.5 },
        { kind: 'samples', samples: 8 + Math.floor(rand() * 500) },
        { kind: 'display', change: { comb: rand() < 0.5, combScale: rand() * 3 } },
        { kind: 'degree', degree: pick([2, 3, 4, 5]) },
        { kind: 'family', id: pick(['gamma', 'beta', 'lambda_mu', 'gen_bernstein', 'xu_wang_cubic']) },
        { kind: 'preset', preset: pick(PRESETS).state },
        { kind: 'resetPoints' },
      ];
      const action = pick(actions);
      const before = s;
      const frozen = structuredClone(s);
      const out = updateR3(s, action, core);
      expect(s, action.kind).toEqual(frozen);
      if (!out.ok) {
        expect(out.state).toBe(before);
        continue;
      }
      accepted++;
      const after = out.state;
      if (h.commit(after)) {
        const back = h.undo(after)!;
        expect(back, `undo ${action.kind}`).toEqual(frozen);
        h.settle(back);
        const again = h.redo(back)!;
        expect(again, `redo ${action.kind}`).toEqual(after);
        h.settle(again);
      }
      s = after;
    }
    expect(accepted).toBeGreaterThan(100);
  });
});
