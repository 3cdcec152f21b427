/** Section 3.1 — the generalized Bernstein basis (3.1.1) and the spherical Bézier curve, Algorithm 1 (3.1.2). */
import type { Block, SectionSpec } from './types';
import { preset, tex as r } from './util';

/** The S³ figure of this section (Algorithm 1 on the thesis's Examples 1 and 2). */
const S3_1_FIGURE: Block[] = [
  {
    kind: 'figure',
    figure: {
      space: 's3',
      id: 'fig-3-1-2',
      caption: 's31.fig.caption',
      choices: [
        { id: 'ex1-text', label: 's31.fig.ex1text', preset: 'ex1-text' },
        { id: 'ex1-caption', label: 's31.fig.ex1caption', preset: 'ex1-caption' },
        { id: 'ex2-text', label: 's31.fig.ex2text', preset: 'ex2-text' },
        { id: 'ex2-caption', label: 's31.fig.ex2caption', preset: 'ex2-caption' },
      ],
      controls: ['lambda1', 'lambda2', 'lambda3', 'active', 'proj', 'poly', 'net'],
      plots: [],
      body: false,
    },
  },
];

export const S3_1: SectionSpec = {
  id: 's3-1',
  number: '3.1',
  title: 's31.title',
  blocks: [
    { kind: 'p', key: 's31.intro' },

    { kind: 'h3', key: 's31.gb.title', id: 's3-1-1' },
    { kind: 'p', key: 's31.gb.p' },
    {
      kind: 'math',
      tag: '3-1',
      tex: r`\begin{aligned} B_0^n(t) &= (1-t)^n(1-\lambda_1 t),\\ B_i^n(t) &= t^i(1-t)^{n-i}\big(C_n^i+\lambda_i-\lambda_i t-\lambda_{i+1}t\big), & 1&\le i\le m-1,\\ B_m^n(t) &= t^m(1-t)^{n-m}\big(C_n^m+\lambda_m-\lambda_m t+\lambda_{m+1}t\big), & m&=\lceil n/2\rceil,\\ B_i^n(t) &= t^i(1-t)^{n-i}\big(C_n^i-\lambda_i+\lambda_i t+\lambda_{i+1}t\big), & m+1&\le i\le n-1,\\ B_n^n(t) &= t^n(1-\lambda_n+\lambda_n t). \end{aligned}`,
    },
    {
      kind: 'erratum',
      id: 'gb-middle',
      title: 's31.gb.err1.title',
      printed: r`B_{\lceil n/2\rceil}^n(t) = t^{\lceil n/2\rceil}(1-t)^{n-\lceil n/2\rceil}\big(C_n^{\lceil n/2\rceil}+\lambda_{\lceil n/2\rceil}-\lambda_{\lceil n/2\rceil}t-\lambda_{\lceil n/2\rceil}t\big)`,
      corrected: r`B_m^n(t) = t^m(1-t)^{n-m}\big(C_n^m+\lambda_m-\lambda_m t+\lambda_{m+1}t\big)`,
      why: 's31.gb.err1.why',
    },
    { kind: 'p', key: 's31.gb.range' },
    { kind: 'math', tex: r`\begin{gathered} \lambda_i\in\big[-C_n^i,\ C_n^{i-1}\big]\ \ (i\le m),\qquad \lambda_i\in\big[-C_n^{i-1},\ C_n^i\big]\ \ (i>m);\\ n=3:\ \ (\lambda_1,\lambda_2,\lambda_3)\in[-3,1]\times[-3,3]\times[-3,1] \end{gathered}` },
    { kind: 'p', key: 's31.gb.n3' },
    {
      kind: 'math',
      tag: '3-5',
      tex: r`\begin{aligned} B_0^3 &= (1-t)^3(1-\lambda_1 t), & B_1^3 &= t(1-t)^2(3+\lambda_1-\lambda_1 t-\lambda_2 t),\\ B_2^3 &= t^2(1-t)(3+\lambda_2-\lambda_2 t+\lambda_3 t), & B_3^3 &= t^3(1-\lambda_3+\lambda_3 t). \end{aligned}`,
    },
    { kind: 'p', key: 's31.gb.elevation' },
    {
      kind: 'math',
      tex: r`\begin{gathered} \sum_{i=0}^{n}\mathbf P_i B_i^n(t) = \sum_{k=0}^{n+1}\mathbf Q_k\,C_{n+1}^k\,t^k(1-t)^{n+1-k},\qquad \mathbf Q_0=\mathbf P_0,\ \ \mathbf Q_{n+1}=\mathbf P_n,\\ \mathbf Q_k = (1-w_k)\mathbf P_{k-1}+w_k\mathbf P_k,\qquad w_k = \frac{C_n^k+s_k\lambda_k}{C_{n+1}^k},\qquad s_k=\begin{cases}+1,&k\le m,\\-1,&k>m.\end{cases} \end{gathered}`,
    },
    { kind: 'math', tex: r`\begin{aligned} n=3:\quad \mathbf Q_0&=\mathbf P_0, & \mathbf Q_1&=\tfrac{1-\lambda_1}{4}\mathbf P_0+\tfrac{3+\lambda_1}{4}\mathbf P_1, & \mathbf Q_2&=\tfrac{3-\lambda_2}{6}\mathbf P_1+\tfrac{3+\lambda_2}{6}\mathbf P_2,\\ \mathbf Q_4&=\mathbf P_3, & \mathbf Q_3&=\tfrac{3+\lambda_3}{4}\mathbf P_2+\tfrac{1-\lambda_3}{4}\mathbf P_3. \end{aligned}` },
    {
      kind: 'erratum',
      id: 'gb-quartic-display',
      title: 's31.gb.err2.title',
      printed: r`\mathbf P(t) = \mathbf Q_0t^4+4\mathbf Q_1t(1-t)^3+6\mathbf Q_2t^2(1-t)^2+4\mathbf Q_3t^3(1-t)+\mathbf Q_4(1-t)^4`,
      corrected: r`\mathbf P(t) = \mathbf Q_0(1-t)^4+4\mathbf Q_1t(1-t)^3+6\mathbf Q_2t^2(1-t)^2+4\mathbf Q_3t^3(1-t)+\mathbf Q_4t^4`,
      why: 's31.gb.err2.why',
    },
    { kind: 'p', key: 's31.gb.symmetry' },
    {
      kind: 'figure',
      figure: {
        space: 'r3',
        id: 'fig-3-1-1',
        caption: 's31.gb.fig.caption',
        choices: [
          { id: 'n3', label: 's31.gb.fig.n3', preset: preset('gb-3') },
          { id: 'n5', label: 's31.gb.fig.n5', preset: preset('gb-5') },
        ],
        controls: ['degree', 'lambda1', 'lambda2', 'lambda3', 'lambda4', 'lambda5', 'lambda6', 'lambda7', 'lambda8', 'lambda9', 'lambda10', 'active'],
        plots: ['basis'],
      },
    },

    { kind: 'h3', key: 's31.sb.title', id: 's3-1-2' },
    { kind: 'p', key: 's31.sb.quat' },
    { kind: 'p', key: 's31.sb.slerp' },
    {
      kind: 'math',
      tag: '3-3, 3-4',
      tex: r`\begin{aligned} \operatorname{Slerp}(\mathbf Q_1,\mathbf Q_2,t) &= \frac{\sin\big((1-t)\theta\big)}{\sin\theta}\,\mathbf Q_1+\frac{\sin(t\theta)}{\sin\theta}\,\mathbf Q_2\\ &= \mathbf Q_1\big(\mathbf Q_1^{-1}\mathbf Q_2\big)^t = \big(\mathbf Q_1\mathbf Q_2^{-1}\big)^{1-t}\mathbf Q_2 \end{aligned}`,
    },
    {
      kind: 'erratum',
      id: 'slerp-print',
      title: 's31.sb.err1.title',
      printed: r`\frac{\sin(1-t)\theta}{\sin\theta}\mathbf Q_1+\frac{\sin\theta}{\sin\theta}\mathbf Q_2\ \ \text{(3-3)},\qquad (\mathbf Q_1\mathbf Q_2)^{1-t}\mathbf Q_2\ \ \text{(3-4)}`,
      corrected: r`\frac{\sin\big((1-t)\theta\big)}{\sin\theta}\mathbf Q_1+\frac{\sin(t\theta)}{\sin\theta}\mathbf Q_2,\qquad \big(\mathbf Q_1\mathbf Q_2^{-1}\big)^{1-t}\mathbf Q_2`,
      why: 's31.sb.err1.why',
    },
    { kind: 'p', key: 's31.sb.algo' },
    {
      kind: 'math',
      tex: r`\begin{aligned} &\mathbf Q^0_0=\mathbf P_0,\qquad \mathbf Q^0_k=\operatorname{Slerp}(\mathbf P_{k-1},\mathbf P_k,w_k)\ \ (k=1,\dots,n),\qquad \mathbf Q^0_{n+1}=\mathbf P_n,\\ &\mathbf Q^{r+1}_j=\operatorname{Slerp}\big(\mathbf Q^r_j,\mathbf Q^r_{j+1},t\big),\qquad \mathbf q(t)=\mathbf Q^{n+1}_0;\qquad n=3:\ w=\Big(\tfrac{3+\lambda_1}{4},\tfrac{3+\lambda_2}{6},\tfrac{1-\lambda_3}{4}\Big). \end{aligned}`,
    },
    {
      kind: 'erratum',
      id: 'algo1-last-point',
      title: 's31.sb.err2.title',
      printed: r`\mathbf Q^0_0,\ \mathbf Q^0_1,\ \mathbf Q^0_2,\ \mathbf Q^0_3`,
      corrected: r`\mathbf Q^0_0,\ \mathbf Q^0_1,\ \mathbf Q^0_2,\ \mathbf Q^0_3,\ \mathbf Q^0_4=\mathbf P_3`,
      why: 's31.sb.err2.why',
    },
    {
      kind: 'erratum',
      id: 'algo1-nested',
      title: 's31.sb.err3.title',
      printed: r`\mathbf Q_{1,0}(t)=\mathbf P_0(\mathbf P_0^{-1}\mathbf P_1)^{\frac{3+\lambda_1}{4}},\qquad \mathbf Q_{1,2}(t)=\dots\big[(\mathbf P_1^{-1}\mathbf P_2)^{\frac{3-2\lambda_2}{6}}\dots\big]^t`,
      corrected: r`\mathbf Q_{1,0}(t)=\mathbf P_0(\mathbf P_0^{-1}\mathbf P_1)^{\frac{(3+\lambda_1)t}{4}},\qquad \mathbf Q_{1,2}(t)=\dots\big[(\mathbf P_1^{-1}\mathbf P_2)^{\frac{3-\lambda_2}{6}}\dots\big]^t`,
      why: 's31.sb.err3.why',
    },
    { kind: 'p', key: 's31.sb.props' },
    {
      kind: 'math',
      tag: '3-8, 3-9',
      tex: r`\mathbf q'(0)=(n+\lambda_1)\,\mathbf P_0\ln\big(\mathbf P_0^{-1}\mathbf P_1\big),\qquad \mathbf q'(1)=(n+\lambda_n)\,\mathbf P_n\ln\big(\mathbf P_{n-1}^{-1}\mathbf P_n\big)`,
    },
    { kind: 'note', key: 's31.sb.n1' },
    { kind: 'note', key: 's31.sb.shoemake' },
    { kind: 'p', key: 's31.sb.examples' },
    {
      kind: 'erratum',
      id: 'examples-captions',
      title: 's31.sb.err4.title',
      printed: r`\begin{aligned} \text{1B:}&\ \ \T{tex.inText}\ (-1,\,2,\,1.6), & &\T{tex.inCaption}\ (-1.2,\,-1,\,6);\\ \text{2B:}&\ \ \T{tex.inText}\ (1,\,-2,\,1), & &\T{tex.inCaption}\ (1,\,-2,\,-1) \end{aligned}`,
      corrected: r`\text{1B}\in\{(-1,\,2,\,1.6),\ (-1.2,\,-1,\,6)\},\qquad \text{2B}\in\{(1,\,-2,\,1),\ (1,\,-2,\,-1)\}`,
      why: 's31.sb.err4.why',
    },
    ...S3_1_FIGURE,
  ],
};
