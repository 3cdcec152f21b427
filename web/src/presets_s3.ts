/**
 * S³ presets: the thesis's numerical examples of 3.3 and a few scenes that show what the
 * projections and the orientation view are for. The example data come from the core
 * (`s3Examples`, i.e. `wasm/src/sphere/examples.rs`), normalised here (the thesis prints
 * vectors over their lengths, and rounds Examples 2 and 3 to three decimals).
 *
 * - Examples 1 and 2 (Figure 1 (a), (b)): Algorithm 1 cubics on four points with z = 0, the
 *   parameter sets A–D overlaid. Text and caption disagree on set B (MATH.md): both readings
 *   are offered, as separate presets labelled "text" and "caption".
 * - Example 3 (Figure 2): the G¹ spline through six points with per-segment parameters. The
 *   thesis gives no values; the three sets are ours (labelled so).
 * - The cumulative-basis curve (3.4) on Example 1's points; a curve through the pole of the
 *   default projection; orientation keyframes for the rigid body.
 */
import type { ProjectionId, Quat, S3Api, S3Examples, S3Kind } from './core/s3api';
import type { CameraState } from './state/schema';
import { t } from './i18n';
import {
  S3_DEFAULT_BODY_CAMERA,
  S3_DEFAULT_CAMERA,
  S3_SAMPLES,
  SPEED,
  TANGENT_SCALE,
  fitS3Set,
  normalizeQuat,
  type Quat4,
  type S3Display,
  type S3Env,
  type S3ParamSet,
  type S3State,
} from './state/s3';

export interface S3PresetState {
  kind: S3Kind;
  points: Quat4[];
  sets: S3ParamSet[];
  active?: number;
  projection?: ProjectionId;
  tangentScale?: number;
  rotation?: number[];
  display?: Partial<S3Display>;
  /** A camera of its own (otherwise the figure frames the points). */
  camera?: CameraState;
}

export interface S3Preset {
  id: string;
  label: string;
  /** Shown when the preset is chosen: what the figure shows and where it comes from. */
  note: string;
  state: S3PresetState;
}

const unit = (q: readonly number[]): Quat4 => normalizeQuat(q) ?? [1, 0, 0, 0];
const units = (pts: readonly Quat[]): Quat4[] => pts.map(unit);

/** Hamilton product a b of [w, x, y, z] quaternions. */
function mul(a: readonly number[], b: readonly number[]): number[] {
  const [a0, a1, a2, a3] = a as [number, number, number, number];
  const [b0, b1, b2, b3] = b as [number, number, number, number];
  return [
    a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
    a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
    a0 * b2 + a2 * b0 + a3 * b1 - a1 * b3,
    a0 * b3 + a3 * b0 + a1 * b2 - a2 * b1,
  ];
}

/** The rotation by `deg` degrees about the unit axis (x, y, z). */
function turn(x: number, y: number, z: number, deg: number): number[] {
  const h = (deg * Math.PI) / 360;
  return [Math.cos(h), x * Math.sin(h), y * Math.sin(h), z * Math.sin(h)];
}

/** Orientation keyframes: successive turns, each representative on the side of its predecessor. */
function keyframes(): Quat4[] {
  const turns = [turn(0, 0, 1, 90), turn(1, 0, 0, 90), turn(0, 1, 0, -120), turn(0, 0, 1, 150), turn(1, 0, 0, -100)];
  let q = [1, 0, 0, 0];
  const out: Quat4[] = [unit(q)];
  for (const t of turns) {
    q = mul(q, t);
    const prev = out[out.length - 1]!;
    const dot = q.reduce((s, v, i) => s + v * prev[i]!, 0);
    if (dot < 0) q = q.map((v) => -v);
    out.push(unit(q));
  }
  return out;
}

/** Spline data with q2 = −1 itself: the interpolating curve passes exactly through that pole. */
const THROUGH_POLE: Quat4[] = [
  [0.7, 0.5, 0.4, 0.3],
  [-0.3, 0.7, 0.6, 0.2],
  [-1, 0, 0, 0],
  [-0.4, -0.3, 0.2, 0.85],
  [0.5, -0.6, -0.2, 0.6],
].map(unit);

const bezierSets = (sets: { name: string; lambdas: number[] }[], reading: 'text' | 'caption'): S3ParamSet[] =>
  sets
    .filter((s) => !s.name.startsWith('B') || s.name.includes(reading))
    .map((s) => ({ label: s.name.replace(/\((text|caption)\)/, (_, r: 'text' | 'caption') => `(${readingName(r)})`), params: [[...s.lambdas]] }));

const fmt = (v: readonly number[]): string => `(${v.join(', ')})`;
/** "text" or "caption" (where the thesis gives set B) in the page's language. */
const readingName = (r: 'text' | 'caption'): string => t(r === 'text' ? 's3.preset.text' : 's3.preset.caption');


