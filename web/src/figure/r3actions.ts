/**
 * What a user can do to an R³ figure, as data (`R3Action`), and `updateR3`: the pure step from a
 * state and an action to the next state. The step validates through the core before it
 * commits — the candidate state is checked by `core.check` (a spare wasm sampler, see
 * `r3check.ts`) and only a state the core accepts is returned — so nothing is ever written and
 * then undone. States are immutable and share structure: what an action does not touch (the
 * other sets, the other points, the display…) stays the same object, and the `R3Change` says
 * what the action did touch, so that the figure redraws only that (`r3render.ts`).
 */
import type { Vec3 } from '../core/api';
import type { FamilySpec, Registry, Scope } from '../families';
import type { PresetState } from '../presets';
import { familyName, t } from '../i18n';
import { MAX_SETS, SET_NAMES, defaultPoints, defaultSet, defaultStateFor, fitSet, quantize, quantize3, withPreset, type CameraState, type DisplayState, type ParamSet, type ViewState } from '../state/schema';

/** A user action on an R³ figure. */
export type R3Action =
  /** A control point dragged, nudged by a key or typed (coordinates snapped to 1e-3 by the caller). */
  | { kind: 'movePoint'; index: number; to: Vec3 }
  /** A control point picked (-1: none). */
  | { kind: 'selectPoint'; index: number }
  /** A slider or a typed value of the active set (segment and joint: the selected one, or all at once). */
  | { kind: 'param'; scope: Scope; index: number; value: number }
  /** The segment or joint whose sliders the panel shows. */
  | { kind: 'select'; what: 'segment' | 'joint'; index: number }
  /** A joint badge picked for editing (its sliders alone, not all at once). */
  | { kind: 'pickJoint'; index: number }
  | { kind: 'allAtOnce'; all: boolean }
  | { kind: 'activeSet'; index: number }
  | { kind: 'addSet' }
  | { kind: 'removeSet' }
  /** Add (after the last), insert (after the selected) or delete (the selected) spline points. */
  | { kind: 'editPoints'; edit: 'add' | 'insert' | 'delete' }
  | { kind: 'family'; id: string }
  | { kind: 'degree'; degree: number }
  | { kind: 'closed'; closed: boolean }
  | { kind: 'samples'; samples: number }
  | { kind: 'display'; change: Partial<DisplayState> }
  | { kind: 'preset'; preset: PresetState }
  | { kind: 'resetPoints' }
  | { kind: 'camera'; camera: CameraState };

/**
 * What an accepted action changed, for the renderer. `layout`: the family, degree, point count,
 * closure or the number of sets changed — every sampler is set up again; otherwise `points`
 * lists the moved control points and `sets` the parameter sets whose values changed.
 */
export interface R3Change {
  layout: boolean;
  points: readonly number[];
  sets: readonly number[];
  /** The sample count or a display option (comb, net, plot axis). */
  display: boolean;
  /** The active set, the selected segment, joint or point, or all-at-once. */
  selection: boolean;
  camera: boolean;
}

/** The core's verdict on a candidate state: undefined when it accepts it, else why not. */
export interface R3Core {
  readonly registry: Registry;
  /**
   * Checks the inputs of parameter sets `sets` of `s` (points, topology, values); with
   * `sampling`, the sample count too.
   */
  check(s: ViewState, sets: readonly number[], sampling: boolean): string | undefined;
}

/** An action's outcome: the next state and what changed, or (refused) the same state and why. */
export type R3Outcome =
  | { ok: true; state: ViewState; change: R3Change; info?: string }
  | { ok: false; state: ViewState; message: string };

const NO_CHANGE: R3Change = { layout: false, points: [], sets: [], display: false, selection: false, camera: false };
const LAYOUT: R3Change = { ...NO_CHANGE, layout: true, selection: true, display: true };

const all = (s: ViewState): number[] => s.sets.map((_, i) => i);
const family = (core: R3Core, s: ViewState): FamilySpec => core.registry.familyOrDefault(s.family);

/** Resamples a polygon to `count` points, uniformly along its vertex index (keeps its shape). */
export function resamplePolygon(points: readonly Vec3[], count: number): Vec3[] {
  if (points.length === count) return points.map((p) => [...p] as Vec3);
  if (points.length < 2) return defaultPoints(count);
  return Array.from({ length: count }, (_, j) => {
    const u = (j / (count - 1)) * (points.length - 1);
    const k = Math.min(points.length - 2, Math.floor(u));
    const f = u - k;
    const a = points[k]!;
    const b = points[k + 1]!;
    return quantize3([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])]);
  });
}

