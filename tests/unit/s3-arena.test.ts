/**
 * The rotation-spline arena (issue 16) through the public API (`loadLibrary().arena`,
 * web/pkg/lib), checked against the mathematics with an independent quaternion toolbox written
 * here: keyframes interpolated where claimed, unit samples, |ω| as the speed of the sampled
 * polygon, slerp's turning as the sum of keyframe angles, measured continuity classes,
 * KB(0, 0, 0) = Catmull–Rom, the hemisphere switch, and coded errors.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadLibrary, type Library } from '../../web/src/core/batch';
import { isCurveError } from '../../web/src/core/errors';
import type { Quat } from '../../web/src/core/s3api';
import type { ArenaInput, ArenaMethod } from '../../web/src/core/s3arena';

let lib: Library;
beforeAll(async () => {
  lib = await loadLibrary(new Uint8Array(readFileSync(resolve(import.meta.dirname, '../../web/pkg/lib/shape_splines_lib_bg.wasm'))));
});

type Q = readonly number[];
const dot = (a: Q, b: Q): number => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!;
const len = (a: Q): number => Math.sqrt(dot(a, a));
const sub = (a: Q, b: Q): number[] => a.map((x, i) => x - b[i]!);
const add = (a: Q, b: Q): number[] => a.map((x, i) => x + b[i]!);
const unit = (a: Q): Quat => a.map((x) => x / len(a)) as unknown as Quat;
/** The angle between unit a, b as points of S³. */
const angle = (a: Q, b: Q): number => 2 * Math.atan2(len(sub(a, b)), len(add(a, b)));
const at = (f: Float64Array, i: number): Quat => [f[4 * i]!, f[4 * i + 1]!, f[4 * i + 2]!, f[4 * i + 3]!];

/** Example 3 of 3.3 (as printed; normalised on entry). */
const EX3: Quat[] = [
  [0.953, 0.095, 0.286, 0],
  [0.632, 0.632, 0.447, 0],
  [0, 2, -1, 0],
  [-0.635, 0.629, 0.449, 0],
  [-0.88, 0.176, -0.44, 0],
  [-Math.sqrt(3), 1, -1, 0],
];
const ALL: ArenaMethod[] = [
  { method: 'slerp' },
  { method: 'squad' },
  { method: 'catmull-rom' },
  { method: 'kochanek-bartels', tension: 0, continuity: 0, bias: 0 },
  { method: 'barry-goldman' },
  { method: 'kim-kim-shin' },
  { method: 'shape-spline', lambdas: [0, 0, 0] },
];
const byId = (r: ReturnType<Library['arena']>, id: string) => r.methods.find((m) => m.spec.method === id)!;

describe('the arena on Example 3', () => {
  it('interpolates the keyframes where it claims to, and every sample is unit', () => {
    // uniform times 0..5 and 51 samples: t = j/10, so every keyframe time is a sample
    const r = lib.arena({ keyframes: EX3, times: 'uniform', alignment: 'predecessor', methods: ALL, samples: 51 });
    expect(Array.from(r.times)).toEqual([0, 1, 2, 3, 4, 5]);
    for (const m of r.methods) {
      for (let j = 0; j < 51; j++) expect(Math.abs(len(at(m.q, j)) - 1)).toBeLessThan(1e-12);
      expect(m.metrics.interpolates).toBe(m.spec.method !== 'kim-kim-shin');
      const miss = Math.max(...r.keyframes.map((k, i) => len(sub(at(m.q, 10 * i), k))));
      if (m.metrics.interpolates) expect(miss).toBeLessThan(1e-12);
      else expect(miss).toBeGreaterThan(1e-3);
    }
    // the aligned keyframes are Example 3's, normalised, each in its predecessor's hemisphere
    r.keyframes.forEach((k, i) => {
      expect(Math.abs(Math.abs(dot(k, unit(EX3[i]!))) - 1)).toBeLessThan(1e-12);
      if (i > 0) expect(dot(k, r.keyframes[i - 1]!)).toBeGreaterThanOrEqual(0);
    });
  });

  it('measures the continuity each method has', () => {
    const r = lib.arena({ keyframes: EX3, times: 'centripetal', alignment: 'predecessor', methods: ALL, samples: 200 });
    expect(byId(r, 'slerp').metrics.continuity).toBe('C0');
    expect(byId(r, 'catmull-rom').metrics.continuity).toBe('C1');
    expect(byId(r, 'barry-goldman').metrics.continuity).toBe('C1');
    expect(byId(r, 'kim-kim-shin').metrics.continuity).toBe('C2');
    expect(byId(r, 'squad').metrics.continuity).toBe('G1'); // non-uniform times
    expect(['G1', 'C1', 'C2']).toContain(byId(r, 'shape-spline').metrics.continuity);
    for (const j of byId(r, 'slerp').joints) expect(j.omegaJump).toBeGreaterThan(1e-3);
    expect(byId(r, 'slerp').joints.map((j) => j.t)).toEqual(Array.from(r.times.slice(1, 5)));
  });

  it('KB(0, 0, 0) is Catmull–Rom, and Barry–Goldman is another curve', () => {
    const r = lib.arena({ keyframes: EX3, times: 'chordal', alignment: 'predecessor', methods: ALL, samples: 300, reference: 2 });
    const cr = byId(r, 'catmull-rom').q;
    const kb = byId(r, 'kochanek-bartels').q;
    for (let i = 0; i < cr.length; i++) expect(Math.abs(cr[i]! - kb[i]!)).toBeLessThan(1e-14);
    expect(byId(r, 'kochanek-bartels').metrics.maxAngleToReference).toBeLessThan(1e-14);
    expect(byId(r, 'catmull-rom').metrics.maxAngleToReference).toBe(0);
    expect(byId(r, 'barry-goldman').metrics.maxAngleToReference).toBeGreaterThan(1e-3);
  });

  it('|ω| is the speed of the sampled curve, and turning its length', () => {
    const n = 20001;
    const r = lib.arena({ keyframes: EX3, times: 'uniform', alignment: 'predecessor', methods: ALL, samples: n });
    for (const m of r.methods) {
      let length = 0;
      let worst = 0;
      for (let j = 0; j + 1 < n; j++) {
        const step = angle(at(m.q, j), at(m.q, j + 1));
        length += step;
        const dt = r.t[j + 1]! - r.t[j]!;
        // the chord's speed against the mean of |ω| at its ends (off a keyframe)
        if (j % 4000 !== 0 && (j + 1) % 4000 !== 0) worst = Math.max(worst, Math.abs(step / dt - 0.5 * (m.omega[j]! + m.omega[j + 1]!)));
      }
      expect(worst, m.spec.method).toBeLessThan(1e-4);
      expect(Math.abs(m.metrics.turning - length), m.spec.method).toBeLessThan(1e-5 * length + 5 * (5 / n) * m.metrics.maxOmega);
    }
    // slerp: the turning is the sum of the keyframe angles, and ω̇ vanishes
    const s = byId(r, 'slerp');
    const total = r.keyframes.slice(1).reduce((a, k, i) => a + angle(r.keyframes[i]!, k), 0);
    expect(Math.abs(s.metrics.turning - total)).toBeLessThan(1e-12);
    expect(s.metrics.maxOmegaDot).toBeLessThan(1e-9);
    expect(Math.abs(s.metrics.energy - s.metrics.energyJumps)).toBeLessThan(1e-12);
  });
});

