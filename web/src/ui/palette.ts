/** Colours: control point P_i and basis function b_i share colour i (Okabe–Ito + extensions, colour-blind safe first). */
export const SERIES = [
  '#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00', '#56b4e9',
  '#8c6d31', '#7b4ea3', '#2f8f8f', '#b8860b', '#c0392b',
] as const;

export const seriesColor = (i: number): string => SERIES[i % SERIES.length]!;

export const CURVE_COLOR = '#d62828';
export const POLYGON_COLOR = '#6b7280';

/** Curve colours of parameter sets A–D (set A is CURVE_COLOR). */
export const SET_COLORS = ['#d62828', '#1d4ed8', '#059669', '#7c3aed'] as const;
export const NET_COLOR = '#60a5fa';
export const COMB_COLOR = '#f59e0b';
