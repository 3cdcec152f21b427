/** Section 1.1 — the cubic λμ-B basis. */
import type { SectionSpec } from './types';
import { preset, tex as r } from './util';

export const S1_1: SectionSpec = {
  id: 's1-1',
  number: '1.1',
  title: 's11.title',
  blocks: [
    { kind: 'p', key: 's11.intro' },
    {
      kind: 'math',
      tex: r`\begin{aligned} b_0(t) &= (1-\lambda t)(1-t)^3, & b_1(t) &= (3+\lambda-\lambda t)(1-t)^2\,t,\\ b_2(t) &= (3+\mu t)(1-t)\,t^2, & b_3(t) &= (1-\mu+\mu t)\,t^3, \end{aligned} \qquad t\in[0,1]`,
    },
    { kind: 'p', key: 's11.curve' },
    { kind: 'math', tex: r`\mathbf P(t) = \sum_{i=0}^{3} \mathbf P_i\, b_i(t)` },
    { kind: 'h3', key: 's11.propsTitle' },
    { kind: 'list', keys: ['s11.prop.unity', 's11.prop.range', 's11.prop.ends', 's11.prop.monotone', 's11.prop.symmetry', 's11.prop.bernstein'] },
    { kind: 'p', key: 's11.derivs' },
    {
      kind: 'math',
      tag: '2-6',
      tex: r`\begin{aligned} \mathbf P'(0) &= (3+\lambda)(\mathbf P_1-\mathbf P_0), & \mathbf P'(1) &= (3+\mu)(\mathbf P_3-\mathbf P_2),\\ \mathbf P''(0) &= 6\big[(\mathbf P_2-\mathbf P_1)-(1+\lambda)(\mathbf P_1-\mathbf P_0)\big],\\ \mathbf P''(1) &= 6\big[(1+\mu)(\mathbf P_3-\mathbf P_2)-(\mathbf P_2-\mathbf P_1)\big]. \end{aligned}`,
    },
    { kind: 'p', key: 's11.derivsMeaning' },
    { kind: 'p', key: 's11.genBernstein' },
    {
      kind: 'figure',
      figure: {
        space: 'r3',
        id: 'fig-1-1',
        caption: 's11.fig.caption',
        choices: [
          { id: 'lambda', label: 's11.fig.lambda', preset: preset('fig2-6') },
          { id: 'mu', label: 's11.fig.mu', preset: preset('fig2-7') },
          { id: 'spatial', label: 's11.fig.spatial', preset: preset('fig2-8') },
          { id: 'flat', label: 's11.fig.flat', preset: preset('lm-neg') },
        ],
        controls: ['lambda', 'mu', 'active'],
        plots: ['basis'],
      },
    },
    { kind: 'note', key: 's11.outsideRange' },
  ],
};
