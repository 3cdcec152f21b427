/** Section 2.1 — Gamma-splines with λ, μ. */
import type { SectionSpec } from './types';
import { preset, tex as r } from './util';

export const S2_1: SectionSpec = {
  id: 's2-1',
  number: '2.1',
  title: 's21.title',
  blocks: [
    { kind: 'p', key: 's21.intro' },
    { kind: 'h3', key: 's21.c1.title' },
    { kind: 'p', key: 's21.c1.p' },
    {
      kind: 'math',
      tex: r`\begin{gathered} \frac{(3+\mu_1)(\mathbf P_3-\mathbf P_2)}{\Delta_0} = \frac{(3+\lambda_2)(\mathbf Q_1-\mathbf Q_0)}{\Delta_1} \quad\Longleftrightarrow\quad \frac{a_1}{a_2} = \frac{(3+\lambda_2)\,\Delta_0}{(3+\mu_1)\,\Delta_1},\\ a_1 = |\mathbf P_3-\mathbf P_2|,\qquad a_2 = |\mathbf Q_1-\mathbf Q_0| \end{gathered}`,
      tag: '2-1',
    },
    {
      kind: 'erratum',
      id: 'gamma-u1',
      title: 's21.err1.title',
      printed: r`\tilde{\mathbf p}'(u_1^-) = \mathbf p'\Big(\frac{u-u_0}{\Delta_0}\Big)\frac{1}{\Delta_0}\Big|_{u=u_0}`,
      corrected: r`\tilde{\mathbf p}'(u_1^-) = \mathbf p'\Big(\frac{u-u_0}{\Delta_0}\Big)\frac{1}{\Delta_0}\Big|_{u=u_1} = \frac{\mathbf p'(1)}{\Delta_0}`,
      why: 's21.err1.why',
    },
    { kind: 'h3', key: 's21.g2.title' },
    { kind: 'p', key: 's21.g2.p' },
    {
      kind: 'math',
      tex: r`\kappa_P(1) = \frac{6}{(3+\mu_1)^2}\,\frac{h_1}{a_1^2}, \qquad \kappa_Q(0) = \frac{6}{(3+\lambda_2)^2}\,\frac{h_2}{a_2^2}`,
    },
    { kind: 'p', key: 's21.g2.free' },
    { kind: 'math', tex: r`\frac{S_{\triangle \mathbf P_1\mathbf P_2\mathbf Q_1}}{\Delta_0^2} = \frac{S_{\triangle \mathbf P_2\mathbf Q_1\mathbf Q_2}}{\Delta_1^2}` },
    {
      kind: 'erratum',
      id: 'gamma-h',
      title: 's21.err2.title',
      corrected: r`h_1 = \operatorname{dist}(\mathbf P_1,\ \mathbf P_2\mathbf Q_1),\qquad h_2 = \operatorname{dist}(\mathbf Q_2,\ \mathbf P_2\mathbf Q_1)`,
      why: 's21.err2.why',
    },
    {
      kind: 'erratum',
      id: 'gamma-sign',
      title: 's21.err3.title',
      printed: r`\frac{\Delta\mathbf P_1\times(\mathbf Q_1-\mathbf P_2)}{\Delta_0^2} = \frac{\Delta\mathbf Q_1\times(\mathbf Q_1-\mathbf P_2)}{\Delta_1^2}`,
      corrected: r`\frac{\Delta\mathbf P_1\times(\mathbf Q_1-\mathbf P_2)}{\Delta_0^2} = -\,\frac{\Delta\mathbf Q_1\times(\mathbf Q_1-\mathbf P_2)}{\Delta_1^2}`,
      why: 's21.err3.why',
    },
    { kind: 'h3', key: 's21.algo.title' },
    { kind: 'p', key: 's21.algo.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} &\mathbf d_{j+1}\mathbf b_{3j+1} : \mathbf b_{3j+1}\mathbf b_{3j+2} : \mathbf b_{3j+2}\mathbf d_{j+2} = r_j\Delta_{j-1} : \Delta_j : r_{j+1}\Delta_{j+1},\\ &\mathbf b_{3j} = \frac{(3+\mu_{j-1})\,\Delta_j\,\mathbf b_{3j-1} + (3+\lambda_j)\,\Delta_{j-1}\,\mathbf b_{3j+1}}{(3+\mu_{j-1})\,\Delta_j + (3+\lambda_j)\,\Delta_{j-1}},\\ &\mathbf b_0 = \mathbf d_0,\quad \mathbf b_{3n} = \mathbf d_{n+2},\quad \Delta_{-1} = \Delta_n = 0. \end{aligned}`,
    },
    { kind: 'p', key: 's21.algo.result' },
    {
      kind: 'erratum',
      id: 'gamma-index',
      title: 's21.err4.title',
      printed: r`\frac{a_1}{a_2} = \frac{3+\lambda_2}{3+\mu_1}\,\frac{\Delta_0}{\Delta_1}\quad(\T{tex.onePair})`,
      corrected: r`\T{tex.joint}\ j:\quad \frac{a_1}{a_2} = \frac{3+\lambda_j}{3+\mu_{j-1}}\,\frac{\Delta_{j-1}}{\Delta_j}\quad(\mu_{j-1}\!:\ \T{tex.incoming};\ \ \lambda_j\!:\ \T{tex.outgoing})`,
      why: 's21.err4.why',
    },
    {
      kind: 'figure',
      figure: {
        space: 'r3',
        id: 'fig-2-1',
        caption: 's21.fig.caption',
        choices: [
          { id: 'example', label: 's21.fig.example', preset: preset('gamma-example'), tweak: { allAtOnce: false, segmentSel: 1 } },
          {
            id: 'bspline',
            label: 's21.fig.bspline',
            preset: {
              family: 'gamma',
              degree: 3,
              points: preset('gamma-example').points,
              sets: [{}],
              display: { net: true },
            },
          },
        ],
        controls: ['lambda', 'mu', 'delta', 'r', 'segmentSel', 'jointSel', 'all', 'active', 'net'],
        plots: ['curvature'],
      },
    },
    { kind: 'p', key: 's21.examples' },
  ],
};
