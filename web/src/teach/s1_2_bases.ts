/** Section 1.2 — the other bases with shape parameters: Wu b/u, Wu–Xia, Liu–Tan, Xu–Wang. */
import type { Vec3 } from '../core/api';
import type { PresetState } from '../presets';
import type { SectionSpec } from './types';
import { preset, tex as r } from './util';

/** Five control points (degree-4 families), symmetric so that symmetric bases look symmetric. */
const FIVE: Vec3[] = [
  [-3, -1, 0],
  [-2.2, 2, 0],
  [0, 2.8, 0],
  [2.2, 2, 0],
  [3, -1, 0],
];

/** Seven control points for the B-spline-like families (one λ per segment). */
const SEVEN: Vec3[] = [
  [-4, -1, 0],
  [-3, 2, 0],
  [-1, 2.5, 0],
  [0.5, 0, 0],
  [2, -1.5, 0],
  [3.5, 1, 0],
  [5, 2, 0],
];

const single = (family: string, degree: number, globals: number[][]): PresetState => ({
  family,
  degree,
  points: FIVE,
  sets: globals.map((g) => ({ global: g })),
});

/** One λ for every segment (the lists are completed from the last entry). */
const perSegment = (family: string, degree: number, lambdas: number[]): PresetState => ({
  family,
  degree,
  points: SEVEN,
  sets: lambdas.map((l) => ({ segment: [[l]] })),
});

