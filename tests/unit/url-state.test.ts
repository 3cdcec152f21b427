/** URL state: every field round-trips; bad and old links give messages and fall back per field. */
import { beforeAll, describe, expect, it } from 'vitest';
import type { Registry } from '../../web/src/families';
import { PRESETS } from '../../web/src/presets';
import { SAMPLES, defaultPoints, defaultState, quantize, type ViewState } from '../../web/src/state/schema';
import { hashToState, stateToHash } from '../../web/src/state/url';
import { loadCore } from './wasm';

let registry: Registry;
beforeAll(async () => {
  registry = (await loadCore()).registry;
});

/** A deterministic pseudo-random generator (mulberry32). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomState(r: () => number): ViewState {
  const family = registry.families[Math.floor(r() * registry.families.length)]!;
  const degree = family.minDegree + Math.floor(r() * (family.maxDegree - family.minDegree + 1));
  const specs = registry.params(family, degree);
  const q = (lo: number, hi: number): number => quantize(lo + (hi - lo) * r());
  return {
    family: family.id,
    degree,
    params: specs.map((s) => q(s.hardMin, s.hardMax)),
    points: Array.from({ length: degree + 1 }, () => [q(-50, 50), q(-50, 50), q(-50, 50)] as [number, number, number]),
    samples: SAMPLES.min + Math.floor(r() * (SAMPLES.max - SAMPLES.min + 1)),
    camera: { position: [q(-20, 20), q(-20, 20), q(5, 20)], target: [q(-1, 1), q(-1, 1), q(-1, 1)] },
  };
}

describe('URL state', () => {
  it('round-trips every field of 1000 random states exactly, with no notices', () => {
    const r = rng(42);
    for (let k = 0; k < 1000; k++) {
      const s = randomState(r);
      const parsed = hashToState(`#${stateToHash(s)}`, registry);
      expect(parsed.notices).toEqual([]);
      expect(parsed.state).toEqual(s);
    }
  });

  it('round-trips every preset', () => {
    for (const p of PRESETS) {
      const s = { ...defaultState(registry), ...structuredClone(p.state) };
      expect(hashToState(stateToHash(s), registry).state).toEqual(s);
    }
  });

  it('writes a short, readable hash', () => {
    const h = stateToHash(defaultState(registry));
    expect(h).toBe('v=1&family=lambda_mu&n=3&p=0,0&pts=-3,-1,0;-1,1.79,0;1,1.79,0;3,-1,0&samples=256&cam=0,0.5,9.5;0,0.5,0');
  });

  it('an empty hash gives the default state without notices', () => {
    expect(hashToState('', registry)).toEqual({ state: defaultState(registry), notices: [] });
  });

  it('falls back field by field, keeping the valid fields and saying what was wrong', () => {
    const { state, notices } = hashToState(
      '#v=1&family=gen_bernstein&n=4&p=1,abc,2&pts=0,0,0;1,1,1;2,2,2;3,3;4,4,4&samples=5&cam=1,2',
      registry,
    );
    expect(state.family).toBe('gen_bernstein');
    expect(state.degree).toBe(4);
    expect(state.params).toEqual([1, 0, 2, 0]);
    expect(state.points.length).toBe(5);
    expect(state.points[0]).toEqual([0, 0, 0]);
    expect(state.points[4]).toEqual([4, 4, 4]);
    expect(state.points[3]).toEqual(defaultPoints(5)[3]);
    expect(state.samples).toBe(SAMPLES.min);
    expect(state.camera).toEqual(defaultState(registry).camera);
    expect(notices).toEqual([
      'Expected 4 shape parameters for Generalized Bernstein Bézier (n = 4), got 3; missing ones use their defaults.',
      'λ2 = "abc" is not a number; using 0.',
      'Control point P3 = "3,3" is not three numbers; using its default.',
      `samples = 5 is outside [${SAMPLES.min}, ${SAMPLES.max}]; clamped to ${SAMPLES.min}.`,
      'The camera in the link is not two points; using the default view.',
    ]);
  });

  it('clamps out-of-range parameters and degrees with a notice naming the value and range', () => {
    const a = hashToState('#v=1&family=lambda_mu&n=3&p=-100,0.5', registry);
    expect(a.state.params).toEqual([-7, 0.5]);
    expect(a.notices).toEqual(['λ = -100 is outside the allowed range [-7, 5]; clamped to -7.']);
    const b = hashToState('#v=1&family=gen_bernstein&n=12', registry);
    expect(b.state.degree).toBe(10);
    expect(b.notices[0]).toBe('Degree n = 12 is outside [1, 10] for Generalized Bernstein Bézier; using n = 10.');
  });

  it('unknown family, unknown fields, NaN and Infinity are refused with notices', () => {
    const { state, notices } = hashToState('#v=1&family=<script>&p=NaN,Infinity&samples=1e999&foo=bar', registry);
    expect(state.family).toBe('lambda_mu');
    expect(state.params).toEqual([0, 0]);
    expect(state.samples).toBe(SAMPLES.default);
    expect(notices).toContain('Unknown field "foo" in the link was ignored.');
    expect(notices).toContain('Unknown curve family "<script>"; using λμ-B cubic Bézier.');
    expect(notices).toContain('λ = "NaN" is not a number; using 0.');
    expect(notices).toContain('μ = "Infinity" is not a number; using 0.');
  });

  it('reads links without a version or from another version, saying so', () => {
    const good = stateToHash(defaultState(registry)).replace('v=1&', '');
    const a = hashToState(good, registry);
    expect(a.state).toEqual(defaultState(registry));
    expect(a.notices).toEqual(['The link has no version; it was read as version 1.']);
    const b = hashToState(`v=7&${good}`, registry);
    expect(b.state).toEqual(defaultState(registry));
    expect(b.notices).toEqual([
      'The link is from a newer version (v=7) of Shape Splines; fields this version understands were kept.',
    ]);
    const c = hashToState(`v=abc&${good}`, registry);
    expect(c.notices).toEqual(['Unknown link version "abc"; it was read as version 1.']);
  });

  it('refuses over-long fields without parsing them', () => {
    const { state, notices } = hashToState(`#v=1&p=${'1,'.repeat(5000)}1`, registry);
    expect(state.params).toEqual([0, 0]);
    expect(notices[0]).toMatch(/^Field "p" is too long/);
  });
});
