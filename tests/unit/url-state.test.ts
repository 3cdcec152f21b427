/**
 * URL state: every field round-trips (through the pages' full path: hash, compressed when
 * long, and back); bad and old links give messages — in English and Chinese — and fall back
 * per field.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { Registry } from '../../web/src/families';
import { PRESETS } from '../../web/src/presets';
import {
  COMB_SCALE,
  MAX_SETS,
  SAMPLES,
  defaultPoints,
  defaultSet,
  defaultState,
  quantize,
  withPreset,
  type ViewState,
} from '../../web/src/state/schema';
import { loadTables, setLang } from '../../web/src/i18n';
import { UrlSync } from '../../web/src/pages/urlSync';
import { COMPRESS_OVER } from '../../web/src/state/link';
import { noticeText } from '../../web/src/state/notice';
import { hashToState as parseLink, stateToHash } from '../../web/src/state/url';
import { rng } from './rng';
import { loadCore } from './wasm';

// The Chinese tables are a chunk a page loads when it needs them.
beforeAll(() => loadTables('zh'));

let registry: Registry;
beforeAll(async () => {
  registry = (await loadCore()).registry;
});

/** The parser with its notices as text in the current language (English unless set). */
function hashToState(hash: string, reg: Registry): { state: ViewState; notices: string[] } {
  const p = parseLink(hash, reg);
  return { state: p.state, notices: p.notices.map(noticeText) };
}

function randomState(r: () => number): ViewState {
  const family = registry.families[Math.floor(r() * registry.families.length)]!;
  const degree = family.minDegree + Math.floor(r() * (family.maxDegree - family.minDegree + 1));
  const q = (lo: number, hi: number): number => quantize(lo + (hi - lo) * r());
  const t = family.topology;
  let closed = false;
  let count = degree + 1;
  if (t.kind === 'spline') {
    closed = t.closable && r() < 0.4;
    // Some long polygons, so that a good share of the links is compressed.
    const k = 1 + Math.floor(r() * (r() < 0.3 ? 40 : 6));
    count = closed ? Math.max(Math.ceil(Math.max(3, t.window) / t.step), k) * t.step : t.window + (k - 1) * t.step;
  }
  const segments = registry.segmentCount(family, degree, count, closed);
  const joints = registry.jointCount(segments, closed);
  const values = (scope: 'global' | 'segment' | 'joint'): number[] => registry.scoped(family, degree, scope).map((s) => q(s.hardMin, s.hardMax));
  const nsets = 1 + Math.floor(r() * MAX_SETS);
  return {
    family: family.id,
    degree,
    points: Array.from({ length: count }, () => [q(-50, 50), q(-50, 50), q(-50, 50)] as [number, number, number]),
    closed,
    sets: Array.from({ length: nsets }, () => ({
      global: values('global'),
      segment: Array.from({ length: segments }, () => values('segment')),
      joint: Array.from({ length: joints }, () => values('joint')),
    })),
    active: Math.floor(r() * nsets),
    segmentSel: Math.floor(r() * segments),
    jointSel: Math.floor(r() * Math.max(1, joints)),
    point: Math.floor(r() * (count + 1)) - 1,
    allAtOnce: r() < 0.5,
    samples: SAMPLES.min + Math.floor(r() * (SAMPLES.max - SAMPLES.min + 1)),
    display: { comb: r() < 0.5, combScale: q(COMB_SCALE.min, COMB_SCALE.max), net: r() < 0.5, plotX: r() < 0.5 ? 't' : 's', ...(r() < 0.5 ? { projector: true } : {}) },
    camera: { position: [q(-20, 20), q(-20, 20), q(5, 20)], target: [q(-1, 1), q(-1, 1), q(-1, 1)] },
  };
}