export const S1_2: SectionSpec = {
  id: 's1-2',
  number: '1.2',
  title: 's12.title',
  blocks: [
    { kind: 'p', key: 's12.intro' },

    { kind: 'h3', key: 's12.wu.title', id: 's1-2-1' },
    { kind: 'p', key: 's12.wu.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} b_0 &= (1-\lambda t)(1-t)^4 & u_0 &= (1-\lambda t)(1-t)^4\\ b_1 &= (4+\lambda-2\lambda t)(1-t)^3t & u_1 &= (4+\lambda)(1-t)^3t\\ b_2 &= (6+\lambda)(1-t)^2t^2 & u_2 &= (6-\lambda)(1-t)^2t^2\\ b_3 &= (4-\lambda+2\lambda t)(1-t)t^3 & u_3 &= (4+\lambda)(1-t)t^3\\ b_4 &= (1-\lambda+\lambda t)t^4 & u_4 &= (1-\lambda+\lambda t)t^4 \end{aligned}`,
    },
    { kind: 'p', key: 's12.wu.props' },
    {
      kind: 'erratum',
      id: 'wu-range',
      title: 's12.wu.err.title',
      printed: r`\T{tex.type1}\ \ \lambda\in\mathbb R`,
      corrected: r`-4 \le \lambda \le 1 \quad(\T{tex.bothSharp})`,
      why: 's12.wu.err.why',
    },
    { kind: 'note', key: 's12.wu.note' },

    { kind: 'h3', key: 's12.wx.title', id: 's1-2-2' },
    { kind: 'p', key: 's12.wx.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} b_i(t) &= B_{i,2m}(t)\Big[1+\frac{\lambda_i(1-t)}{2m+1-i}-\frac{\lambda_{i+1}t}{i+1}\Big],\\ b_{2m-i}(t) &= B_{2m-i,2m}(t)\Big[1+\frac{\mu_i t}{2m+1-i}-\frac{\mu_{i+1}(1-t)}{i+1}\Big], \qquad i=0,\dots,m-1,\\ b_m(t) &= B_{m,2m}(t)\Big[1+\frac{\lambda_m(1-t)}{m+1}+\frac{\mu_m t}{m+1}\Big], \qquad \lambda_0=\mu_0=0. \end{aligned}`,
    },
    { kind: 'p', key: 's12.wx.range' },
    {
      kind: 'erratum',
      id: 'wu-xia-middle',
      title: 's12.wx.err1.title',
      printed: r`b_m(t) = B_{m,2m}(t)\Big[1+\frac{\lambda_m(1-t)}{m+1}-\frac{\mu_m t}{m+1}\Big]`,
      corrected: r`b_m(t) = B_{m,2m}(t)\Big[1+\frac{\lambda_m(1-t)}{m+1}+\frac{\mu_m t}{m+1}\Big]`,
      why: 's12.wx.err1.why',
    },
    {
      kind: 'erratum',
      id: 'wu-xia-odd',
      title: 's12.wx.err2.title',
      printed: r`n = 2m+1:\quad i = 0,1,\dots,m+1`,
      corrected: r`n = 2m+1:\quad i = 0,1,\dots,m, \qquad \lambda_{m+1} = -\mu_{m+1}`,
      why: 's12.wx.err2.why',
    },

    { kind: 'h3', key: 's12.lt.title', id: 's1-2-3' },
    { kind: 'p', key: 's12.lt.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} &\T{tex.cubic} & b_0 &= \tfrac12(1-\lambda u)(1-u)^2, & b_2 &= \tfrac12\big[1-\lambda(1-u)\big]u^2,\\ && b_1 &= \tfrac12\big[1+(2+\lambda)u(1-u)\big],\\[0.4em] &\T{tex.quartic} & b_0 &= \tfrac12(1-\lambda u)(1-u)^3, & b_2 &= \tfrac12(1-\lambda+\lambda u)u^3,\\ && b_1 &= \tfrac12\big[1+\big(3+\lambda-2\lambda u(1-u)\big)u(1-u)\big]. \end{aligned}`,
    },
    { kind: 'p', key: 's12.lt.segments' },
    {
      kind: 'erratum',
      id: 'liu-tan-quartic',
      title: 's12.lt.err1.title',
      printed: r`b_1^4(u) = \tfrac12\big[1+(3+\lambda-2\lambda u^2)\,u(1-u)\big]`,
      corrected: r`b_1^4(u) = \tfrac12\big[1+\big(3+\lambda-2\lambda u(1-u)\big)\,u(1-u)\big]`,
      why: 's12.lt.err1.why',
    },
    {
      kind: 'erratum',
      id: 'liu-tan-range',
      title: 's12.lt.err2.title',
      printed: r`-2\le\lambda\le 1`,
      corrected: r`\T{tex.cubic}\ -6\le\lambda\le 1, \qquad \T{tex.quartic}\ -7-2\sqrt{10}\,(\approx -13.3246)\le\lambda\le 1`,
      why: 's12.lt.err2.why',
    },

    { kind: 'h3', key: 's12.xw.title', id: 's1-2-4' },
    { kind: 'p', key: 's12.xw.p' },
    {
      kind: 'math',
      tex: r`\begin{aligned} b_0^3 &= \tfrac16(1-\lambda t)(1-t)^2, & b_3^3 &= \tfrac16\big[1-\lambda(1-t)\big]t^2,\\ b_1^3 &= \tfrac16\big[4-(7-\lambda)t^2+(4-\lambda)t^3\big],\\ b_2^3 &= \tfrac16\big[1+(2+\lambda)t+(5-2\lambda)t^2-(4-\lambda)t^3\big],\\[0.4em] b_0^4 &= \tfrac16(1-\lambda t)(1-t)^3, & b_3^4 &= \tfrac16\big[1-\lambda(1-t)\big]t^3,\\ b_1^4 &= \tfrac16\big[4-6t^2+(3+\lambda)t^3-\lambda t^4\big],\\ b_2^4 &= \tfrac16\big[1+(3+\lambda)t+3(1-\lambda)t^2-3(1-\lambda)t^3-\lambda t^4\big]. \end{aligned}`,
    },
    { kind: 'p', key: 's12.xw.props' },
    {
      kind: 'erratum',
      id: 'xu-wang-b0',
      title: 's12.xw.err1.title',
      printed: r`b_0^3(t) = \tfrac16(1-\lambda)(1-t)^2`,
      corrected: r`b_0^3(t) = \tfrac16(1-\lambda t)(1-t)^2`,
      why: 's12.xw.err1.why',
    },
    {
      kind: 'erratum',
      id: 'xu-wang-range',
      title: 's12.xw.err2.title',
      printed: r`-2\le\lambda\le 1`,
      corrected: r`\T{tex.cubic}\ -2-6\sqrt3\cos\tfrac{\pi}{18}\,(\approx-12.2344)\le\lambda\le1, \qquad \T{tex.quartic}\ -16.2720\le\lambda\le 1`,
      why: 's12.xw.err2.why',
    },
    {
      kind: 'figure',
      figure: {
        space: 'r3',
        id: 'fig-1-2',
        caption: 's12.fig.caption',
        choices: [
          { id: 'wu_b', label: 's12.fig.wu_b', preset: single('wu_b', 4, [[1], [0], [-4]]) },
          { id: 'wu_u', label: 's12.fig.wu_u', preset: single('wu_u', 4, [[1], [0], [-4]]) },
          { id: 'wu_xia', label: 's12.fig.wu_xia', preset: single('wu_xia', 4, [[1, 2, 0, 0], [0, 0, 0, 0]]) },
          { id: 'liu_tan_cubic', label: 's12.fig.liu_tan_cubic', preset: perSegment('liu_tan_cubic', 3, [0, -4]) },
          { id: 'liu_tan_quartic', label: 's12.fig.liu_tan_quartic', preset: perSegment('liu_tan_quartic', 4, [-10, 0]) },
          { id: 'xu_wang_cubic', label: 's12.fig.xu_wang_cubic', preset: preset('xu-wang') },
          { id: 'xu_wang_quartic', label: 's12.fig.xu_wang_quartic', preset: perSegment('xu_wang_quartic', 4, [-8, 0]) },
        ],
        controls: ['lambda', 'lambda1', 'lambda2', 'mu1', 'mu2', 'active'],
        plots: ['basis'],
      },
    },
  ],
};
