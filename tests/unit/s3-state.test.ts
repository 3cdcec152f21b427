/** S³ URL state: every field round-trips; bad links give notices and keep their valid fields. */
import { beforeAll, describe, expect, it } from 'vitest';
import { type S3Api, type S3Kind } from '../../web/src/core/s3api';
import { baseS3State, buildS3Presets, s3Env, withS3Preset } from '../../web/src/presets_s3';
import { quantize } from '../../web/src/state/schema';
import {
  ANGLE,
  KINDS,
  POINT_COUNTS,
  PROJECTION_IDS,
  S3_MAX_SETS,
  S3_SAMPLES,
  SPEED,
  TANGENT_SCALE,
  hashToS3State,
  isS3Hash,
  paramShape,
  s3StateToHash,
  type Quat4,
  type S3Env,
  type S3State,
} from '../../web/src/state/s3';
import { loadS3Core } from './wasm';

let api: S3Api;
let env: S3Env;
beforeAll(async () => {
  api = await loadS3Core();
  env = s3Env(api);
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

function randomState(r: () => number): S3State {
  const kind = KINDS[Math.floor(r() * KINDS.length)]! as S3Kind;
  const range = POINT_COUNTS[kind];
  const count = range.min + Math.floor(r() * (Math.min(range.max, 12) - range.min + 1));
  const q = (lo: number, hi: number): number => quantize(lo + (hi - lo) * r());
  const points = Array.from({ length: count }, (): Quat4 => {
    for (;;) {
      const v: Quat4 = [q(-1, 1), q(-1, 1), q(-1, 1), q(-1, 1)];
      if (v.some((x) => x !== 0)) return v;
    }
  });
  const specs = env.listSpecs(kind, count);
  const { lists } = paramShape(kind, count);
  const nsets = 1 + Math.floor(r() * S3_MAX_SETS);
  const labels = ['A', 'B (text)', 'B (caption)', 'λ = μ = −3', 'C (ours, per segment)', 'D', 'set: 1/3 · 2′'];
  return {
    kind,
    points,
    sets: Array.from({ length: nsets }, () => ({
      label: labels[Math.floor(r() * labels.length)]!,
      params: Array.from({ length: lists }, () => specs.map((s) => q(s.hardMin, s.hardMax))),
    })),
    active: Math.floor(r() * nsets),
    tangentScale: q(TANGENT_SCALE.min, TANGENT_SCALE.max),
    projection: PROJECTION_IDS[Math.floor(r() * 3)]!,
    rotation: Array.from({ length: 6 }, () => q(ANGLE.min, ANGLE.max)),
    samples: S3_SAMPLES.min + Math.floor(r() * (S3_SAMPLES.max - S3_SAMPLES.min + 1)),
    segmentSel: Math.floor(r() * lists),
    allAtOnce: r() < 0.5,
    display: { polygon: r() < 0.5, net: r() < 0.5, grid: r() < 0.5 },
    play: r() < 0.5,
    t: q(0, 1),
    speed: q(SPEED.min, SPEED.max),
    keyframe: -1 + Math.floor(r() * (count + 1)),
    camera: { position: [q(-20, 20), q(-20, 20), q(5, 20)], target: [q(-1, 1), q(-1, 1), q(-1, 1)] },
  };
}

describe('S³ URL state', () => {
  it('round-trips every field of 1000 random states exactly, with no notices; every link says space=s3', () => {
    const r = rng(7);
    for (let k = 0; k < 1000; k++) {
      const s = randomState(r);
      const hash = s3StateToHash(s);
      expect(hash.startsWith('space=s3&v=1&')).toBe(true);
      expect(isS3Hash(`#${hash}`)).toBe(true);
      const parsed = hashToS3State(`#${hash}`, env);
      expect(parsed.notices).toEqual([]);
      expect(parsed.state).toEqual(s);
    }
  });

  it('round-trips the default state and every preset', () => {
    const states = [env.defaultState(), ...buildS3Presets(api.examples).map((p) => withS3Preset(baseS3State(), p.state))];
    for (const s of states) {
      const parsed = hashToS3State(`#${s3StateToHash(s)}`, env);
      expect(parsed.notices).toEqual([]);
      expect(parsed.state).toEqual(s);
    }
    // An empty link and the tab's link are the default scene, without notices.
    expect(hashToS3State('', env)).toEqual({ state: env.defaultState(), notices: [] });
    expect(hashToS3State('#space=s3&v=1', env)).toEqual({ state: env.defaultState(), notices: [] });
    expect(isS3Hash('#v=2&family=lambda_mu')).toBe(false);
  });

  it('a bad link gives one notice per problem and keeps its valid fields', () => {
    const bad =
      '#space=s3&v=1&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;oops;0,0,1,0&p=0.5,99,-0.25&s=7&proj=mercator' +
      '&rot=10,x,0,0,500,0&samples=20&t=2&speed=0.5&play=maybe&key=9&cam=0,0,5;0,0,5&zzz=1';
    const { state, notices } = hashToS3State(bad, env);
    expect(state.kind).toBe('bezier');
    expect(state.points.length).toBe(4);
    expect(state.points[0]).toEqual([1, 0, 0, 0]);
    expect(state.points[3]).toEqual([0, 0, 1, 0]);
    expect(state.sets[0]!.params).toEqual([[0.5, 15, -0.25]]);
    expect(state.tangentScale).toBe(4);
    expect(state.projection).toBe('stereo-neg');
    expect(state.rotation).toEqual([10, 0, 0, 0, 180, 0]);
    expect(state.samples).toBe(20);
    expect(state.t).toBe(1);
    expect(state.speed).toBe(0.5);
    expect(state.keyframe).toBe(3);
    const text = notices.join('\n');
    for (const part of [
      'Point 2 = "oops" is not four numbers',
      'λ2 (set A) = 99 is outside the allowed range [-15, 15]; clamped to 15',
      'Tangent scale s = 7 is outside [0, 4]; clamped to 4',
      'Unknown projection "mercator"',
      'The rotation angle in the wy plane ("x") is not a number',
      'The rotation angle in the xz plane (500°) is outside [−180°, 180°]; clamped to 180°',
      't = 2 is outside [0, 1]; clamped to 1',
      'play = "maybe" should be 0 or 1',
      'key = 9 is outside [-1, 3]; clamped to 3',
      'The camera position equals its target',
      'Unknown field "zzz"',
    ]) {
      expect(text).toContain(part);
    }
    expect(notices.length).toBe(11);
  });

  it('wrong point counts, zero quaternions, versions and labels are reported', () => {
    let p = hashToS3State('#space=s3&v=1&kind=cumulative&q=1,0,0,0;0,1,0,0', env);
    expect(p.state.points.length).toBe(4);
    expect(p.notices.join()).toContain('A cumulative curve cannot use 2 points (it takes 4)');
    p = hashToS3State('#space=s3&v=1&kind=spline&q=1,0,0,0;0,0,0,0;0,1,0,0', env);
    expect(p.notices.join()).toContain('Point 1 is zero and has no direction on S³');
    expect(p.state.sets[0]!.params).toEqual([[0, 0, 0], [0, 0, 0]]);
    p = hashToS3State('#space=s3&kind=spline', env);
    expect(p.notices).toEqual(['The link has no version; it was read as S³ version 1.']);
    p = hashToS3State('#space=s3&v=9', env);
    expect(p.notices.join()).toContain('newer version (v=9)');
    p = hashToS3State('#space=s3&v=1&lab=A;<b>x</b>', env);
    expect(p.notices.join()).toContain('has characters a label cannot have');
    p = hashToS3State('#space=s3&v=1&kind=spline&q=1,0,0,0;0,1,0,0;0,0,1,0&p=1,2,3;4', env);
    expect(p.state.sets[0]!.params).toEqual([[1, 2, 3], [4, 0, 0]]);
    expect(p.notices.join()).toContain('Expected 3 values for segment 1 of set A, got 1');
  });
});
