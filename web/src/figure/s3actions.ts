/**
 * What a user can do to the curves of an S³ figure, as data (`S3Action`), and `updateS3`: the
 * pure step from a state and an action to the next state, validated by the core before it is
 * committed (`core.check`: a spare wasm sampler, `s3check.ts`), so nothing is written and then
 * undone. A refused action returns the same state object and a message. States share
 * structure: what an action does not touch stays the same object, and the `S3Change` names
 * what it touched, for the renderer (`s3render.ts`). The player (t, play, the keyframe being
 * edited) stays with the figure: it lives on the sampled curve.
 */
import type { ProjectionId, S3Kind, S3ParamSpec } from '../core/s3api';
import { t } from '../i18n';
import { errorMessage } from '../i18n/errors';
import type { S3Preset } from '../presets_s3';
import { withS3Preset } from '../presets_s3';
import { quantize, type CameraState } from '../state/schema';
import { POINT_COUNTS, S3_MAX_SETS, S3_SET_NAMES, fitS3Set, isValidLabel, normalizeQuat, normalizedPole, zeroSet, type Quat4, type S3Display, type S3State } from '../state/s3';

/** A user action on an S³ figure's curves, view or selection. */
export type S3Action =
  /** A point dragged, nudged, typed or turned by the gizmo (normalised here; a zero quaternion is refused). */
  | { kind: 'movePoint'; index: number; to: readonly number[] }
  | { kind: 'selectPoint'; index: number }
  /** Parameter k of the active set's current list (spline: the selected segment's, or all). */
  | { kind: 'param'; index: number; value: number }
  | { kind: 'tangentScale'; value: number }
  | { kind: 'segment'; index: number }
  | { kind: 'allAtOnce'; all: boolean }
  | { kind: 'activeSet'; index: number }
  | { kind: 'label'; text: string }
  | { kind: 'addSet' }
  | { kind: 'removeSet' }
  /** Spline points: add after the last, insert after `at`, delete `at`. */
  | { kind: 'editPoints'; edit: 'add' | 'insert' | 'delete'; at: number }
  | { kind: 'curveKind'; curve: S3Kind }
  | { kind: 'degree'; degree: number }
  | { kind: 'preset'; preset: S3Preset }
  | { kind: 'projection'; projection: ProjectionId }
  | { kind: 'rotation'; plane: number; degrees: number }
  | { kind: 'resetRotation' }
  /** The pole of `stereo-pole` (normalised here; undefined or zero is refused). */
  | { kind: 'pole'; pole: readonly number[] | undefined }
  | { kind: 'display'; change: Partial<S3Display> }
  | { kind: 'samples'; samples: number }
  | { kind: 'camera'; camera: CameraState }
  | { kind: 'bodyCamera'; camera: CameraState };

/**
 * What an accepted action changed. `layout`: the kind, the point count or the number of sets
 * (every sampler set up again); else `points` (moved), `sets` (changed parameter values),
 * `view` (projection, rotation, pole, tangent scale: every sampler), `display`, `selection`,
 * `camera`.
 */
export interface S3Change {
  layout: boolean;
  points: readonly number[];
  sets: readonly number[];
  view: boolean;
  display: boolean;
  selection: boolean;
  camera: boolean;
}

/** What `updateS3` needs of the core. */
export interface S3Core {
  /** The specs of one parameter list of `kind` on `count` points. */
  listSpecs(kind: S3Kind, count: number): S3ParamSpec[];
  /** Points resampled to `count` along the polygon (piecewise slerp by index). */
  resample(points: readonly Quat4[], count: number): Quat4[];
  /** The point at fraction `f` of the great arc from `a` to `b` (f > 1: beyond `b`); throws a CurveError. */
  slerp(a: Quat4, b: Quat4, f: number): Quat4;
  /** Checks sets `sets` of `s` (points, kind, values, view); with `sampling`, the sample count too. Undefined: accepted. */
  check(s: S3State, sets: readonly number[], sampling: boolean): string | undefined;
}

export type S3Outcome =
  | { ok: true; state: S3State; change: S3Change; info?: string }
  | { ok: false; state: S3State; message: string };

const NONE: S3Change = { layout: false, points: [], sets: [], view: false, display: false, selection: false, camera: false };
const LAYOUT: S3Change = { ...NONE, layout: true, view: true, display: true, selection: true };
const all = (s: S3State): number[] => s.sets.map((_, i) => i);