/** The presets, built from the core's example data. */
export function buildS3Presets(ex: S3Examples): S3Preset[] {
  const e1 = units(ex.example1.points);
  const e2 = units(ex.example2.points);
  const e3 = units(ex.example3.points);
  const b = (e: S3Examples['example1'], reading: string): string => fmt(e.sets.find((s) => s.name.includes(reading))!.lambdas);
  const example = (n: 1 | 2, reading: 'text' | 'caption'): S3Preset => {
    const e = n === 1 ? ex.example1 : ex.example2;
    const other = reading === 'text' ? 'caption' : 'text';
    return {
      id: `ex${n}-${reading}`,
      label: t('s3.preset.example', { n, fig: n === 1 ? 'a' : 'b', reading: readingName(reading), values: b(e, reading) }),
      note: t('s3.preset.exampleNote', { n, reading: readingName(reading), other: readingName(other), values: b(e, other) }),
      state: { kind: 'bezier', points: n === 1 ? e1 : e2, sets: bezierSets(e.sets, reading), projection: 'w0', display: { polygon: true, net: false, grid: true } },
    };
  };
  const e3sets = ex.example3.sets.map((s): S3ParamSet => {
    const same = s.segments.every((l) => l.every((v, k) => v === s.segments[0]![k]));
    return { label: t(same ? 's3.preset.ours' : 's3.preset.oursPerSegment', { name: s.name }), params: s.segments.map((l) => [...l]) };
  });
  return [
    example(1, 'text'),
    example(1, 'caption'),
    example(2, 'text'),
    example(2, 'caption'),
    {
      id: 'ex3',
      label: t('s3.preset.ex3'),
      note: t('s3.preset.ex3Note'),
      state: { kind: 'spline', points: e3, sets: e3sets, active: 2, projection: 'w0', tangentScale: 1, display: { polygon: false, net: false, grid: true } },
    },
    {
      id: 'cumulative',
      label: t('s3.preset.cumulative'),
      note: t('s3.preset.cumulativeNote'),
      state: {
        kind: 'cumulative',
        points: e1,
        sets: [
          { label: 'λ = μ = 0', params: [[0, 0]] },
          { label: 'λ = μ = −3', params: [[-3, -3]] },
          { label: 'λ = μ = 1', params: [[1, 1]] },
          { label: 'λ = 1, μ = −3', params: [[1, -3]] },
        ],
        projection: 'stereo-neg',
        display: { polygon: true, net: false, grid: true },
      },
    },
    {
      id: 'pole',
      label: t('s3.preset.pole'),
      note: t('s3.preset.poleNote'),
      state: {
        kind: 'spline',
        points: THROUGH_POLE,
        sets: [{ label: 'A', params: Array.from({ length: 4 }, () => [0, 0, 0]) }],
        projection: 'stereo-neg',
        display: { polygon: true, net: false, grid: true },
        camera: { position: [5.5, 4.5, 9.5], target: [0, 0, 0] },
      },
    },
    {
      id: 'keyframes',
      label: t('s3.preset.keyframes'),
      note: t('s3.preset.keyframesNote'),
      state: {
        kind: 'spline',
        points: keyframes(),
        sets: [
          { label: 'A: λ = 0', params: Array.from({ length: 5 }, () => [0, 0, 0]) },
          { label: 'B: λ = (−3, 3, −3)', params: Array.from({ length: 5 }, () => [-3, 3, -3]) },
        ],
        projection: 'stereo-neg',
        tangentScale: 1 / 3,
        display: { polygon: false, net: false, grid: true },
      },
    },
  ];
}

/** A state with everything at its default except what `p` sets. */
export function withS3Preset(base: S3State, p: S3PresetState): S3State {
  const points = p.points.map((q) => [...q] as Quat4);
  return {
    ...base,
    kind: p.kind,
    points,
    sets: p.sets.slice(0, 4).map((s) => fitS3Set(p.kind, points.length, structuredClone(s))),
    active: Math.min(p.active ?? 0, p.sets.length - 1),
    tangentScale: Math.round((p.tangentScale ?? TANGENT_SCALE.default) * 1e6) / 1e6,
    projection: p.projection ?? base.projection,
    rotation: [...(p.rotation ?? [0, 0, 0, 0, 0, 0])],
    segmentSel: 0,
    keyframe: -1,
    point: Math.min(base.point, points.length - 1),
    t: 0,
    display: { ...base.display, ...p.display },
    camera: p.camera ? structuredClone(p.camera) : base.camera,
  };
}

/** The state every S³ scene starts from before a preset is applied. */
export function baseS3State(): S3State {
  return {
    kind: 'bezier',
    points: [
      [1, 0, 0, 0],
      [0.8, 0.6, 0, 0],
      [0.6, 0, 0.8, 0],
      [0, 0, 1, 0],
    ],
    sets: [{ label: 'A', params: [[0, 0, 0]] }],
    active: 0,
    tangentScale: TANGENT_SCALE.default,
    projection: 'stereo-neg',
    rotation: [0, 0, 0, 0, 0, 0],
    samples: S3_SAMPLES.default,
    segmentSel: 0,
    allAtOnce: true,
    display: { polygon: true, net: false, grid: true },
    play: true,
    t: 0,
    speed: SPEED.default,
    keyframe: -1,
    point: 0,
    camera: structuredClone(S3_DEFAULT_CAMERA),
    bodyCamera: structuredClone(S3_DEFAULT_BODY_CAMERA),
  };
}

/** The id of the preset the default S³ scene shows (compact in the default projection, and the body has something to do). */
export const DEFAULT_S3_PRESET = 'keyframes';

/** The default S³ scene: the orientation keyframes, stereographic from −1, playing. */
export function defaultS3State(presets: readonly S3Preset[]): S3State {
  return withS3Preset(baseS3State(), presets.find((p) => p.id === DEFAULT_S3_PRESET)!.state);
}

/** Parsing environment from the API: ranges from the core, and the default scene. */
export function s3Env(api: S3Api, presets = buildS3Presets(api.examples)): S3Env {
  return {
    listSpecs: (kind, count) => api.params(kind, kind === 'spline' ? 2 : count),
    defaultState: () => defaultS3State(presets),
  };
}