/**
 * The state after `action`, or `state` itself (the same object) with a message when the action
 * is refused. Pure: `state` is never written; what the action leaves alone is shared.
 */
export function updateR3(state: ViewState, action: R3Action, core: R3Core): R3Outcome {
  const refuse = (message: string): R3Outcome => ({ ok: false, state, message });
  /** Commits `next` if the core accepts sets `sets` of it. */
  const commit = (next: ViewState, change: Partial<R3Change>, sets: readonly number[], sampling = false, info?: string): R3Outcome => {
    const why = core.check(next, sets, sampling);
    if (why !== undefined) return refuse(why);
    return { ok: true, state: next, change: { ...NO_CHANGE, ...change }, ...(info !== undefined ? { info } : {}) };
  };
  /** A change the core need not see (selection, display, camera). */
  const accept = (next: ViewState, change: Partial<R3Change>, info?: string): R3Outcome => ({
    ok: true,
    state: next,
    change: { ...NO_CHANGE, ...change },
    ...(info !== undefined ? { info } : {}),
  });
  const f = family(core, state);
  const reg = core.registry;

  switch (action.kind) {
    case 'movePoint': {
      const i = action.index;
      if (!Number.isInteger(i) || i < 0 || i >= state.points.length) return refuse(t('figure.selectFirst'));
      const points = state.points.slice();
      points[i] = quantize3(action.to);
      return commit({ ...state, points }, { points: [i] }, all(state));
    }
    case 'selectPoint': {
      const point = action.index >= 0 && action.index < state.points.length ? action.index : -1;
      return accept(point === state.point ? state : { ...state, point }, { selection: true });
    }
    case 'param': {
      const value = quantize(action.value);
      const set = state.sets[state.active]!;
      let next: ParamSet;
      if (action.scope === 'global') {
        const global = set.global.slice();
        global[action.index] = value;
        next = { ...set, global };
      } else {
        const key = action.scope;
        const sel = key === 'segment' ? state.segmentSel : state.jointSel;
        const lists = set[key].map((l, k) => {
          if (!(state.allAtOnce || k === sel)) return l;
          const copy = l.slice();
          copy[action.index] = value;
          return copy;
        });
        next = { ...set, [key]: lists };
      }
      const sets = state.sets.slice();
      sets[state.active] = next;
      return commit({ ...state, sets }, { sets: [state.active] }, [state.active]);
    }
    case 'select':
      return accept({ ...state, [action.what === 'segment' ? 'segmentSel' : 'jointSel']: action.index }, { selection: true });
    case 'pickJoint': {
      // A badge picks its joint only when the family has per-joint parameters.
      if (reg.scoped(f, state.degree, 'joint').length === 0 || action.index >= state.sets[state.active]!.joint.length) return accept(state, {});
      return accept({ ...state, jointSel: action.index, allAtOnce: false }, { selection: true });
    }
    case 'allAtOnce':
      return accept({ ...state, allAtOnce: action.all }, { selection: true });
    case 'activeSet':
      return accept({ ...state, active: Math.min(state.sets.length - 1, Math.max(0, action.index)) }, { selection: true });
    case 'addSet': {
      if (state.sets.length >= MAX_SETS) return accept(state, {});
      const sets = [...state.sets, structuredClone(state.sets[state.active]!)];
      const active = sets.length - 1;
      return accept({ ...state, sets, active }, LAYOUT, t('figure.addedSet', { name: SET_NAMES[active]! }));
    }
    case 'removeSet': {
      if (state.sets.length <= 1) return accept(state, {});
      const sets = state.sets.filter((_, i) => i !== state.active);
      return accept({ ...state, sets, active: Math.max(0, state.active - 1) }, LAYOUT);
    }
    case 'editPoints':
      return editPoints(state, action.edit, core, refuse, commit);
    case 'family': {
      const nf = reg.familyOrDefault(action.id);
      let next = defaultStateFor(reg, nf);
      // Keep the polygon where the new family can use it.
      if (nf.topology.kind === 'spline' && reg.validPointCount(nf, next.degree, state.points.length, false)) {
        next = { ...next, points: state.points, sets: [defaultSet(reg, nf, next.degree, state.points.length, false)] };
      } else if (nf.topology.kind === 'single' && f.topology.kind === 'single') {
        next = { ...next, points: resamplePolygon(state.points, next.points.length) };
      }
      return commit({ ...next, camera: state.camera, display: state.display, samples: state.samples }, LAYOUT, [0], true);
    }
    case 'degree': {
      const n = action.degree;
      const count = reg.pointCount(f, n);
      const specs = reg.scoped(f, n, 'global');
      const points = f.topology.kind === 'single' ? resamplePolygon(state.points, count) : state.points;
      // Keep λ1..λk that still lie in the new degree's hard ranges.
      const sets = state.sets.map((set) => ({
        ...defaultSet(reg, f, n, points.length, state.closed),
        global: specs.map((s, i) => {
          const v = set.global[i];
          return v !== undefined && v >= s.hardMin && v <= s.hardMax ? v : s.default;
        }),
      }));
      return commit({ ...state, degree: n, points, sets }, LAYOUT, all(state), true);
    }
    case 'closed': {
      if (!reg.validPointCount(f, state.degree, state.points.length, action.closed)) {
        return refuse(t(action.closed ? 'figure.cannotClose' : 'figure.cannotOpen', { name: familyName(f), n: state.points.length }));
      }
      return commit(refit({ ...state, closed: action.closed }, core), LAYOUT, all(state), true);
    }
    case 'samples':
      return commit({ ...state, samples: Math.round(action.samples) }, { display: true }, all(state), true);
    case 'display': {
      const change = { ...action.change };
      if (change.combScale !== undefined) change.combScale = quantize(change.combScale);
      return accept({ ...state, display: { ...state.display, ...change } }, { display: true });
    }
    case 'preset': {
      const next = withPreset(reg, state, action.preset);
      return commit(next, LAYOUT, all(next), true);
    }
    case 'resetPoints': {
      const points = defaultPoints(state.points.length, f.topology.kind === 'spline');
      return commit({ ...state, points }, { points: points.map((_, i) => i) }, all(state));
    }
    case 'camera':
      return accept({ ...state, camera: { position: quantize3(action.camera.position), target: quantize3(action.camera.target) } }, { camera: true });
  }
}