/** The state after `action`, or `state` itself (the same object) with a message when refused. Pure. */
export function updateS3(state: S3State, action: S3Action, core: S3Core): S3Outcome {
  const refuse = (message: string): S3Outcome => ({ ok: false, state, message });
  const accept = (next: S3State, change: Partial<S3Change>, info?: string): S3Outcome => ({
    ok: true,
    state: next,
    change: { ...NONE, ...change },
    ...(info !== undefined ? { info } : {}),
  });
  const commit = (next: S3State, change: Partial<S3Change>, sets: readonly number[], sampling = false): S3Outcome => {
    const why = core.check(next, sets, sampling);
    return why === undefined ? accept(next, change) : refuse(why);
  };

  switch (action.kind) {
    case 'movePoint': {
      const i = action.index;
      if (!Number.isInteger(i) || i < 0 || i >= state.points.length) return refuse(t('s3.figure.zeroQuat'));
      const q = normalizeQuat(action.to);
      if (!q) return refuse(t('s3.figure.zeroQuat'));
      const points = state.points.slice();
      points[i] = q;
      return commit({ ...state, points }, { points: [i] }, all(state));
    }
    case 'selectPoint':
      return accept({ ...state, point: Math.max(0, Math.min(action.index, state.points.length - 1)) }, { selection: true });
    case 'param': {
      const value = quantize(action.value);
      const set = state.sets[state.active]!;
      const params = set.params.map((l, i) => {
        if (!(state.kind !== 'spline' || state.allAtOnce || i === state.segmentSel)) return l;
        const copy = l.slice();
        copy[action.index] = value;
        return copy;
      });
      const sets = state.sets.slice();
      sets[state.active] = { ...set, params };
      return commit({ ...state, sets }, { sets: [state.active] }, [state.active]);
    }
    case 'tangentScale':
      return commit({ ...state, tangentScale: quantize(action.value) }, { view: true }, all(state));
    case 'segment':
      return accept({ ...state, segmentSel: action.index }, { selection: true });
    case 'allAtOnce':
      return accept({ ...state, allAtOnce: action.all }, { selection: true });
    case 'activeSet':
      return accept({ ...state, active: Math.min(state.sets.length - 1, Math.max(0, action.index)) }, { selection: true });
    case 'label': {
      if (!isValidLabel(action.text)) return refuse(t('s3.figure.badLabel'));
      const sets = state.sets.slice();
      sets[state.active] = { ...sets[state.active]!, label: action.text };
      return accept({ ...state, sets }, { display: true });
    }
    case 'addSet': {
      if (state.sets.length >= S3_MAX_SETS) return accept(state, {});
      const copy = { ...structuredClone(state.sets[state.active]!), label: S3_SET_NAMES[state.sets.length]! };
      const sets = [...state.sets, copy];
      return accept({ ...state, sets, active: sets.length - 1 }, LAYOUT, t('figure.addedSet', { name: S3_SET_NAMES[sets.length - 1]! }));
    }
    case 'removeSet': {
      if (state.sets.length <= 1) return accept(state, {});
      return accept({ ...state, sets: state.sets.filter((_, i) => i !== state.active), active: Math.max(0, state.active - 1) }, LAYOUT);
    }
    case 'editPoints':
      return editPoints(state, action.edit, action.at, core, refuse, commit);
    case 'curveKind': {
      const range = POINT_COUNTS[action.curve];
      const count = Math.min(range.max, Math.max(range.min, state.points.length));
      const points = core.resample(state.points, count);
      return commit({ ...state, kind: action.curve, points, sets: [zeroSet(action.curve, count)], active: 0, segmentSel: 0, keyframe: -1 }, LAYOUT, [0], true);
    }
    case 'degree': {
      if (state.kind !== 'bezier') return accept(state, {});
      const n = action.degree;
      const points = core.resample(state.points, n + 1);
      const specs = core.listSpecs('bezier', n + 1);
      const sets = state.sets.map((s) => {
        const f = fitS3Set('bezier', n + 1, s);
        f.params[0] = f.params[0]!.map((v, k) => (v >= specs[k]!.hardMin && v <= specs[k]!.hardMax ? v : 0));
        return f;
      });
      return commit({ ...state, points, sets, keyframe: -1 }, LAYOUT, all(state), true);
    }
    case 'preset': {
      const next = withS3Preset(state, action.preset.state);
      return commit(next, { ...LAYOUT, camera: action.preset.state.camera !== undefined }, all(next), true);
    }
    case 'projection':
      return commit({ ...state, projection: action.projection }, { view: true }, all(state));
    case 'rotation': {
      const rotation = state.rotation.slice();
      rotation[action.plane] = quantize(action.degrees);
      return commit({ ...state, rotation }, { view: true }, all(state));
    }
    case 'resetRotation':
      return commit({ ...state, rotation: [0, 0, 0, 0, 0, 0] }, { view: true, selection: true }, all(state));
    case 'pole': {
      const pole = action.pole && normalizedPole(action.pole);
      if (!pole) return refuse(t('s3.figure.zeroPole'));
      return commit({ ...state, pole }, { view: true, selection: true }, all(state));
    }
    case 'display':
      return accept({ ...state, display: { ...state.display, ...action.change } }, { display: true });
    case 'samples':
      return commit({ ...state, samples: Math.round(action.samples) }, { display: true }, all(state), true);
    case 'camera':
      return accept({ ...state, camera: quantizeCamera(action.camera) }, { camera: true });
    case 'bodyCamera':
      return accept({ ...state, bodyCamera: quantizeCamera(action.camera) }, { camera: true });
  }
}

