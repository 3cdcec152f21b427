/**
 * The samplers' warnings for parameters outside their non-negativity range, in the page's
 * language. The core writes them in English (`warnings()`); for Chinese they are composed here
 * from what the core reports of each (`warningLabels()`, `warningValues()`), so that a
 * Chinese page says everything in Chinese. The samplers (`web/src/core`) know no language:
 * a page hands them these functions (`setWarningText`).
 */
import { setWarningText, type WarningSource } from '../core/warningSource';
import { zhPhrase } from './errors';
import { lang } from './index';

/** R³ (registry families): value outside the range where the basis is non-negative. */
export function r3Warnings(s: WarningSource): string[] {
  if (s.warningCount() === 0) return [];
  if (lang() !== 'zh') return s.warnings();
  const v = s.warningValues();
  return s.warningLabels().map((label, k) => `${zhPhrase(label)} = ${v[3 * k]} 超出 [${v[3 * k + 1]}, ${v[3 * k + 2]}]（基函数在此范围内非负）：曲线可能离开控制多边形的凸包`);
}

/** S³: the slerp weight of Algorithm 1 that leaves [0, 1], or the cumulative curve's range. */
export function s3Warnings(s: WarningSource): string[] {
  if (s.warningCount() === 0) return [];
  if (lang() !== 'zh') return s.warnings();
  const v = s.warningValues();
  return s.warningLabels().map((label, k) => {
    const [value, min, max, i, w] = [v[5 * k], v[5 * k + 1], v[5 * k + 2], v[5 * k + 3]!, v[5 * k + 4]];
    const head = `${zhPhrase(label)} = ${value} 超出 [${min}, ${max}]`;
    return Number.isNaN(i) ? `${head}（λμ-B 基函数及累积基函数在此范围内非负）` : `${head}：其 slerp 权重 w${i} = ${w} 超出 [0, 1]，算法 1 沿大圆外推`;
  });
}

setWarningText(r3Warnings, s3Warnings);
