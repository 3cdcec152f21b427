/**
 * The Chinese composition of the core's errors and phrases (./errors.ts): part of the Chinese
 * chunk (./zh.ts), which only a Chinese page loads — an English page does not download it.
 */
import type { CurveError } from '../core/errors';

/** The core's phrases for what an array holds (`what`), in Chinese. */
const WHAT_ZH: Record<string, string> = {
  'control points': '控制顶点',
  'control point coordinates': '控制顶点坐标',
  'cumulative curve control points': '累积曲线的控制顶点',
  'spline data points': '样条数据点',
  'spline data points (their tangent construction)': '样条数据点（切向构造）',
  'spline inner Bézier points': '样条的内部 Bézier 点',
  'net points': '控制网格点',
  'elevated control points Q⁰ of Algorithm 1': '算法 1 的升阶控制顶点 Q⁰',
  'slerp end points': 'slerp 的端点',
  'bisect arguments': 'Bisect 的参数',
  'shape parameters': '形状参数',
  'shape parameters λ1..λn': '形状参数 λ1..λn',
  'shape parameters r': '形状参数 r',
  'shape parameters (λ, μ) (one pair per segment)': '形状参数 (λ, μ)（每段一对）',
  'shape parameters (β1, β2) (one pair per joint)': '形状参数 (β1, β2)（每个连接点一对）',
  'segment shape parameters (λ, μ) of a joined chain': '拼接曲线各段的形状参数 (λ, μ)',
  'spline shape parameters (one [λ1, λ2, λ3] per segment)': '样条形状参数（每段一组 [λ1, λ2, λ3]）',
  'spacings Δ': '间距 Δ',
  'parameter values t': '参数值 t',
  'point coordinates (3 per point)': '点坐标（每点 3 个）',
  'quaternion components (4 per point, wxyz)': '四元数分量（每点 4 个，wxyz）',
  quaternions: '四元数',
  samples: '采样点数',
  'samples in all segments': '所有段的采样点数',
  'initial samples': '初始采样点数',
  degree: '次数',
  'derivative order': '导数阶数',
  'derivative order (2 is available for the cumulative curve only)': '导数阶数（2 阶只适用于累积曲线）',
  'spline segment index': '样条段编号',
  'spline joint index': '样条连接点编号',
  'parameter index': '参数编号',
  '4D rotation angle': '四维旋转角',
  'rotation angles (wx, wy, wz, xy, xz, yz)': '旋转角（wx, wy, wz, xy, xz, yz）',
  'projection pole': '投影极点',
};

/** A label or phrase of the core in Chinese: the known phrases, and the core's suffixes
 * for joints and segments (`β1 at joint 3`, `segment 2 λ1`, `λ (segment 2)`, and runs of
 * them: `segments 0–4 λ2`, `λ (segments 0–4)`, `β1 (joints 1–3)`). */
export function zhPhraseOf(text: string): string {
  const known = WHAT_ZH[text];
  if (known) return known;
  let m = /^(.+) at joint (\d+)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)}（第 ${m[2]} 个连接点）`;
  m = /^(.+) of segment (\d+)$/.exec(text) ?? /^(.+) \(segment (\d+)\)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)}（第 ${m[2]} 段）`;
  m = /^(.+) \(joint (\d+)\)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)}（第 ${m[2]} 个连接点）`;
  m = /^(.+) \(segments (\d+)–(\d+)\)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)}（第 ${m[2]}–${m[3]} 段）`;
  m = /^(.+) \(joints (\d+)–(\d+)\)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)}（第 ${m[2]}–${m[3]} 个连接点）`;
  m = /^segment (\d+) (.+)$/.exec(text);
  if (m) return `第 ${m[1]} 段的 ${m[2]}`;
  m = /^segments (\d+)–(\d+) (.+)$/.exec(text);
  if (m) return `第 ${m[1]}–${m[2]} 段的 ${m[3]}`;
  m = /^the denominator of (.+)$/.exec(text);
  if (m) return `${zhPhraseOf(m[1]!)} 的分母`;
  m = /^exactly (\d+)$/.exec(text);
  if (m) return `恰好 ${m[1]} 个`;
  return text;
}

/** The Chinese message of a CurveError from its fields; undefined when a field it needs is missing. */
export function curveErrorZh(e: CurveError): string | undefined {
  const n = (v: number | undefined): string | undefined => (v === undefined ? undefined : String(v));
  const [value, min, max, index, given] = [n(e.value), n(e.min), n(e.max), n(e.index), n(e.given)];
  const what = e.what === undefined ? undefined : zhPhraseOf(e.what);
  const param = e.param === undefined ? undefined : zhPhraseOf(e.param);
  const all = (...xs: (string | undefined)[]): boolean => xs.every((x) => x !== undefined);
  switch (e.code) {
    case 'param-out-of-range':
      if (!all(param, value, min, max)) return undefined;
      return Number.isFinite(e.value) ? `${param} = ${value} 超出允许范围 [${min}, ${max}]` : `${param} = ${value} 不是有限数（允许范围 [${min}, ${max}]）`;
    case 'degree-out-of-range':
      return all(value, min, max, e.family) ? `次数 n = ${value} 超出曲线族 ${e.family} 的范围 [${min}, ${max}]` : undefined;
    case 'wrong-length':
      return all(what, n(e.expected as number), given) ? `${what}：应有 ${e.expected} 个值，实际为 ${given} 个` : undefined;
    case 'not-finite':
      return all(what, index) ? `${what}：第 ${index} 项不是有限数` : undefined;
    case 'point-count':
      return all(e.family, given) && e.expected !== undefined ? `${e.family} 不能使用 ${given} 个控制顶点：需要 ${zhPhraseOf(String(e.expected))}` : undefined;
    case 'not-single':
      return e.family ? `${e.family} 是由若干段组成的样条，不是具有单一基函数的曲线` : undefined;
    case 'not-positive':
      return all(param, value) ? `${param} = ${value} 必须为正数` : undefined;
    case 'zero-denominator':
      return all(what, value) ? `${what} = ${value} 在这些参数下为零：构造中要除以它` : undefined;
    case 'count-out-of-range':
      return all(what, value, min, max) ? `${what} = ${value} 超出范围 [${min}, ${max}]` : undefined;
    case 'zero-norm':
      return all(what, index) ? `${what}：第 ${index} 项为零，在 S³ 上没有方向` : undefined;
    case 'antipodal':
      return all(what, n(e.first), n(e.second)) ? `${what}：第 ${e.first} 项与第 ${e.second} 项在 S³ 上互为对径点，过它们的大圆不确定` : undefined;
    case 'unknown-family':
      return e.id !== undefined ? `未知的曲线族 “${e.id}”` : undefined;
    default:
      return undefined;
  }
}
