/**
 * S³ state files, the S³ samples CSV and the keyboard turn, against the real core (Node):
 * JSON round-trips every preset exactly and refuses broken or foreign files; the CSV's ω is
 * the derivative of its own quaternion rows (central differences) and its projected points are
 * the stereographic formula; a keyboard turn stays on S³, turns by exactly its angle and moves
 * the projected point along the asked direction.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { S3Api } from '../../web/src/core/s3api';
import { S3CurveSampler } from '../../web/src/core/s3sampler';
import { FORMAT } from '../../web/src/export/json';
import { S3_CSV_COLUMNS, parseS3Csv, s3SamplesCsv } from '../../web/src/export/s3csv';
import { jsonToS3State, s3StateToJson } from '../../web/src/export/s3json';
import { turnAlongView, turnKeepingHidden, type Vec3 } from '../../web/src/figure/s3nudge';
import { baseS3State, buildS3Presets, s3Env, withS3Preset } from '../../web/src/presets_s3';
import { flatSet, type S3Env, type S3State } from '../../web/src/state/s3';
import { loadS3Core } from './wasm';

let api: S3Api;
let env: S3Env;
let states: S3State[];
beforeAll(async () => {
  api = await loadS3Core();
  env = s3Env(api);
  states = [env.defaultState(), ...buildS3Presets(api.examples).map((p) => withS3Preset(baseS3State(), p.state))];
});

describe('S³ state files', () => {
  it('round-trip the default state and every preset exactly, without notices', () => {
    expect(states.length).toBeGreaterThan(4);
    for (const s of states) {
      const text = s3StateToJson(s);
      expect(JSON.parse(text)).toMatchObject({ format: FORMAT, space: 's3' });
      const r = jsonToS3State(text, env);
      if (!r.ok) throw new Error(r.error);
      expect(r.parsed.notices).toEqual([]);
      expect(r.parsed.state).toEqual(s);
    }
  });

  it('refuse broken, foreign and R³ files with a message', () => {
    const s = states[1]!;
    const cases: [string, RegExp][] = [
      ['{"format":"shape-splines","space":"s3","state":{"points":[[1,0', /not valid JSON/],
      ['[1,2,3]', /no JSON object/],
      ['{"hello":1}', /not a Shape Splines state \(format null\)/],
      [JSON.stringify({ format: FORMAT, version: 2, space: 'r3', state: {} }), /other tab \(R³ curves\)/],
      [JSON.stringify({ format: FORMAT, version: 2, state: {} }), /other tab \(R³ curves\)/],
      [JSON.stringify({ format: FORMAT, version: 1, space: 'h4', state: s }), /unknown space "h4"/],
      [JSON.stringify({ format: FORMAT, version: 1, space: 's3', state: [s] }), /no state object/],
      [`{"format":"shape-splines","space":"s3","state":{},"pad":"${'x'.repeat(1 << 20)}"}`, /too large/],
    ];
    for (const [text, message] of cases) {
      const r = jsonToS3State(text, env);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error).toMatch(message);
    }
  });

  it('keep the valid fields of a file with bad ones, with a notice per bad field', () => {
    const s = states[2]!;
    const doc = { format: FORMAT, version: 1, space: 's3', state: { ...s, samples: 'many', projection: { evil: true }, points: [...s.points.slice(0, -1), ['a', 0, 0, 0]] } };
    const r = jsonToS3State(JSON.stringify(doc), env);
    if (!r.ok) throw new Error(r.error);
    expect(r.parsed.notices.length).toBe(3);
    expect(r.parsed.state.samples).toBe(env.defaultState().samples);
    expect(r.parsed.state.projection).toBe(env.defaultState().projection);
    expect(r.parsed.state.points.slice(0, -1)).toEqual(s.points.slice(0, -1));
    expect(r.parsed.state.sets).toEqual(s.sets);
    expect(r.parsed.state.camera).toEqual(s.camera);
  });
});

/** A sampler of set i of s, updated. */
function sampled(s: S3State, i: number): S3CurveSampler {
  const sm = new S3CurveSampler();
  sm.configure(s.kind, s.points.length);
  sm.setPoints(s.points);
  sm.setParams(flatSet(s.sets[i]!));
  sm.setTangentScale(s.tangentScale);
  sm.setProjection(s.projection);
  sm.setRotationAngles([0, 0, 0, 0, 0, 0]);
  sm.update(s.samples);
  return sm;
}

