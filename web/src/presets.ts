/**
 * Presets: the thesis's figures as parameter sets, drawn together as an overlay where the
 * figure compares several sets. Figures 2-6 and 2-7 (2.1.3, example 1) vary λ over 0, 1, 3
 * with μ = 0, and μ over 0, 1, 3 with λ = 0, on a planar polygon; figures 2-8 and 2-9
 * (example 2) do the same on a spatial polygon. λ or μ = 3 lies outside the non-negativity
 * range [−3, 1]: the thesis plots it anyway, and so do we, with the warning shown. The
 * thesis prints no coordinates for these figures; the polygons are ours.
 */
import type { Vec3 } from './core/api';
import type { CameraState, DisplayState, ParamSet } from './state/schema';

export interface PresetState {
  family: string;
  degree: number;
  points: Vec3[];
  closed?: boolean;
  /** Parameter sets A–D; missing per-segment / per-joint lists take the defaults. */
  sets: Partial<ParamSet>[];
  display?: Partial<DisplayState>;
  /** The direction to look from (a camera whose distance the figure then fits to the polygon);
   * without it the current direction is kept. Spatial polygons are shown obliquely, so that
   * they do not look planar. */
  camera?: CameraState;
}

export interface Preset {
  id: string;
  label: string;
  state: PresetState;
}

/** The planar polygon of figures 2-6 and 2-7 (z = 0). */
const PLANAR: Vec3[] = [
  [-3, -1, 0],
  [-2, 2, 0],
  [2, 2.4, 0],
  [3, -1, 0],
];

/** The spatial polygon of figures 2-8 and 2-9. */
const SPATIAL: Vec3[] = [
  [-3, -1, -1],
  [-2, 2, 1.5],
  [2, 2.4, -1.5],
  [3, -1, 1],
];

/** An oblique view (from the right and below the head-on one): a spatial polygon's depth shows, its outline stays recognisable. */
const OBLIQUE: CameraState = { position: [4.5, -3.5, 8], target: [0, 0, 0] };

const lambdaMu = (id: string, label: string, points: Vec3[], sets: [number, number][]): Preset => ({
  id,
  label,
  state: { family: 'lambda_mu', degree: 3, points, sets: sets.map((g) => ({ global: [...g] })), ...(points.some((p) => p[2] !== 0) ? { camera: OBLIQUE } : {}) },
});

/** Gamma-spline example (after 2.1.3, example 1): λ of segments 1 and 2 varied over 0, 1, 3. */
const GAMMA_POLYGON: Vec3[] = [
  [-4, -1, 0],
  [-3, 2, 0],
  [-1, 2.5, 0],
  [0.5, 0, 0],
  [2, -1.5, 0],
  [3.5, 1, 0],
  [5, 2, 0],
];
const gammaSet = (l: number): Partial<ParamSet> => ({
  segment: [
    [0, 0, 1],
    [l, 0, 1],
    [l, 0, 1],
    [0, 0, 1],
  ],
  joint: [[1], [1], [1]],
});

/** Closed Beta-spline example: a hexagon alternating in height, β1 ≠ 1, β2 ≠ 0 and μ = −1 together. */
const HEXAGON: Vec3[] = Array.from({ length: 6 }, (_, i) => [
  Number((3 * Math.cos((i * Math.PI) / 3)).toFixed(6)),
  Number((3 * Math.sin((i * Math.PI) / 3)).toFixed(6)),
  i % 2 === 0 ? 1 : -1,
]);

export const PRESETS: readonly Preset[] = [
  lambdaMu('fig2-6', 'Fig. 2-6: λ = 0, 1, 3 (μ = 0), planar', PLANAR, [[0, 0], [1, 0], [3, 0]]),
  lambdaMu('fig2-7', 'Fig. 2-7: μ = 0, 1, 3 (λ = 0), planar', PLANAR, [[0, 0], [0, 1], [0, 3]]),
  lambdaMu('fig2-8', 'Fig. 2-8: λ = 0, 1, 3 (μ = 0), spatial', SPATIAL, [[0, 0], [1, 0], [3, 0]]),
  lambdaMu('fig2-9', 'Fig. 2-9: μ = 0, 1, 3 (λ = 0), spatial', SPATIAL, [[0, 0], [0, 1], [0, 3]]),
  lambdaMu('lm-neg', 'λ = μ = −3 (flattest: P′(0) = P′(1) = 0)', PLANAR, [[-3, -3]]),
  {
    id: 'gamma-example',
    label: 'Gamma-spline: λ of segments 1–2 = 0, 1, 3',
    state: { family: 'gamma', degree: 3, points: GAMMA_POLYGON, sets: [gammaSet(0), gammaSet(1), gammaSet(3)], display: { net: true } },
  },
  {
    id: 'beta-closed',
    label: 'Beta-spline, closed: β1, β2 and μ = −1',
    state: {
      family: 'beta',
      degree: 3,
      points: HEXAGON,
      closed: true,
      sets: [
        {
          segment: [[0, 0], [1, -1], [0, 0], [-1, 0.5], [0, 0], [0, 0]],
          joint: [[1, 0], [1.5, 2], [1, 8], [0.6, 0], [1, 0], [1, 0]],
        },
        {},
      ],
      display: { net: true, comb: true, combScale: 1 },
    },
  },
  {
    id: 'xu-wang',
    label: 'Xu–Wang cubic: λ = 1 (B-spline) vs λ = −2',
    state: {
      family: 'xu_wang_cubic',
      degree: 3,
      points: GAMMA_POLYGON,
      sets: [{ segment: [[1], [1], [1], [1]] }, { segment: [[-2], [-2], [-2], [-2]] }],
    },
  },
  {
    id: 'gb-5',
    label: 'Generalized Bernstein, n = 5',
    state: {
      family: 'gen_bernstein',
      degree: 5,
      points: [
        [-3, -1, 0],
        [-2.4, 1.6, 0.5],
        [-0.8, 2.6, -0.5],
        [0.8, 2.6, 0.5],
        [2.4, 1.6, -0.5],
        [3, -1, 0],
      ],
      sets: [{ global: [1, -4, 6, -2, 1] }, { global: [0, 0, 0, 0, 0] }],
    },
  },
  {
    id: 'gb-3',
    label: 'Generalized Bernstein, n = 3: λ2 = −3, 0, 3',
    state: { family: 'gen_bernstein', degree: 3, points: PLANAR, sets: [{ global: [0, -3, 0] }, { global: [0, 0, 0] }, { global: [0, 3, 0] }] },
  },
];