describe('URL state', () => {
  it('round-trips every field of 1000 random states exactly through the pages\' path (long ones compressed), with no notices', () => {
    const r = rng(42);
    const sync = new UrlSync<ViewState>((h) => parseLink(h, registry), stateToHash);
    let compressed = 0;
    for (let k = 0; k < 1000; k++) {
      const s = randomState(r);
      const hash = sync.hashOf(s);
      const long = stateToHash(s).length > COMPRESS_OVER;
      expect(hash.startsWith('#z=1.'), `state ${k}`).toBe(long);
      if (long) compressed++;
      const parsed = sync.read(hash);
      expect(parsed.notices).toEqual([]);
      expect(parsed.state).toEqual(s);
      // The language field of a Chinese link is not part of the state.
      expect(sync.read(`${hash}&lang=zh`).state).toEqual(s);
    }
    // Both paths are exercised.
    expect(compressed).toBeGreaterThan(100);
    expect(compressed).toBeLessThan(900);
  });

  it('round-trips every preset', () => {
    for (const p of PRESETS) {
      const s = withPreset(registry, defaultState(registry), p.state);
      const back = hashToState(stateToHash(s), registry);
      expect(back.notices).toEqual([]);
      expect(back.state).toEqual(s);
    }
  });

  it('writes a short, readable hash', () => {
    const h = stateToHash(defaultState(registry));
    expect(h).toBe('v=2&family=lambda_mu&n=3&pts=-3,-1,0;-1,1.79,0;1,1.79,0;3,-1,0&g=0,0&samples=256&cam=0,0.5,9.5;0,0.5,0');
  });

  it('an empty hash gives the default state without notices', () => {
    expect(hashToState('', registry)).toEqual({ state: defaultState(registry), notices: [] });
  });

  it('reads version-1 links: p becomes parameter set A, everything else kept', () => {
    const v1 = 'v=1&family=lambda_mu&n=3&p=0.5,-1&pts=-3,0,0;-1,2,0;1,2,0;3,0,0&samples=100&cam=0,0,10;0,0,0';
    const { state, notices } = hashToState(v1, registry);
    expect(notices).toEqual(['This link uses schema version 1; it was upgraded to version 2.']);
    expect(parseLink(v1, registry).notices.map((n) => n.kind)).toEqual(['info']);
    expect(state.sets).toEqual([{ global: [0.5, -1], segment: [[]], joint: [] }]);
    expect(state.points[1]).toEqual([-1, 2, 0]);
    expect(state.samples).toBe(100);
    expect(state.camera).toEqual({ position: [0, 0, 10], target: [0, 0, 0] });
    // Re-written as v2, it reads back identically.
    expect(hashToState(stateToHash(state), registry).state).toEqual(state);
    // A v1 link of the generalized Bernstein family.
    const gb = hashToState('v=1&family=gen_bernstein&n=2&p=1,-1&pts=0,0,0;1,1,0;2,0,0', registry);
    expect(gb.notices).toEqual(['This link uses schema version 1; it was upgraded to version 2.']);
    expect(gb.state.sets[0]!.global).toEqual([1, -1]);
  });

  it('an invalid version-1 link falls back per field with notices, keeps its valid fields, and says it was upgraded', () => {
    const v1 = 'v=1&family=lambda_mu&n=3&p=0.5,zz&pts=-3,0,0;-1,2,0;1,2;3,0,0&samples=100&cam=0,0,10;0,0,0&old=1';
    const { state, notices } = hashToState(v1, registry);
    expect(state.sets[0]!.global).toEqual([0.5, 0]);
    expect(state.points[0]).toEqual([-3, 0, 0]);
    expect(state.points[1]).toEqual([-1, 2, 0]);
    expect(state.points[2]).toEqual(defaultPoints(4)[2]);
    expect(state.points[3]).toEqual([3, 0, 0]);
    expect(state.samples).toBe(100);
    expect(state.camera).toEqual({ position: [0, 0, 10], target: [0, 0, 0] });
    expect(notices).toEqual([
      'This link uses schema version 1; it was upgraded to version 2.',
      'Unknown field "old" in the link was ignored.',
      'Control point P2 = "1,2" is not three numbers; using its default.',
      'μ = "zz" is not a number; using 0.',
    ]);
    const kinds = parseLink(v1, registry).notices.map((n) => n.kind);
    expect(kinds).toEqual(['info', 'warning', 'warning', 'warning']);
  });

  it('notices are composed in the page\'s language: Chinese for a Chinese page, with family names and phrases', () => {
    const link = '#v=2&family=gen_bernstein&n=12&g=1,abc&s=1&foo=1&cam=1,2';
    const en = hashToState(link, registry).notices;
    setLang('zh');
    try {
      const zh = hashToState(link, registry).notices;
      expect(zh.length).toBe(en.length);
      for (const [i, text] of zh.entries()) {
        expect(text, en[i]).toMatch(/[\u3400-\u9fff]/);
        expect(text).not.toBe(en[i]);
        // No English sentence left: at most symbols, field names and quoted user text.
        expect(text.replace(/"[^"]*"/g, '').replace(/Bézier|Bernstein/g, ''), text).not.toMatch(/[A-Za-z]{4,}/);
      }
      expect(zh).toContain('已忽略链接中的未知字段 "foo"。');
      expect(zh.find((x) => x.startsWith('次数 n = 12'))).toContain('广义');
      expect(zh).toContain('形状参数应有 10 个值，实际为 2 个；缺少的值使用默认值。');
      expect(hashToState('v=1&p=1,0', registry).notices).toEqual(['该链接使用第 1 版链接格式；已升级为第 2 版。']);
    } finally {
      setLang('en');
    }
  });

  it('falls back field by field, keeping the valid fields and saying what was wrong', () => {
    const { state, notices } = hashToState(
      '#v=2&family=gen_bernstein&n=4&g=1,abc,2&pts=0,0,0;1,1,1;2,2,2;3,3;4,4,4&samples=5&cam=1,2',
      registry,
    );
    expect(state.family).toBe('gen_bernstein');
    expect(state.degree).toBe(4);
    expect(state.sets[0]!.global).toEqual([1, 0, 2, 0]);
    expect(state.points.length).toBe(5);
    expect(state.points[0]).toEqual([0, 0, 0]);
    expect(state.points[4]).toEqual([4, 4, 4]);
    expect(state.points[3]).toEqual(defaultPoints(5)[3]);
    expect(state.samples).toBe(SAMPLES.min);
    expect(state.camera).toEqual(defaultState(registry).camera);
    expect(notices).toEqual([
      'Control point P3 = "3,3" is not three numbers; using its default.',
      'Expected 4 values for the shape parameters, got 3; missing ones use their defaults.',
      'λ2 = "abc" is not a number; using 0.',
      `samples = 5 is outside [${SAMPLES.min}, ${SAMPLES.max}]; clamped to ${SAMPLES.min}.`,
      'The camera in the link is not two points; using the default view.',
    ]);
  });

  it('clamps out-of-range parameters and degrees with a notice naming the value and range', () => {
    const a = hashToState('#v=2&family=lambda_mu&n=3&g=-100,0.5', registry);
    expect(a.state.sets[0]!.global).toEqual([-7, 0.5]);
    expect(a.notices).toEqual(['λ = -100 is outside the allowed range [-7, 5]; clamped to -7.']);
    const b = hashToState('#v=2&family=gen_bernstein&n=12', registry);
    expect(b.state.degree).toBe(10);
    expect(b.notices[0]).toBe('Degree n = 12 is outside [1, 10] for Generalized Bernstein Bézier; using n = 10.');
  });

  it('refuses a polygon the family cannot use, and closing a family that cannot close', () => {
    const a = hashToState('#v=2&family=lambda_mu&pts=0,0,0;1,1,1', registry);
    expect(a.state.points).toEqual(defaultState(registry).points);
    expect(a.notices).toEqual(['λμ-B cubic Bézier cannot use 2 control points; using the default polygon.']);
    const b = hashToState('#v=2&family=lambda_mu&closed=1', registry);
    expect(b.state.closed).toBe(false);
    expect(b.notices).toEqual(['λμ-B cubic Bézier cannot be closed; the polygon was opened.']);
  });

  it('projector mode: written only when on, read back; a bad value is refused with a notice, the rest kept', () => {
    const on = hashToState('#v=2&family=beta&projector=1', registry).state;
    expect(on.display.projector).toBe(true);
    expect(new URLSearchParams(stateToHash(on)).get('projector')).toBe('1');
    expect(new URLSearchParams(stateToHash({ ...on, display: { ...on.display, projector: false } })).has('projector')).toBe(false);
    const bad = hashToState('#v=2&family=beta&projector=yes&samples=100', registry);
    expect(bad.notices).toEqual(['projector = "yes" should be 0 or 1; using 0.']);
    expect([bad.state.family, bad.state.samples, bad.state.display.projector ?? false]).toEqual(['beta', 100, false]);
  });

  it('overlay sets, display fields and selections are read field by field', () => {
    const { state, notices } = hashToState('#v=2&g=0,0&g1=1,0&g2=3,0&active=7&comb=yes&cs=99&x=q&sel=a', registry);
    expect(state.sets.map((s) => s.global)).toEqual([[0, 0], [1, 0], [3, 0]]);
    expect(state.active).toBe(0);
    expect(state.display).toEqual({ comb: false, combScale: COMB_SCALE.max, net: false, plotX: 't' });
    expect(notices).toEqual([
      'active = "7" is not a parameter set of this link; using set A.',
      'sel = "a" is not a segment and a joint index; using 0,0.',
      'comb = "yes" should be 0 or 1; using 0.',
      `cs = 99 is outside [${COMB_SCALE.min}, ${COMB_SCALE.max}]; clamped to ${COMB_SCALE.max}.`,
      'x = "q" should be t or s; using t.',
    ]);
    // The selected control point: kept, clamped to the polygon, or refused with a notice.
    expect(hashToState('#v=2&g=0,0&pt=2', registry).state.point).toBe(2);
    expect(hashToState('#v=2&g=0,0&pt=99', registry).state.point).toBe(3);
    const bad = hashToState('#v=2&g=0,0&pt=x', registry);
    expect(bad.state.point).toBe(-1);
    expect(bad.notices).toEqual(['pt = "x" is not a control point index; no point is selected.']);
  });

  it('unknown family, unknown fields, NaN and Infinity are refused with notices', () => {
    const { state, notices } = hashToState('#v=2&family=<script>&g=NaN,Infinity&samples=1e999&foo=bar', registry);
    expect(state.family).toBe('lambda_mu');
    expect(state.sets[0]!.global).toEqual([0, 0]);
    expect(state.samples).toBe(SAMPLES.default);
    expect(notices).toContain('Unknown field "foo" in the link was ignored.');
    expect(notices).toContain('Unknown curve family "<script>"; using λμ-B cubic Bézier.');
    expect(notices).toContain('λ = "NaN" is not a number; using 0.');
    expect(notices).toContain('μ = "Infinity" is not a number; using 0.');
  });

  it('reads links without a version or from another version, saying so', () => {
    const good = stateToHash(defaultState(registry)).replace('v=2&', '');
    const a = hashToState(good, registry);
    expect(a.state).toEqual(defaultState(registry));
    expect(a.notices).toEqual(['The link has no version; it was read as version 2.']);
    const b = hashToState(`v=7&${good}`, registry);
    expect(b.state).toEqual(defaultState(registry));
    expect(b.notices).toEqual(['The link is from a newer version (v=7) of Shape Splines; fields this version understands were kept.']);
    const c = hashToState(`v=abc&${good}`, registry);
    expect(c.notices).toEqual(['Unknown link version "abc"; it was read as version 2.']);
    const d = hashToState('p=1,0', registry);
    expect(d.notices).toEqual(['The link has no version; it was read as version 1.', 'This link uses schema version 1; it was upgraded to version 2.']);
    expect(d.state.sets[0]!.global).toEqual([1, 0]);
  });

  it('refuses over-long fields without parsing them', () => {
    const { state, notices } = hashToState(`#v=2&g=${'1,'.repeat(600_000)}1`, registry);
    expect(state.sets[0]!.global).toEqual([0, 0]);
    expect(notices[0]).toMatch(/^Field "g" is too long/);
  });

  it('default sets have one list per segment and joint', () => {
    const f = registry.family('lambda_mu')!;
    expect(defaultSet(registry, f, 3, 4, false)).toEqual({ global: [0, 0], segment: [[]], joint: [] });
  });
});