/** After a topology change: every set's per-segment / per-joint lists resized, the selections clamped. */
function refit(s: ViewState, core: R3Core): ViewState {
  const f = family(core, s);
  const sets = s.sets.map((set) => fitSet(core.registry, f, s.degree, set, s.points.length, s.closed));
  const segs = sets[0]!.segment.length || 1;
  return {
    ...s,
    sets,
    segmentSel: Math.min(s.segmentSel, segs - 1),
    jointSel: Math.min(s.jointSel, Math.max(0, sets[0]!.joint.length - 1)),
  };
}

/** Add, insert or delete control points of a spline polygon (by the family's step). */
function editPoints(
  state: ViewState,
  edit: 'add' | 'insert' | 'delete',
  core: R3Core,
  refuse: (m: string) => R3Outcome,
  commit: (next: ViewState, change: Partial<R3Change>, sets: readonly number[], sampling: boolean) => R3Outcome,
): R3Outcome {
  const f = family(core, state);
  if (f.topology.kind !== 'spline') return refuse(t('figure.exactPoints', { name: familyName(f), n: state.degree + 1 }));
  const step = f.topology.step;
  const pts = state.points.slice();
  const at = state.point >= 0 && state.point < pts.length ? state.point : pts.length - 1;
  if (edit === 'delete') {
    if (state.point < 0) return refuse(t('figure.selectFirst'));
    pts.splice(Math.min(at, pts.length - step), step);
  } else {
    const i = edit === 'add' ? pts.length - 1 : at;
    const a = pts[i]!;
    const b = pts[i + 1];
    const fresh: Vec3[] = [];
    for (let k = 1; k <= step; k++) {
      if (b) {
        const f2 = k / (step + 1);
        fresh.push(quantize3([a[0] + f2 * (b[0] - a[0]), a[1] + f2 * (b[1] - a[1]), a[2] + f2 * (b[2] - a[2])]));
      } else {
        const prev = pts[i - 1] ?? [a[0] - 1, a[1], a[2]];
        fresh.push(quantize3([a[0] + k * (a[0] - prev[0]), a[1] + k * (a[1] - prev[1]), a[2] + k * (a[2] - prev[2])]));
      }
    }
    pts.splice(i + 1, 0, ...fresh);
  }
  if (!core.registry.validPointCount(f, state.degree, pts.length, state.closed)) {
    return refuse(t(state.closed ? 'figure.cannotUseClosed' : 'figure.cannotUse', { name: familyName(f), n: pts.length }));
  }
  // Keep a selection so that repeated Delete / Insert keep working.
  const point = edit === 'delete' ? Math.min(at, pts.length - 1) : Math.min(pts.length - 1, at + (edit === 'insert' ? 1 : 0));
  const next = refit({ ...state, points: pts, point }, core);
  return commit(next, LAYOUT, all(next), true);
}
