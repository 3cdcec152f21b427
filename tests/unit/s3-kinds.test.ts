/**
 * The S³ kinds come from the core's table (wasm/src/sphere/kinds.rs): what the front end reads
 * agrees with what the core accepts and refuses; and the one quaternion port kept in TS
 * (web/src/core/quat.ts, used by the keyboard turn of the w = 0 view) is pinned to the core.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { type S3Api, type S3Kind } from '../../web/src/core/s3api';
import { KINDS, POINT_COUNTS, S3_KINDS, listSpecs, paramShape, paramSpecs } from '../../web/src/core/s3kinds';
import { qconj, qmul, type Q } from '../../web/src/core/quat';
import { loadS3Core } from './wasm';

let s3: S3Api;
beforeAll(async () => {
  s3 = await loadS3Core();
});

const quat = (c: number[]): Q => [c[0]!, c[1]!, c[2]!, c[3]!];

describe('the kind table', () => {
  it('lists the kinds of the S3Kind type with labels, sections and the viewer’s point counts', () => {
    const ids: S3Kind[] = ['bezier', 'spline', 'cumulative'];
    expect([...KINDS]).toEqual(ids);
    expect(S3_KINDS.map((k) => k.section)).toEqual(['3.1.2', '3.2', '3.4']);
    expect(POINT_COUNTS).toEqual({ bezier: { min: 2, max: 11 }, spline: { min: 2, max: 64 }, cumulative: { min: 4, max: 4 } });
  });

  it('gives exactly the ranges the core enforces: the box edges and the hard range are accepted, beyond it refused', () => {
    const pts = (n: number): Q[] => Array.from({ length: n }, (_, i) => quat([Math.cos(0.3 * i), Math.sin(0.3 * i), 0.1, 0]));
    for (const kind of KINDS) {
      const { min, max } = POINT_COUNTS[kind];
      for (let n = min; n <= Math.min(max, 6); n++) {
        const specs = paramSpecs(kind, n);
        const { lists, per } = paramShape(kind, n);
        expect(specs.length).toBe(lists * per);
        for (const [k, sp] of specs.entries()) {
          expect(sp.hardMin).toBe(sp.min - 2 * (sp.max - sp.min));
          expect(sp.hardMax).toBe(sp.max + 2 * (sp.max - sp.min));
          const flat = specs.map(() => 0);
          const curve = (v: number) => {
            flat[k] = v;
            if (kind === 'bezier') return { kind, points: pts(n), lambdas: [...flat] } as const;
            if (kind === 'cumulative') return { kind, points: pts(n), lambda: flat[0]!, mu: flat[1]! } as const;
            return { kind, points: pts(n), lambdas: Array.from({ length: lists }, (_, j) => flat.slice(3 * j, 3 * j + 3)) } as const;
          };
          expect(s3.warnings(curve(sp.max))).toEqual([]);
          expect(s3.warnings(curve(sp.max + 0.5)).length).toBe(1);
          expect(() => s3.warnings(curve(sp.hardMax))).not.toThrow();
          expect(() => s3.warnings(curve(sp.hardMax + 1e-9))).toThrow();
          expect(() => s3.warnings(curve(sp.hardMin - 1e-9))).toThrow();
        }
      }
    }
    expect(listSpecs('cumulative', 4).map((s) => [s.key, s.label])).toEqual([['lambda', 'λ'], ['mu', 'μ']]);
    expect(listSpecs('bezier', 11).map((s) => s.label).at(-1)).toBe('λ10');
    expect(() => listSpecs('bezier', 12)).toThrow();
  });
});

describe('quat.ts, pinned to the core', () => {
  /** mulberry32 */
  const rng = (seed: number) => () => {
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const unit = (r: () => number): Q => {
    const v = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
    const n = Math.hypot(...v);
    return quat(v.map((x) => x / n));
  };

  it('l·q·r is the core’s 4D rotation (w = 0 view: it shows the first three components) to 1e-15', () => {
    const r = rng(7);
    for (let i = 0; i < 200; i++) {
      const [q, l, rr] = [unit(r), unit(r), unit(r)];
      const mine = qmul(qmul(l, q), rr);
      const core = s3.project([q], 'w0', { left: l, right: rr });
      for (let c = 0; c < 3; c++) expect(Math.abs(mine[c]! - core[c]!)).toBeLessThan(1e-15);
      // The conjugate undoes the rotation, as the core's unproject does.
      const back = qmul(qmul(qconj(l), mine), qconj(rr));
      for (let c = 0; c < 4; c++) expect(Math.abs(back[c]! - q[c]!)).toBeLessThan(1e-15);
    }
  });
});
