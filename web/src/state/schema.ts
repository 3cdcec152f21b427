/**
 * The application state: everything the view shows, and everything a share link carries.
 * Values are quantized (`quantize`) when they enter the state, so that writing the state to a
 * URL and reading it back gives exactly the same numbers.
 */
import type { Vec3 } from '../core/api';
import type { FamilySpec, Registry, Scope } from '../families';
import type { PresetState } from '../presets';

/** Current URL schema version (v1 links are migrated: see `url.ts`). */
export const STATE_VERSION = 2;

export const SAMPLES = { min: 8, max: 4000, default: 256 } as const;
export const COMB_SCALE = { min: 0, max: 20, default: 1 } as const;
/** Overlay: at most this many parameter sets (the thesis's figures compare sets A–D). */
export const MAX_SETS = 4;
export const SET_NAMES = ['A', 'B', 'C', 'D'] as const;

export interface CameraState {
  position: Vec3;
  target: Vec3;
}

/** One parameter set: global values, and a value list per segment and per joint. */
export interface ParamSet {
  global: number[];
  segment: number[][];
  joint: number[][];
}

export interface DisplayState {
  /** Curvature comb on the curve. */
  comb: boolean;
  /** Comb tooth length per unit of curvature. */
  combScale: number;
  /** Draw the segments' control nets (the Bézier points of Gamma / Beta splines). */
  net: boolean;
  /** Curvature and torsion plotted over the parameter t or the arc length s. */
  plotX: 't' | 's';
  /** Projector mode (link field `projector=1`): thick curve and polygon, large labels, high
   * contrast, for a lecture hall. Absent: off. */
  projector?: boolean;
}

export interface ViewState {
  family: string;
  degree: number;
  points: Vec3[];
  closed: boolean;
  /** Parameter sets A–D; set A is always present. */
  sets: ParamSet[];
  /** The set the panel edits. */
  active: number;
  /** Selected segment / joint (their sliders are shown); -1 when none. */
  segmentSel: number;
  jointSel: number;
  /** Selected control point (the keyboard moves it; Insert / Delete act there); -1 when none. */
  point: number;
  /** Per-segment and per-joint sliders set every segment / joint at once. */
  allAtOnce: boolean;
  samples: number;
  display: DisplayState;
  camera: CameraState;
}

/** Rounds to 1e-6: the precision of every number in the state and in links. */
export function quantize(x: number): number {
  const q = Math.round(x * 1e6) / 1e6;
  return Object.is(q, -0) ? 0 : q;
}

export const quantize3 = (p: Vec3): Vec3 => [quantize(p[0]), quantize(p[1]), quantize(p[2])];

export const DEFAULT_CAMERA: CameraState = { position: [0, 0.5, 9.5], target: [0, 0.5, 0] };
export const DEFAULT_DISPLAY: DisplayState = { comb: false, combScale: COMB_SCALE.default, net: false, plotX: 't' };

const r2 = (v: number): number => Math.round(v * 100) / 100;

/**
 * Default control points for `count` points. Single curves: an arch over [−3, 3] (symmetric, so
 * the effect of each shape parameter is plain to see; z = 0 as in the thesis's planar
 * figures). Splines: a wave of alternating heights, widening with the count.
 */
export function defaultPoints(count: number, spline = false): Vec3[] {
  const pts: Vec3[] = [];
  const width = spline ? Math.max(6, count * 1.1) : 6;
  for (let i = 0; i < count; i++) {
    const u = count === 1 ? 0.5 : i / (count - 1);
    const x = -width / 2 + width * u;
    let y: number;
    if (spline) y = i % 2 === 0 ? -0.8 : 1.8;
    else y = i > 0 && i < count - 1 ? -1 + 3 * Math.sin(Math.PI * u) ** 0.5 : -1;
    pts.push(quantize3([r2(x), r2(y), 0]));
  }
  return pts;
}

/** Default values of one scope's parameters. */
export function scopeDefaults(registry: Registry, family: FamilySpec, degree: number, scope: Scope): number[] {
  return registry.scoped(family, degree, scope).map((p) => p.default);
}

export function defaultParams(registry: Registry, family: FamilySpec, degree: number): number[] {
  return scopeDefaults(registry, family, degree, 'global');
}

/** A parameter set with default values for a polygon of `points` points. */
export function defaultSet(registry: Registry, family: FamilySpec, degree: number, points: number, closed: boolean): ParamSet {
  const segments = registry.segmentCount(family, degree, points, closed);
  const joints = registry.jointCount(segments, closed);
  return {
    global: defaultParams(registry, family, degree),
    segment: Array.from({ length: segments }, () => scopeDefaults(registry, family, degree, 'segment')),
    joint: Array.from({ length: joints }, () => scopeDefaults(registry, family, degree, 'joint')),
  };
}

/**
 * Resizes a set's per-segment and per-joint lists to a new polygon: kept entries keep their
 * values, new ones copy the last existing entry (or take the defaults).
 */
export function fitSet(registry: Registry, family: FamilySpec, degree: number, set: ParamSet, points: number, closed: boolean): ParamSet {
  const segments = registry.segmentCount(family, degree, points, closed);
  const joints = registry.jointCount(segments, closed);
  const fit = (list: number[][], n: number, scope: Scope): number[][] => {
    const def = scopeDefaults(registry, family, degree, scope);
    return Array.from({ length: n }, (_, i) => [...(list[i] ?? list[list.length - 1] ?? def)]);
  };
  return { global: [...set.global], segment: fit(set.segment, segments, 'segment'), joint: fit(set.joint, joints, 'joint') };
}

export function defaultStateFor(registry: Registry, family: FamilySpec, degree = family.defaultDegree): ViewState {
  const count = registry.pointCount(family, degree);
  return {
    family: family.id,
    degree,
    points: defaultPoints(count, family.topology.kind === 'spline'),
    closed: false,
    sets: [defaultSet(registry, family, degree, count, false)],
    active: 0,
    segmentSel: 0,
    jointSel: 0,
    point: -1,
    allAtOnce: true,
    samples: SAMPLES.default,
    display: { ...DEFAULT_DISPLAY },
    camera: { position: [...DEFAULT_CAMERA.position], target: [...DEFAULT_CAMERA.target] },
  };
}

export function defaultState(registry: Registry): ViewState {
  return defaultStateFor(registry, registry.families[0]!);
}

/** `base` with a preset applied: family, degree, polygon, sets (completed to full sets), display. */
export function withPreset(registry: Registry, base: ViewState, p: PresetState): ViewState {
  const f = registry.familyOrDefault(p.family);
  const closed = p.closed ?? false;
  const points = p.points.map((q) => [...q] as Vec3);
  const def = defaultSet(registry, f, p.degree, points.length, closed);
  return {
    ...base,
    family: f.id,
    degree: p.degree,
    points,
    closed,
    sets: p.sets.slice(0, MAX_SETS).map((s) =>
      fitSet(
        registry,
        f,
        p.degree,
        { global: [...(s.global ?? def.global)], segment: structuredClone(s.segment ?? def.segment), joint: structuredClone(s.joint ?? def.joint) },
        points.length,
        closed,
      ),
    ),
    active: 0,
    segmentSel: 0,
    jointSel: 0,
    point: -1,
    display: { ...base.display, ...p.display },
  };
}
