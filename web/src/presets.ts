/**
 * Presets: the thesis's figures as parameter sets (and a few starting points). Figures 2-6
 * and 2-7 (2.1.3, example 1) vary λ over 0, 1, 3 with μ = 0, and μ over 0, 1, 3 with λ = 0,
 * on a planar polygon. λ or μ = 3 lies outside the non-negativity range [−3, 1]: the thesis
 * plots it anyway, and so do we, with the warning shown.
 */
import type { Vec3 } from './core/api';
import type { ViewState } from './state/schema';

export interface Preset {
  id: string;
  label: string;
  /** Fields the preset sets; the rest of the state is kept. */
  state: Pick<ViewState, 'family' | 'degree' | 'params' | 'points'>;
}

/** The planar polygon of the figure presets (z = 0; the thesis's coordinates are not printed). */
const FIGURE_POLYGON: Vec3[] = [
  [-3, -1, 0],
  [-2, 2, 0],
  [2, 2.4, 0],
  [3, -1, 0],
];

const lambdaMu = (id: string, label: string, lambda: number, mu: number): Preset => ({
  id,
  label,
  state: { family: 'lambda_mu', degree: 3, params: [lambda, mu], points: FIGURE_POLYGON },
});

export const PRESETS: readonly Preset[] = [
  lambdaMu('fig2-6-l0', 'Fig. 2-6: λ = 0, μ = 0', 0, 0),
  lambdaMu('fig2-6-l1', 'Fig. 2-6: λ = 1, μ = 0', 1, 0),
  lambdaMu('fig2-6-l3', 'Fig. 2-6: λ = 3, μ = 0 (beyond [−3, 1])', 3, 0),
  lambdaMu('fig2-7-m0', 'Fig. 2-7: λ = 0, μ = 0', 0, 0),
  lambdaMu('fig2-7-m1', 'Fig. 2-7: λ = 0, μ = 1', 0, 1),
  lambdaMu('fig2-7-m3', 'Fig. 2-7: λ = 0, μ = 3 (beyond [−3, 1])', 0, 3),
  lambdaMu('lm-neg', 'λ = μ = −3 (flattest: P′(0) = P′(1) = 0)', -3, -3),
  {
    id: 'gb-5',
    label: 'Generalized Bernstein, n = 5',
    state: {
      family: 'gen_bernstein',
      degree: 5,
      params: [1, -4, 6, -2, 1],
      points: [
        [-3, -1, 0],
        [-2.4, 1.6, 0.5],
        [-0.8, 2.6, -0.5],
        [0.8, 2.6, 0.5],
        [2.4, 1.6, -0.5],
        [3, -1, 0],
      ],
    },
  },
  {
    id: 'gb-3-cubic',
    label: 'Generalized Bernstein, n = 3 (λ2 = 3)',
    state: { family: 'gen_bernstein', degree: 3, params: [0, 3, 0], points: FIGURE_POLYGON },
  },
];
