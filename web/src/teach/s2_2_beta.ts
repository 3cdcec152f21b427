/** Section 2.2 — Beta-splines with β1, β2, λ, μ (and the G¹/G² joining of 2.2.1). */
import type { Vec3 } from '../core/api';
import type { SectionSpec } from './types';
import { preset, tex as r } from './util';

/** An open polygon for the clamped Beta-spline. */
const OPEN: Vec3[] = [
  [-4, -1, 0],
  [-3, 2, 0],
  [-1, 2.5, 0],
  [0.5, 0, 0],
  [2, -1.5, 0],
  [3.5, 1, 0],
  [5, 2, 0],
];

export const S2_2: SectionSpec = {
  id: 's2-2',
  number: '2.2',
  title: 's22.title',
  blocks: [
    { kind: 'p', key: 's22.intro' },
    { kind: 'h3', key: 's22.constraints.title' },
    { kind: 'p', key: 's22.constraints.p' },
    {
      kind: 'math',
      tex: r`\mathbf S_1(0) = \mathbf S_0(1),\qquad \mathbf S_1'(0) = \beta_1\,\mathbf S_0'(1)\ (\beta_1>0),\qquad \mathbf S_1''(0) = \beta_2\,\mathbf S_0'(1) + \beta_1^2\,\mathbf S_0''(1)`,
    },
    { kind: 'p', key: 's22.solve' },
    {
      kind: 'math',
      tag: '2-7, 2-8',
      tex: r`\begin{aligned} \mathbf P_4 &= \mathbf P_3 + \beta_1\,\frac{3+\mu_1}{3+\lambda_2}\,(\mathbf P_3-\mathbf P_2),\\ \mathbf P_5 &= \mathbf P_4 + (1+\lambda_2)(\mathbf P_4-\mathbf P_3) + \frac{\beta_2(3+\mu_1)}{6}(\mathbf P_3-\mathbf P_2)\\ &\quad + \beta_1^2\big[(1+\mu_1)(\mathbf P_3-\mathbf P_2)-(\mathbf P_2-\mathbf P_1)\big]. \end{aligned}`,
    },
    {
      kind: 'erratum',
      id: 'beta-squared',
      title: 's22.err1.title',
      printed: r`\begin{aligned} 6\big[(\mathbf P_5-\mathbf P_4)-(1+\lambda_2)(\mathbf P_4-\mathbf P_3)\big] &= \beta_2(3+\mu_1)(\mathbf P_3-\mathbf P_2)\\ &\quad + \beta_2^2\cdot 6\big[(1+\mu_1)(\mathbf P_3-\mathbf P_2)-(\mathbf P_2-\mathbf P_1)\big] \end{aligned}`,
      corrected: r`\begin{aligned} 6\big[(\mathbf P_5-\mathbf P_4)-(1+\lambda_2)(\mathbf P_4-\mathbf P_3)\big] &= \beta_2(3+\mu_1)(\mathbf P_3-\mathbf P_2)\\ &\quad + \beta_1^2\cdot 6\big[(1+\mu_1)(\mathbf P_3-\mathbf P_2)-(\mathbf P_2-\mathbf P_1)\big] \end{aligned}`,
      why: 's22.err1.why',
    },
    { kind: 'h3', key: 's22.geom.title' },
    { kind: 'p', key: 's22.geom.p' },
    {
      kind: 'math',
      tex: r`\tilde\gamma = \frac{6\big[3+\lambda_2+\beta_1(3+\mu_1)\big]}{6\beta_1^2(3+\lambda_2)(1+\mu_1) + 6\beta_1(1+\lambda_2)(3+\mu_1) + \beta_2(3+\lambda_2)(3+\mu_1)}`,
    },
    {
      kind: 'math',
      tex: r`\mathbf P_{1}\mathbf P_{2} : \mathbf P_{2}\mathbf E = 1 : \beta_1^2\tilde\gamma,\qquad \mathbf P_{2}\mathbf P_{3} : \mathbf P_{3}\mathbf P_{4} = 1 : \beta_1\frac{3+\mu_1}{3+\lambda_2},\qquad \mathbf P_{5}\mathbf P_{4} : \mathbf P_{4}\mathbf E = 1 : \tilde\gamma`,
    },
    {
      kind: 'erratum',
      id: 'beta-mu-minus-one',
      title: 's22.err2.title',
      printed: r`\tilde\gamma = \dfrac{\frac{6}{3+\lambda_2}\Big[\frac{3+\lambda_2}{3+\mu_1}+\beta_1\Big]}{\beta_2 + \beta_1\frac{6(1+\mu_1)}{3+\mu_1}\Big[\frac{(1+\lambda_2)(3+\mu_1)}{(3+\lambda_2)(1+\mu_1)}+\beta_1\Big]}`,
      corrected: r`\tilde\gamma = \frac{6\big[3+\lambda_2+\beta_1(3+\mu_1)\big]}{6\beta_1^2(3+\lambda_2)(1+\mu_1) + 6\beta_1(1+\lambda_2)(3+\mu_1) + \beta_2(3+\lambda_2)(3+\mu_1)}`,
      why: 's22.err2.why',
    },
    { kind: 'h3', key: 's22.algo.title' },
    { kind: 'p', key: 's22.algo.p' },
    {
      kind: 'math',
      tex: r`\begin{gathered} g_j = \frac{6\big[3+\lambda_j+\beta_{1,j}(3+\mu_{j-1})\big]}{D_j},\qquad k_j = \beta_{1,j}\,\frac{3+\mu_{j-1}}{3+\lambda_j},\\ D_j = 6\beta_{1,j}^2(3+\lambda_j)(1+\mu_{j-1}) + 6\beta_{1,j}(1+\lambda_j)(3+\mu_{j-1}) + \beta_{2,j}(3+\lambda_j)(3+\mu_{j-1}),\\ \mathbf E_j\mathbf P_{3j+1} : \mathbf P_{3j+1}\mathbf P_{3j+2} : \mathbf P_{3j+2}\mathbf E_{j+1} = g_j : 1 : \beta_{1,j+1}^2\, g_{j+1},\\ \mathbf P_{3j} = \frac{\mathbf P_{3j+1} + k_j\,\mathbf P_{3j-1}}{1+k_j}. \end{gathered}`,
    },
    { kind: 'p', key: 's22.algo.ends' },
    {
      kind: 'erratum',
      id: 'beta-slips',
      title: 's22.err3.title',
      printed: r`\mathbf P_5-\mathbf P_1,\ \ \mathbf P_4-\mathbf P_5,\ \ \mathbf P_7-\mathbf P_1\ \ \in\ \operatorname{span}\{\mathbf P_1-\mathbf P_2,\ \mathbf P_3-\mathbf P_2\}`,
      corrected: r`\begin{gathered} \mathbf P_5-\mathbf P_1,\ \ \mathbf P_4-\mathbf P_5,\ \ \mathbf P_2-\mathbf P_1\ \ \in\ \operatorname{span}\{\mathbf P_1-\mathbf P_2,\ \mathbf P_3-\mathbf P_2\},\\ \mathbf P_2-\mathbf P_1 = c(\mathbf P_1-\mathbf P_2)+d(\mathbf P_3-\mathbf P_2),\quad c=-1,\ d=0 \end{gathered}`,
      why: 's22.err3.why',
    },
    { kind: 'p', key: 's22.reduction' },
    {
      kind: 'figure',
      figure: {
        space: 'r3',
        id: 'fig-2-2',
        caption: 's22.fig.caption',
        choices: [
          { id: 'closed', label: 's22.fig.closed', preset: preset('beta-closed'), tweak: { allAtOnce: false, jointSel: 1, segmentSel: 1 } },
          {
            id: 'open',
            label: 's22.fig.open',
            preset: {
              family: 'beta',
              degree: 3,
              points: OPEN,
              sets: [{ joint: [[1, 0], [2, 0], [1, 4]] }, {}],
              display: { net: true, comb: true, combScale: 1 },
            },
            tweak: { allAtOnce: false, jointSel: 1 },
          },
        ],
        controls: ['lambda', 'mu', 'beta1', 'beta2', 'segmentSel', 'jointSel', 'all', 'active', 'comb', 'net'],
        plots: ['curvature'],
      },
    },
  ],
};
