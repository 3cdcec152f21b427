/** Section 3.4 — the cumulative-basis quaternion curve with the λμ-B basis. */
import type { Block, SectionSpec } from './types';
import { tex as r } from './util';

/** The S³ figure of this section: the cumulative curve on Example 1's points, in two views. */
const S3_4_FIGURE: Block[] = [
  {
    kind: 'figure',
    figure: {
      space: 's3',
      id: 'fig-3-4',
      caption: 's34.fig.caption',
      choices: [
        { id: 'stereo', label: 's34.fig.stereo', preset: 'cumulative' },
        { id: 'w0', label: 's34.fig.w0', preset: 'cumulative', projection: 'w0' },
      ],
      controls: ['lambda', 'mu', 'active', 'proj'],
      plots: ['omega'],
      body: false,
    },
  },
];

export const S3_4: SectionSpec = {
  id: 's3-4',
  number: '3.4',
  title: 's34.title',
  blocks: [
    { kind: 'p', key: 's34.intro' },
    {
      kind: 'math',
      tex: r`\mathbf P(t)=\sum_{i=0}^{3}\mathbf p_i b_i(t)=\mathbf p_0+\sum_{i=1}^{3}\Delta\mathbf p_i\,\tilde B_i(t),\qquad \Delta\mathbf p_i=\mathbf p_i-\mathbf p_{i-1},\qquad \tilde B_i(t)=\sum_{j=i}^{3}b_j(t)`,
    },
    { kind: 'p', key: 's34.sphere' },
    {
      kind: 'math',
      tex: r`\mathbf Q(t)=\mathbf q_0\,E_1(t)\,E_2(t)\,E_3(t),\qquad E_i(t)=\exp\big(\boldsymbol\omega_i\tilde B_i(t)\big),\qquad \boldsymbol\omega_i=\ln\big(\mathbf q_{i-1}^{-1}\mathbf q_i\big)`,
    },
    { kind: 'p', key: 's34.cumulative' },
    { kind: 'math', tex: r`\tilde B_1=1-b_0,\qquad \tilde B_2=b_2+b_3,\qquad \tilde B_3=b_3` },
    {
      kind: 'erratum',
      id: 'cumulative-index',
      title: 's34.err1.title',
      printed: r`\mathbf Q(t)=\mathbf q_0\prod_{i=1}^{3}\exp\Big(\boldsymbol\omega_i\sum_{i=1}^{3}b_{i,n}(t)\Big),\qquad \dots+\Delta\mathbf p_2\sum_{i=1}^{3}b_{i,3}(t)+\dots`,
      corrected: r`\mathbf Q(t)=\mathbf q_0\prod_{i=1}^{3}\exp\Big(\boldsymbol\omega_i\sum_{j=i}^{3}b_{j,3}(t)\Big),\qquad \dots+\Delta\mathbf p_2\sum_{j=2}^{3}b_{j,3}(t)+\dots`,
      why: 's34.err1.why',
    },
    { kind: 'h3', key: 's34.deriv.title' },
    { kind: 'p', key: 's34.deriv.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} E_i'&=\boldsymbol\omega_i\tilde B_i'\,E_i,\qquad E_i''=\big(\boldsymbol\omega_i\tilde B_i''+\boldsymbol\omega_i^2\tilde B_i'^2\big)E_i,\\ \mathbf Q'&=\mathbf q_0\big(E_1'E_2E_3+E_1E_2'E_3+E_1E_2E_3'\big),\\ \mathbf Q''&=\mathbf q_0\big(E_1''E_2E_3+E_1E_2''E_3+E_1E_2E_3''+2E_1'E_2'E_3+2E_1'E_2E_3'+2E_1E_2'E_3'\big). \end{aligned}`,
    },
    {
      kind: 'erratum',
      id: 'cumulative-derivative',
      title: 's34.err2.title',
      printed: r`\begin{gathered} \mathbf q'(t)=\mathbf q_0\big[\boldsymbol\omega_1\tilde B_1'(t)+\boldsymbol\omega_2\tilde B_2'(t)+\boldsymbol\omega_3\tilde B_3'(t)\big],\\ \mathbf q^{(n)}(t)=\mathbf q_0\big[\boldsymbol\omega_1\tilde B_1^{(n)}(t)+\boldsymbol\omega_2\tilde B_2^{(n)}(t)+\boldsymbol\omega_3\tilde B_3^{(n)}(t)\big] \end{gathered}`,
      corrected: r`\mathbf Q'(t)=\mathbf q_0\big(E_1'E_2E_3+E_1E_2'E_3+E_1E_2E_3'\big),\qquad E_i'=\boldsymbol\omega_i\tilde B_i'E_i`,
      why: 's34.err2.why',
    },
    { kind: 'p', key: 's34.ends' },
    { kind: 'math', tex: r`\mathbf Q'(0)=(3+\lambda)\,\mathbf q_0\ln\big(\mathbf q_0^{-1}\mathbf q_1\big),\qquad \mathbf Q'(1)=(3+\mu)\,\mathbf q_3\ln\big(\mathbf q_2^{-1}\mathbf q_3\big)` },
    { kind: 'p', key: 's34.span' },
    ...S3_4_FIGURE,
  ],
};
