/**
 * The application state: everything the view shows, and everything a share link carries.
 * Values are quantized (`quantize`) when they enter the state, so that writing the state to a
 * URL and reading it back gives exactly the same numbers.
 */
import type { Vec3 } from '../core/api';
import type { FamilySpec, Registry } from '../families';

/** Current URL schema version. */
export const STATE_VERSION = 1;

export const SAMPLES = { min: 8, max: 4000, default: 256 } as const;

export interface CameraState {
  position: Vec3;
  target: Vec3;
}

export interface ViewState {
  family: string;
  degree: number;
  params: number[];
  points: Vec3[];
  samples: number;
  camera: CameraState;
}

/** Rounds to 1e-6: the precision of every number in the state and in links. */
export function quantize(x: number): number {
  const q = Math.round(x * 1e6) / 1e6;
  return Object.is(q, -0) ? 0 : q;
}

export const quantize3 = (p: Vec3): Vec3 => [quantize(p[0]), quantize(p[1]), quantize(p[2])];

export const DEFAULT_CAMERA: CameraState = { position: [0, 0.5, 9.5], target: [0, 0.5, 0] };

/**
 * Default control points for n+1 points: an arch over [−3, 3] (a symmetric polygon, so that
 * the effect of each shape parameter is plain to see; z = 0 as in the thesis's planar figures).
 */
export function defaultPoints(count: number): Vec3[] {
  const pts: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const u = count === 1 ? 0.5 : i / (count - 1);
    const x = -3 + 6 * u;
    const inner = i > 0 && i < count - 1;
    const y = inner ? -1 + 3 * Math.sin(Math.PI * u) ** 0.5 : -1;
    const r2 = (v: number): number => Math.round(v * 100) / 100;
    pts.push(quantize3([r2(x), r2(y), 0]));
  }
  return pts;
}

export function defaultParams(registry: Registry, family: FamilySpec, degree: number): number[] {
  return registry.params(family, degree).map((p) => p.default);
}

export function defaultState(registry: Registry): ViewState {
  const family = registry.families[0]!;
  const degree = family.defaultDegree;
  return {
    family: family.id,
    degree,
    params: defaultParams(registry, family, degree),
    points: defaultPoints(registry.pointCount(family, degree)),
    samples: SAMPLES.default,
    camera: { position: [...DEFAULT_CAMERA.position], target: [...DEFAULT_CAMERA.target] },
  };
}