describe('S³ samples CSV', () => {
  it('ω = q⁻¹q′ matches central differences of its quaternion rows; px, py, pz are the stereographic projection', () => {
    let checked = 0;
    for (const s0 of states) {
      const s: S3State = { ...s0, projection: 'stereo-neg', rotation: [0, 0, 0, 0, 0, 0], samples: 2000 };
      const samplers = s.sets.map((_, i) => sampled(s, i));
      const sets = samplers.map((sm) => ({ quats: sm.quats, domain: (sm.knots.length > 1 ? [sm.knots[0]!, sm.knots[sm.knots.length - 1]!] : [0, 1]) as [number, number] }));
      const text = s3SamplesCsv(s, sets, api);
      const lines = text.trim().split('\n');
      expect(lines[0]).toMatch(/^# .*omega = q\^-1 dq\/dt .*body-frame.*2\|omega\|/);
      expect(lines[1]).toBe(S3_CSV_COLUMNS);
      const csv = parseS3Csv(text);
      expect([...csv.keys()]).toEqual(s.sets.map((_, i) => 'ABCD'[i]));
      const knots = Array.from(samplers[0]!.knots);
      csv.forEach((rows, name) => {
        const sm = samplers['ABCD'.indexOf(name)]!;
        expect(rows.length).toBe(s.samples);
        const omega = sm.omega;
        // Worst deviations over the rows (one expect each: a per-row expect is slow).
        let norm = 0, proj = 0, omegaNorm = 0, fd = 0, order = 0, width = 0;
        rows.forEach((r, k) => {
          width = Math.max(width, Math.abs(r.length - 13));
          const [, t, w, x, y, z, px, py, pz, ox, oy, oz, on] = r as number[];
          norm = Math.max(norm, Math.abs(Math.hypot(w!, x!, y!, z!) - 1));
          if (Math.abs(1 + w!) > 1e-3) proj = Math.max(proj, Math.hypot(px! - x! / (1 + w!), py! - y! / (1 + w!), pz! - z! / (1 + w!)) / (1 + Math.hypot(px!, py!, pz!)));
          omegaNorm = Math.max(omegaNorm, Math.abs(on! - Math.hypot(ox!, oy!, oz!)), Math.abs(on! - omega[k]!) / Math.max(1, on!) / 1e4);
          if (k > 0 && !(t! > rows[k - 1]![1]!)) order++;
          if (k < 2 || k > rows.length - 3) return;
          const [a2, a, b, b2] = [rows[k - 2]!, rows[k - 1]!, rows[k + 1]!, rows[k + 2]!];
          // Not across a spline knot (G¹ only: q′ may jump there).
          if (knots.some((u) => u > a2[1]! - 1e-12 && u < b2[1]! + 1e-12)) return;
          // q′ by central differences at steps h and 2h, Richardson-extrapolated (error O(h⁴)).
          const d = [2, 3, 4, 5].map((c) => (4 * ((b[c]! - a[c]!) / (b[1]! - a[1]!)) - (b2[c]! - a2[c]!) / (b2[1]! - a2[1]!)) / 3);
          // Vector part of conj(q)·q′.
          const fx = w! * d[1]! - x! * d[0]! - y! * d[3]! + z! * d[2]!;
          const fy = w! * d[2]! + x! * d[3]! - y! * d[0]! - z! * d[1]!;
          const fz = w! * d[3]! - x! * d[2]! + y! * d[1]! - z! * d[0]!;
          fd = Math.max(fd, Math.hypot(fx - ox!, fy - oy!, fz - oz!) / Math.max(1, on!));
          checked++;
        });
        expect(width).toBe(0);
        expect(order).toBe(0);
        expect(norm).toBeLessThan(1e-12);
        expect(proj).toBeLessThan(1e-12);
        // |ω| as printed, and against the sampler's f32 |ω| (to 1e-5 relative: the 1e4 above).
        expect(omegaNorm).toBeLessThan(1e-9);
        expect(fd, `set ${name}: ω against the finite differences of the rows`).toBeLessThan(1e-6);
      });
    }
    expect(checked).toBeGreaterThan(20000);
  });
});

describe('keyboard turn on S³', () => {
  const stereo = (q: readonly number[]): Vec3 => [q[1]! / (1 + q[0]!), q[2]! / (1 + q[0]!), q[3]! / (1 + q[0]!)];
  const w0 = (q: readonly number[]): Vec3 => [q[0]!, q[1]!, q[2]!];

  it('stays on S³, turns by its angle and moves the projected point along the direction', () => {
    const qs = [
      [1, 0, 0, 0],
      [0.8, 0.6, 0, 0],
      [0.3, -0.5, 0.7, 0.4],
      [-0.6, 0.2, 0.1, 0.77],
    ].map((q) => q.map((v) => v / Math.hypot(...q)));
    const dirs: Vec3[] = [[1, 0, 0], [0, -1, 0], [0, 0, 1], [0.6, 0.8, 0], [-0.2, 0.3, -0.9]];
    for (const q of qs) {
      for (const d of dirs) {
        for (const angle of [0.02, 0.002]) {
          const r = turnAlongView(q, d, angle, stereo)!;
          expect(r).toBeDefined();
          expect(Math.hypot(...r)).toBeCloseTo(1, 14);
          const dot = q.reduce((acc, v, i) => acc + v * r[i]!, 0);
          expect(Math.acos(Math.min(1, dot))).toBeCloseTo(angle, 9);
          const p0 = stereo(q);
          const p1 = stereo(r);
          const m = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
          const cos = (m[0]! * d[0] + m[1]! * d[1] + m[2]! * d[2]) / (Math.hypot(...m) * Math.hypot(...d));
          expect(cos).toBeGreaterThan(1 - 10 * angle * angle);
        }
      }
    }
  });

  it('in the w = 0 view a point with no hidden component moves along its sphere and not radially', () => {
    const q = [0.6, 0, 0.8, 0];
    const r = turnAlongView(q, [1, 0, 0], 0.02, w0)!;
    expect(r[3]).toBeCloseTo(0, 12);
    expect(r[0]).toBeGreaterThan(q[0]!);
    // Radial (along (w, x, y) itself): the view cannot show it at z = 0.
    expect(turnAlongView(q, [0.6, 0, 0.8], 0.02, w0)).toBeUndefined();
  });

  it('the w = 0 view\'s turn keeps the hidden coordinate (after the 4D rotation), turns by its angle on S³ and moves the shown point along the direction', () => {
    const rotations = [
      api.rotation([0, 0, 0, 0, 0, 0]),
      api.rotation([0.3, -0.7, 0.2, 0.5, -0.1, 0.9]),
    ];
    const qs = [
      [0.6, 0, 0.8, 0],
      [0.3, -0.5, 0.7, 0.4],
      [-0.6, 0.2, 0.1, 0.77],
    ].map((q) => q.map((v) => v / Math.hypot(...q)));
    const dirs: Vec3[] = [[1, 0, 0], [0, -1, 0], [0, 0, 1], [-0.2, 0.3, -0.9]];
    for (const rot of rotations) {
      // What the w = 0 view shows, and its hidden coordinate, through the core.
      const shown = (q: readonly number[]): number[] => Array.from(api.project([q as [number, number, number, number]], 'w0', rot));
      // The hidden coordinate's square, 1 − |shown|² (its sign is what the view cannot show).
      const hidden2 = (q: readonly number[]): number => {
        const p = shown(q);
        return 1 - p[0]! ** 2 - p[1]! ** 2 - p[2]! ** 2;
      };
      for (const q of qs) {
        for (const d of dirs) {
          const r = turnKeepingHidden(q, d, 0.02, rot);
          if (!r) continue; // radial at this point
          expect(Math.hypot(...r)).toBeCloseTo(1, 14);
          const dot = q.reduce((acc, v, i) => acc + v * r[i]!, 0);
          expect(Math.acos(Math.min(1, dot))).toBeCloseTo(0.02, 9);
          expect(hidden2(r)).toBeCloseTo(hidden2(q), 13);
          const p0 = shown(q);
          const p1 = shown(r);
          const m = [p1[0]! - p0[0]!, p1[1]! - p0[1]!, p1[2]! - p0[2]!];
          expect(m[0]! * d[0] + m[1]! * d[1] + m[2]! * d[2]).toBeGreaterThan(0);
        }
      }
    }
    // At z = 0 the point stays at z = 0 (the thesis's data), and a radial direction gives no step.
    const r = turnKeepingHidden([0.6, 0, 0.8, 0], [0, 1, 0], 0.02, rotations[0]!)!;
    expect(r[3]).toBe(0);
    expect(turnKeepingHidden([0.6, 0, 0.8, 0], [0.6, 0, 0.8], 0.02, rotations[0]!)).toBeUndefined();
  });
});
