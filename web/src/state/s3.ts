/**
 * The S³ state: everything the S³ figure shows, and everything an S³ share link carries.
 * Numbers are quantized (`quantize`, 1e-6) when they enter the state, so that a link read
 * back gives exactly the same numbers — and so exactly the same sampled quaternions.
 *
 * The URL schema of an S³ share link, and its writing and reading: `s3url.ts`.
 */
import { FIELD_LIMITS } from './fields';
import type { ProjectionId, S3Kind, S3ParamSpec } from '../core/s3api';
import { quantize, type CameraState } from './schema';
import { KINDS, POINT_COUNTS, paramShape } from '../core/s3kinds';

/** The kinds, their point counts (the viewer's) and parameter lists: the core's table. */
export { KINDS, POINT_COUNTS, paramShape };

export const S3_VERSION = 1;
export const S3_MAX_SETS = 4;
export const S3_SET_NAMES = ['A', 'B', 'C', 'D'] as const;
export const S3_SAMPLES = { min: 16, max: 4000, default: 256 } as const;
export const SPEED = { min: 0.05, max: 4, default: 1 } as const;
export const TANGENT_SCALE = { min: 0, max: 4, default: 1 } as const;
export const ANGLE = { min: -180, max: 180 } as const;
export const ROTATION_PLANES = ['wx', 'wy', 'wz', 'xy', 'xz', 'yz'] as const;
export const PROJECTION_IDS: readonly ProjectionId[] = ['stereo-neg', 'stereo-pos', 'w0', 'stereo-pole'];
export const S3_DEFAULT_CAMERA: CameraState = { position: [2.2, 1.6, 3.4], target: [0, 0, 0] };
/** The orientation view's camera, orbiting the body at the origin. */
export const S3_DEFAULT_BODY_CAMERA: CameraState = { position: [4.4, 3.2, 5.8], target: [0, 0, 0] };
const LABEL_RE = /^[\p{L}\p{N} ()\-−–—.,:=+·′'/≤≥]{0,40}$/u;
/** Longest value read per S³ field (a longer one is refused by its length, not parsed): the
 * points (up to 64 quaternions) and the parameter sets (up to 63 segments of 3 values) hold
 * 16 KB, the labels, camera, rotation and pole a few numbers, everything else one value. */
export function s3FieldLimit(key: string): number {
  if (key === 'q' || /^p[123]?$/.test(key)) return 16384;
  if (key === 'lab' || key === 'cam' || key === 'bcam' || key === 'rot' || key === 'pole') return FIELD_LIMITS.short;
  return FIELD_LIMITS.scalar;
}

export type Quat4 = [number, number, number, number];

/** Whether `text` can be a set label (what links accept: up to 40 letters, digits, spaces and ( ) - − – — . , : = + · ′ ' / ≤ ≥). */
export const isValidLabel = (text: string): boolean => LABEL_RE.test(text);

export interface S3ParamSet {
  /** Shown in the legend (e.g. "B (caption)"). */
  label: string;
  /** Lists of values: bezier [[λ1..λn]], spline one [λ1, λ2, λ3] per segment, cumulative [[λ, μ]]. */
  params: number[][];
}

export interface S3Display {
  /** The control polygon (great arcs between consecutive points). */
  polygon: boolean;
  /** Elevated points Q⁰ of Algorithm 1, or the spline segments' Bézier nets. */
  net: boolean;
  /** The reference grid. */
  grid: boolean;
  /** Projector mode (link field `projector=1`, as in R³); absent: off. */
  projector?: boolean;
}

export interface S3State {
  kind: S3Kind;
  points: Quat4[];
  sets: S3ParamSet[];
  active: number;
  tangentScale: number;
  projection: ProjectionId;
  /** Degrees in the planes wx, wy, wz, xy, xz, yz. */
  rotation: number[];
  /** The pole of `stereo-pole` (unit, quantized); absent: −1. */
  pole?: Quat4;
  samples: number;
  segmentSel: number;
  allAtOnce: boolean;
  display: S3Display;
  play: boolean;
  t: number;
  speed: number;
  keyframe: number;
  /** The selected point (shown in the panel; the keyframe when one is edited). */
  point: number;
  /** The projection view's camera. */
  camera: CameraState;
  /** The orientation view's camera. */
  bodyCamera: CameraState;
}

/** What parsing needs from the core: parameter ranges, and the default scene. */
export interface S3Env {
  /** The specs of ONE parameter list of `kind` on `count` points (bezier n, spline 3, cumulative 2). */
  listSpecs(kind: S3Kind, count: number): S3ParamSpec[];
  /** The default state (a fresh copy). */
  defaultState(): S3State;
}


export const defaultLabel = (i: number): string => S3_SET_NAMES[i] ?? `S${i}`;

/** A set of zeros (all parameters 0: the Shoemake-type special case) for `count` points. */
export function zeroSet(kind: S3Kind, count: number, label = 'A'): S3ParamSet {
  const { lists, per } = paramShape(kind, count);
  return { label, params: Array.from({ length: lists }, () => new Array<number>(per).fill(0)) };
}

/** Resizes a set to `count` points: kept lists keep their values, new ones copy the last. */
export function fitS3Set(kind: S3Kind, count: number, set: S3ParamSet): S3ParamSet {
  const { lists, per } = paramShape(kind, count);
  return {
    label: set.label,
    params: Array.from({ length: lists }, (_, i) => {
      const src = set.params[i] ?? set.params[set.params.length - 1] ?? [];
      return Array.from({ length: per }, (_, k) => src[k] ?? 0);
    }),
  };
}

/** The flat parameter list of a set (the facade's order). */
export const flatSet = (set: S3ParamSet): number[] => set.params.flat();

export const quantizeQuat = (q: ArrayLike<number>): Quat4 => [quantize(q[0]!), quantize(q[1]!), quantize(q[2]!), quantize(q[3]!)];

/** q/‖q‖, quantized; undefined for a zero or non-finite q. */
export function normalizeQuat(q: ArrayLike<number>): Quat4 | undefined {
  const n = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
  if (!(n > 0) || !Number.isFinite(n)) return undefined;
  return quantizeQuat([q[0]! / n, q[1]! / n, q[2]! / n, q[3]! / n]);
}

/**
 * Fallback points for `count` points: a walk of turns by 0.5 rad about changing axes (unit,
 * consecutive points 0.5 rad apart on S³, never antipodal).
 */
export function fallbackPoints(count: number): Quat4[] {
  const out: Quat4[] = [];
  for (let i = 0; i < count; i++) {
    const a = 0.25 * i;
    const axis = [Math.cos(0.9 * i), Math.sin(0.9 * i), 0.6];
    const n = Math.hypot(...axis);
    const s = Math.sin(a) / n;
    out.push(quantizeQuat([Math.cos(a), s * axis[0]!, s * axis[1]!, s * axis[2]!]));
  }
  return out;
}


/**
 * Four finite numbers, not all (nearly) zero, normalised and quantized; else undefined. Values
 * already unit to within the quantization (|‖v‖ − 1| ≤ 1e-5) are only quantized, so that a
 * pole read back from a link is exactly the pole written (the core normalises anyway).
 */
export function normalizedPole(v: readonly number[]): Quat4 | undefined {
  if (v.length !== 4 || !v.every(Number.isFinite)) return undefined;
  const n = Math.hypot(v[0]!, v[1]!, v[2]!, v[3]!);
  if (!(n > 1e-9)) return undefined;
  const k = Math.abs(n - 1) <= 1e-5 ? 1 : n;
  return [quantize(v[0]! / k), quantize(v[1]! / k), quantize(v[2]! / k), quantize(v[3]! / k)];
}
export { isS3Hash } from './space';
// The share link of an S³ state (its URL schema, writing and reading): ./s3url.ts.
export { hashToS3State, s3StateToHash, type ParsedS3State } from './s3url';
