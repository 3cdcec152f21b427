/** Section 3.2 — G¹ joining on S³ (Theorem 1) and spline interpolation. */
import type { Block, SectionSpec } from './types';
import { tex as r } from './util';

/** The S³ figure of this section: the thesis's Example 3, and orientation keyframes for the body. */
const S3_2_FIGURE: Block[] = [
  {
    kind: 'figure',
    figure: {
      space: 's3',
      id: 'fig-3-2',
      caption: 's32.fig.caption',
      choices: [
        { id: 'ex3', label: 's32.fig.ex3', preset: 'ex3' },
        { id: 'keyframes', label: 's32.fig.keyframes', preset: 'keyframes' },
      ],
      controls: ['lambda1', 'lambda2', 'lambda3', 'segment', 'all', 'active', 's', 'proj', 'play', 't'],
      plots: ['omega'],
      body: true,
    },
  },
];

export const S3_2: SectionSpec = {
  id: 's3-2',
  number: '3.2',
  title: 's32.title',
  blocks: [
    { kind: 'p', key: 's32.intro' },
    { kind: 'h3', key: 's32.thm.title' },
    { kind: 'p', key: 's32.thm.p' },
    {
      kind: 'math',
      tex: r`\mathbf Q_0=\mathbf P_3=\mathbf Q_1\big(\mathbf Q_1^{-1}\mathbf P_2\big)^{s} = \operatorname{Slerp}(\mathbf Q_1,\mathbf P_2,s),\qquad s=\frac{\mu(3+\lambda_3^{P})}{\mu(3+\lambda_3^{P})+3+\lambda_1^{Q}}`,
    },
    { kind: 'p', key: 's32.thm.meaning' },
    { kind: 'math', tex: r`\widehat{\mathbf P_2\mathbf P_3} : \widehat{\mathbf P_3\mathbf Q_1} = (3+\lambda_1^{Q}) : \mu\,(3+\lambda_3^{P})` },
    { kind: 'note', key: 's32.thm.note' },
    { kind: 'h3', key: 's32.spline.title' },
    { kind: 'p', key: 's32.spline.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} &\operatorname{Double}(\mathbf p,\mathbf q)=2(\mathbf p\cdot\mathbf q)\,\mathbf q-\mathbf p,\qquad \operatorname{Bisect}(\mathbf p,\mathbf q)=\frac{\mathbf p+\mathbf q}{\|\mathbf p+\mathbf q\|},\\ &\mathbf v_i=\operatorname{Bisect}\big(\operatorname{Double}(\mathbf q_{i-1},\mathbf q_i),\ \mathbf q_{i+1}\big),\qquad \boldsymbol\omega_i=\operatorname{Double}(\mathbf v_i,\mathbf q_i)=2(\mathbf v_i\cdot\mathbf q_i)\,\mathbf q_i-\mathbf v_i,\\ &\T{tex.segment}\ i:\ \big[\mathbf q_i,\ \mathbf v_i,\ \boldsymbol\omega_{i+1},\ \mathbf q_{i+1}\big],\ \ (\lambda_1^{(i)},\lambda_2^{(i)},\lambda_3^{(i)}),\qquad \mathbf q_{-1}=\mathbf q_0,\ \ \mathbf q_{m+1}=\mathbf q_m. \end{aligned}`,
    },
    { kind: 'p', key: 's32.spline.roles' },
    { kind: 'p', key: 's32.spline.g1' },
    { kind: 'math', tex: r`\mu_i=\frac{3+\lambda_1^{(i)}}{3+\lambda_3^{(i-1)}}` },
    { kind: 'note', key: 's32.mu.note' },
    { kind: 'p', key: 's32.spline.knots' },
    { kind: 'math', tex: r`t_0=0,\qquad t_{i+1}=t_i+\|\mathbf q_{i+1}-\mathbf q_i\|,\qquad \tau=\frac{u-t_i}{t_{i+1}-t_i}` },
    { kind: 'p', key: 's32.spline.scale' },
    { kind: 'math', tex: r`\mathbf v_i\leftarrow\operatorname{Slerp}(\mathbf q_i,\mathbf v_i,s),\qquad \boldsymbol\omega_i\leftarrow\operatorname{Slerp}(\mathbf q_i,\boldsymbol\omega_i,s)` },
    { kind: 'note', key: 's32.spline.shoemake' },
    { kind: 'p', key: 's32.example' },
    ...S3_2_FIGURE,
  ],
};