/** A camera with its numbers quantized (as a link carries them). */
export function quantizeCamera(c: CameraState): CameraState {
  const q = (p: readonly number[]): [number, number, number] => [quantize(p[0]!), quantize(p[1]!), quantize(p[2]!)];
  return { position: q(c.position), target: q(c.target) };
}

/** Changes the spline's data points (add / insert / delete), keeping the per-segment lists aligned. */
function editPoints(
  state: S3State,
  edit: 'add' | 'insert' | 'delete',
  at: number,
  core: S3Core,
  refuse: (m: string) => S3Outcome,
  commit: (next: S3State, change: Partial<S3Change>, sets: readonly number[], sampling: boolean) => S3Outcome,
): S3Outcome {
  if (state.kind !== 'spline') return refuse(t('s3.figure.onlySpline'));
  const pts = state.points.slice();
  const params = state.sets.map((s) => s.params.slice());
  const m = pts.length - 1;
  const sel = Math.max(0, Math.min(at, m));
  if (edit === 'delete') {
    if (pts.length <= POINT_COUNTS.spline.min) return refuse(t('s3.figure.minPoints'));
    pts.splice(sel, 1);
    // Segment sel (sel − 1 for the last point) goes: its neighbour now spans the gap.
    for (const p of params) p.splice(Math.min(sel, p.length - 1), 1);
  } else {
    if (pts.length >= POINT_COUNTS.spline.max) return refuse(t('s3.figure.maxPoints', { n: POINT_COUNTS.spline.max }));
    const i = edit === 'add' || sel === m ? m : sel;
    let q: Quat4 | undefined;
    try {
      // Insert: the arc midpoint to the next point; add: continue the last arc by half its length.
      q = normalizeQuat(edit === 'insert' && i < m ? core.slerp(pts[i]!, pts[i + 1]!, 0.5) : core.slerp(pts[m - 1]!, pts[m]!, 1.5));
    } catch (e) {
      return refuse(errorMessage(e));
    }
    if (!q) return refuse(t('s3.figure.zeroQuat'));
    pts.splice(i + 1, 0, q);
    // The new segment copies the parameters of the one it splits (or of the last one).
    for (const p of params) {
      const j = Math.min(i, p.length - 1);
      p.splice(j + 1, 0, [...p[j]!]);
    }
  }
  const sets = state.sets.map((s, k) => fitS3Set('spline', pts.length, { ...s, params: params[k]! }));
  const point = edit === 'delete' ? Math.min(sel, pts.length - 1) : edit === 'add' ? pts.length - 1 : sel + 1;
  const next: S3State = {
    ...state,
    points: pts,
    sets,
    segmentSel: Math.min(state.segmentSel, pts.length - 2),
    keyframe: Math.min(state.keyframe, pts.length - 1),
    point,
  };
  return commit(next, LAYOUT, sets.map((_, k) => k), true);
}