describe('the hemisphere switch', () => {
  it('flips a keyframe into its predecessor’s hemisphere and shortens the way', () => {
    const keys: Quat[] = EX3.map((q, i) => (i === 3 ? (q.map((x) => -x) as unknown as Quat) : q));
    const run = (alignment: 'given' | 'predecessor') => lib.arena({ keyframes: keys, alignment, methods: [{ method: 'slerp' }], samples: 10 });
    const given = run('given');
    const aligned = run('predecessor');
    const flips = given.keyframes.filter((k, i) => dot(k, aligned.keyframes[i]!) < 0).length;
    expect(flips).toBeGreaterThan(0);
    aligned.keyframes.forEach((k, i) => i > 0 && expect(dot(k, aligned.keyframes[i - 1]!)).toBeGreaterThanOrEqual(0));
    expect(given.methods[0]!.metrics.turning).toBeGreaterThan(aligned.methods[0]!.metrics.turning + 0.5);
  });
});

describe('bad input', () => {
  const code = (input: ArenaInput): string => {
    try {
      lib.arena(input);
    } catch (e) {
      if (isCurveError(e)) return e.code;
      throw e;
    }
    return 'none';
  };
  it('throws coded errors', () => {
    const slerp: ArenaMethod[] = [{ method: 'slerp' }];
    expect(code({ keyframes: EX3.slice(0, 1), methods: slerp, samples: 10 })).toBe('count-out-of-range');
    expect(code({ keyframes: [[1, 0, 0, 0], [0, 0, 0, 0]], methods: slerp, samples: 10 })).toBe('zero-norm');
    expect(code({ keyframes: [[1, 0, 0, 0], [NaN, 0, 0, 1]], methods: slerp, samples: 10 })).toBe('not-finite');
    expect(code({ keyframes: EX3, times: [0, 1, 1, 2, 3, 4], methods: slerp, samples: 10 })).toBe('not-positive');
    expect(code({ keyframes: EX3, times: [0, 1], methods: slerp, samples: 10 })).toBe('wrong-length');
    expect(code({ keyframes: EX3, methods: [{ method: 'cumulative', lambda: 0, mu: 0 }], samples: 10 })).toBe('wrong-length');
    expect(code({ keyframes: EX3, methods: [{ method: 'kochanek-bartels', tension: 2, continuity: 0, bias: 0 }], samples: 10 })).toBe('param-out-of-range');
    expect(code({ keyframes: EX3, methods: slerp, samples: 1 })).toBe('count-out-of-range');
    expect(code({ keyframes: EX3, methods: slerp, samples: 10, reference: 3 })).toBe('count-out-of-range');
    expect(code({ keyframes: [[1, 0, 0, 0], [-1, 0, 0, 0]], methods: slerp, samples: 10 })).toBe('antipodal');
  });
});
