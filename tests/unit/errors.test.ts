/** The core's errors in the page's language: English from the core, Chinese composed from the error's fields. */
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines, Vec3 } from '../../web/src/core/api';
import { isCurveError, type CurveError } from '../../web/src/core/errors';
import { errorMessage, zhPhrase } from '../../web/src/i18n/errors';
import '../../web/src/i18n/warnings';
import type { S3Api } from '../../web/src/core/s3api';
import { CurveSampler } from '../../web/src/core/sampler';
import { S3CurveSampler } from '../../web/src/core/s3sampler';
import { loadTables, setLang } from '../../web/src/i18n';
import { loadCore, loadS3Core } from './wasm';

// The Chinese tables are a chunk a page loads when it needs them.
beforeAll(() => loadTables('zh'));

let ss: ShapeSplines;
let s3: S3Api;
beforeAll(async () => {
  ss = await loadCore();
  s3 = await loadS3Core();
});
afterEach(() => setLang('en'));

const P: Vec3[] = [
  [0, 0, 0],
  [1, 2, 0],
  [3, 2, 0],
  [4, 0, 0],
];

function thrown(f: () => unknown): CurveError {
  try {
    f();
  } catch (e) {
    if (isCurveError(e)) return e;
    throw e;
  }
  throw new Error('no error was thrown');
}

// Real errors of both halves of the core, one per code the UI can show.
const cases: [string, () => unknown, string[]][] = [
  ['param-out-of-range', () => ss.evaluate({ family: 'lambda_mu', params: [9, 0], points: P }, [0.5]), ['λ = 9', '[-7, 5]', '超出允许范围']],
  ['param-out-of-range', () => ss.evaluate({ family: 'lambda_mu', params: [NaN, 0], points: P }, [0.5]), ['λ = NaN', '不是有限数']],
  ['degree-out-of-range', () => ss.basis('gen_bernstein', 42, [], [0.5]), ['n = 42', '范围']],
  ['not-finite', () => ss.evaluate({ family: 'lambda_mu', params: [0, 0], points: [[0, 0, 0], [1, NaN, 0], [3, 2, 0], [4, 0, 0]] }, [0.5]), ['控制顶点', '第 4 项', '不是有限数']],
  ['wrong-length', () => ss.evaluate({ family: 'lambda_mu', params: [0], points: P }, [0.5]), ['形状参数', '应有 2 个值', '实际为 1 个']],
  ['antipodal', () => s3.slerpPoints([1, 0, 0, 0], [-1, 0, 0, 0], [0.5]), ['第 0 项与第 1 项', '对径']],
  ['zero-norm', () => s3.evaluate({ kind: 'bezier', points: [[1, 0, 0, 0], [0, 0, 0, 0]], lambdas: [0] }, [0.5]), ['第 1 项为零', 'S³']],
];

describe('core errors in the page language', () => {
  for (const [code, call, zh] of cases) {
    it(`${code}: English as the core wrote it, Chinese from its fields (${zh[0]})`, () => {
      const e = thrown(call);
      expect(e.code).toBe(code);
      setLang('en');
      expect(errorMessage(e)).toBe(e.message);
      setLang('zh');
      const m = errorMessage(e);
      expect(m).not.toBe(e.message);
      for (const part of zh) expect(m).toContain(part);
      // Nothing of the English sentence is left but labels and numbers.
      expect(m).not.toMatch(/\b(is|outside|entry|entries|expected|got|antipodal|must|finite|range)\b/);
    });
  }

  it('labels with joints and segments, and unknown phrases left as written', () => {
    expect(zhPhrase('β1 at joint 3')).toBe('β1（第 3 个连接点）');
    expect(zhPhrase('λ (segment 2)')).toBe('λ（第 2 段）');
    expect(zhPhrase('μ (joint 1)')).toBe('μ（第 1 个连接点）');
    expect(zhPhrase('segment 4 λ2')).toBe('第 4 段的 λ2');
    expect(zhPhrase('segments 0–4 λ2')).toBe('第 0–4 段的 λ2');
    expect(zhPhrase('λ (segments 1–3)')).toBe('λ（第 1–3 段）');
    expect(zhPhrase('β1 (joints 0–2)')).toBe('β1（第 0–2 个连接点）');
    expect(zhPhrase('the denominator of g at joint 1')).toBe('g 的分母（第 1 个连接点）');
    expect(zhPhrase('some future phrase')).toBe('some future phrase');
  });

  it('anything else keeps its own message', () => {
    setLang('zh');
    expect(errorMessage(new Error('plain'))).toBe('plain');
    expect(errorMessage('text')).toBe('text');
  });
});

describe('sampler warnings in the page language', () => {
  it('R³: the same warnings in English from the core and in Chinese from its fields', () => {
    const s = new CurveSampler();
    s.setFamily('beta', 3);
    const segs = s.setTopology(8, false);
    s.setPoints(Array.from({ length: 8 }, (_, i): Vec3 => [i, (i % 2) * 2, 0]));
    s.setJointParams(Array.from({ length: s.jointCount }, () => [1, 0]));
    s.setSegmentParams(Array.from({ length: segs }, (_, j) => (j === 1 ? [3, 0.5] : [0, 0])));
    setLang('en');
    s.update(64, 16);
    const en = s.warnings;
    expect(en.length).toBe(1);
    expect(en[0]).toContain('is outside');
    setLang('zh');
    s.setSegmentParams(Array.from({ length: segs }, (_, j) => (j === 1 ? [3, 0.5] : [0, 0]))); // an input change: composed again
    s.update(64, 16);
    const zh = s.warnings;
    expect(zh.length).toBe(1);
    expect(zh[0]).toBe(`λ（第 1 段） = 3 超出 [-3, 1]（基函数在此范围内非负）：曲线可能离开控制多边形的凸包`);
  });

  it('S³: Algorithm 1 names the slerp weight; the cumulative curve its range', () => {
    const pts: [number, number, number, number][] = [[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0, 0.8, 0], [0, 0, 1, 0]];
    const b = new S3CurveSampler();
    b.configure('bezier', 4);
    b.setPoints(pts);
    b.setParams([0.5, 5, 0.25]);
    setLang('en');
    b.update(64);
    const en = b.warnings;
    expect(en.length).toBe(1);
    setLang('zh');
    b.setParams([0.5, 5, 0.25]);
    b.update(65);
    const zh = b.warnings;
    const w = /w2 = (-?[\d.]+) 超出 \[0, 1\]，算法 1 沿大圆外推$/.exec(zh[0]!);
    expect(zh[0]).toMatch(/^λ2 = 5 超出 \[-3, 3\]：其 slerp 权重/);
    expect(w).not.toBeNull();
    expect(en[0]).toContain(`w2 = ${w![1]} leaves [0, 1]`);
    const c = new S3CurveSampler();
    c.configure('cumulative', 4);
    c.setPoints(pts);
    c.setParams([2, 0]);
    c.update(64);
    expect(c.warnings).toEqual(['λ = 2 超出 [-3, 1]（λμ-B 基函数及累积基函数在此范围内非负）']);
  });
});
