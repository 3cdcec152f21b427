/**
 * S³ URL state: every field round-trips (through the pages' full path: hash, compressed when
 * long, and back); long links are compressed, short ones stay readable; bad links give
 * notices and keep their valid fields.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { type S3Api, type S3Kind } from '../../web/src/core/s3api';
import { baseS3State, buildS3Presets, s3Env, withS3Preset } from '../../web/src/presets_s3';
import { loadTables, setLang } from '../../web/src/i18n';
import { UrlSync } from '../../web/src/pages/urlSync';
import { COMPRESS_OVER, packHash, unpackHash } from '../../web/src/state/link';
import { noticeText } from '../../web/src/state/notice';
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
  hashToS3State as parseS3Link,
  isS3Hash,
  normalizedPole,
  paramShape,
  s3StateToHash,
  type Quat4,
  type S3Env,
  type S3State,
} from '../../web/src/state/s3';
import { loadS3Core } from './wasm';

// The Chinese tables are a chunk a page loads when it needs them.
beforeAll(() => loadTables('zh'));

let api: S3Api;
let env: S3Env;
beforeAll(async () => {
  api = await loadS3Core();
  env = s3Env(api);
});

/** The parser with its notices as English text. */
function hashToS3State(hash: string, e: S3Env): { state: S3State; notices: string[] } {
  const p = parseS3Link(hash, e);
  return { state: p.state, notices: p.notices.map(noticeText) };
}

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
  // Some long splines (up to the 64 points the sampler holds), so that many links are compressed.
  const max = kind === 'spline' && r() < 0.3 ? range.max : Math.min(range.max, 12);
  const count = range.min + Math.floor(r() * (max - range.min + 1));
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
  const keyframe = -1 + Math.floor(r() * (count + 1));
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
    projection: PROJECTION_IDS[Math.floor(r() * PROJECTION_IDS.length)]!,
    rotation: Array.from({ length: 6 }, () => q(ANGLE.min, ANGLE.max)),
    ...(r() < 0.3 ? { pole: normalizedPole([q(-1, 1), q(-1, 1), q(-1, 1), q(-1, 1) + 1.5])! } : {}),
    samples: S3_SAMPLES.min + Math.floor(r() * (S3_SAMPLES.max - S3_SAMPLES.min + 1)),
    segmentSel: Math.floor(r() * lists),
    allAtOnce: r() < 0.5,
    display: { polygon: r() < 0.5, net: r() < 0.5, grid: r() < 0.5, ...(r() < 0.5 ? { projector: true } : {}) },
    play: r() < 0.5,
    t: q(0, 1),
    speed: q(SPEED.min, SPEED.max),
    keyframe,
    // The selected point is the keyframe being edited, if any.
    point: keyframe >= 0 ? keyframe : Math.floor(r() * count),
    camera: { position: [q(-20, 20), q(-20, 20), q(5, 20)], target: [q(-1, 1), q(-1, 1), q(-1, 1)] },
    bodyCamera: { position: [q(-9, 9), q(-9, 9), q(2, 9)], target: [q(-1, 1), q(-1, 1), q(-1, 1)] },
  };
}

/** The pages' link path for S³ states. */
const s3Sync = (): UrlSync<S3State> => new UrlSync<S3State>((h) => parseS3Link(h, env), s3StateToHash);

/** A spline state with `n` keyframes spread over S³ (deterministic, values with six decimals). */
function keyframeState(n: number): S3State {
  const r = rng(n);
  const s = env.defaultState();
  const q = (): number => quantize(r() * 2 - 1);
  s.kind = 'spline';
  s.points = Array.from({ length: n }, (): Quat4 => [q(), q(), q(), q()]);
  s.sets = [{ label: 'A', params: Array.from({ length: n - 1 }, () => [q(), q(), q()]) }];
  s.segmentSel = 0;
  s.keyframe = -1;
  return s;
}

describe('S³ URL state', () => {
  it('round-trips every field of 1000 random states exactly through the pages\' path (long ones compressed), with no notices; every link says space=s3', () => {
    const r = rng(7);
    const sync = s3Sync();
    let compressed = 0;
    for (let k = 0; k < 1000; k++) {
      const s = randomState(r);
      const readable = s3StateToHash(s);
      expect(readable.startsWith('space=s3&v=1&')).toBe(true);
      const hash = sync.hashOf(s);
      expect(hash.startsWith('#z=1.'), `state ${k}`).toBe(readable.length > COMPRESS_OVER);
      if (hash.startsWith('#z=1.')) compressed++;
      // A compressed link is still recognised as an S³ link once inflated (main.ts's test).
      expect(isS3Hash(sync.readable(hash))).toBe(true);
      const parsed = sync.read(hash);
      expect(parsed.notices).toEqual([]);
      expect(parsed.state).toEqual(s);
    }
    expect(compressed).toBeGreaterThan(100);
    expect(compressed).toBeLessThan(900);
  });

  it('a 30-keyframe state gives a compressed versioned payload, shorter than the readable hash, that round-trips exactly', () => {
    const s = keyframeState(30);
    const readable = s3StateToHash(s);
    expect(readable.length).toBeGreaterThan(COMPRESS_OVER);
    const packed = packHash(readable);
    expect(packed).toMatch(/^z=1\.[A-Za-z0-9_-]+$/);
    expect(packed.length).toBeLessThan(readable.length * 0.8);
    expect(unpackHash(`#${packed}`)).toEqual({ hash: readable });
    const parsed = s3Sync().read(`#${packed}`);
    expect(parsed.notices).toEqual([]);
    expect(parsed.state).toEqual(s);
    expect(parsed.state.points.length).toBe(30);
  });

  it('a bare `#space=s3` (the link the README gives) opens the default scene with no notice; a link with fields but no version says so', () => {
    expect(hashToS3State('#space=s3', env).notices).toEqual([]);
    expect(hashToS3State('space=s3', env).notices).toEqual([]);
    expect(hashToS3State('#space=s3&kind=bezier', env).notices.join(' ')).toMatch(/version/i);
  });

  it('projector mode: written only when on, read back; a bad value is refused with a notice, the rest kept', () => {
    const on = hashToS3State('#space=s3&v=1&kind=bezier&projector=1', env).state;
    expect(on.display.projector).toBe(true);
    expect(new URLSearchParams(s3StateToHash(on)).get('projector')).toBe('1');
    expect(new URLSearchParams(s3StateToHash({ ...on, display: { ...on.display, projector: false } })).has('projector')).toBe(false);
    const bad = hashToS3State('#space=s3&v=1&kind=bezier&projector=2&samples=100', env);
    expect(bad.notices).toEqual(['projector = "2" should be 0 or 1; using 0.']);
    expect([bad.state.kind, bad.state.samples, bad.state.display.projector ?? false]).toEqual(['bezier', 100, false]);
  });

  it('short states stay readable: the default scene and a 4-keyframe spline are not compressed', () => {
    for (const s of [env.defaultState(), keyframeState(4)]) {
      const readable = s3StateToHash(s);
      expect(readable.length).toBeLessThanOrEqual(COMPRESS_OVER);
      expect(packHash(readable)).toBe(readable);
      expect(s3Sync().hashOf(s)).toBe(`#${readable}`);
      expect(s3Sync().read(`#${readable}`).state).toEqual(s);
    }
  });

  it('a corrupted compressed payload gives a clear notice and the default state', () => {
    const packed = packHash(s3StateToHash(keyframeState(30)));
    const sync = s3Sync();
    const cases: [string, string][] = [
      // Bytes of the deflate stream damaged, cut short, or not base64 at all.
      [`#z=1.${packed.slice(4, 40)}AAAA${packed.slice(44)}`, 'The compressed link is damaged (it could not be decompressed); showing the default scene.'],
      [`#${packed.slice(0, 30)}`, 'The compressed link is damaged (it could not be decompressed); showing the default scene.'],
      ['#z=1.!!!*', 'The compressed link is damaged (it could not be decompressed); showing the default scene.'],
      [`#z=7.${packed.slice(4)}`, 'The compressed link has an unknown format ("7"); showing the default scene.'],
    ];
    for (const [hash, text] of cases) {
      const parsed = sync.read(hash);
      expect(parsed.notices.map(noticeText), hash.slice(0, 30)).toEqual([text]);
      expect(parsed.notices[0]!.kind).toBe('warning');
      expect(parsed.state).toEqual(env.defaultState());
    }
  });

  it('the selected point (pt) round-trips, is clamped to the points, and is the keyframe being edited', () => {
    const base = 'space=s3&v=1&kind=spline&q=1,0,0,0;0.8,0.6,0,0;0.6,0,0.8,0;0,0,1,0&p=0,0,0;0,0,0;0,0,0';
    let p = hashToS3State(`${base}&pt=2`, env);
    expect(p).toMatchObject({ notices: [] });
    expect(p.state.point).toBe(2);
    expect(s3StateToHash(p.state)).toContain('&pt=2&');
    p = hashToS3State(`${base}&pt=9`, env);
    expect(p.state.point).toBe(3);
    expect(p.notices).toEqual(['pt = 9 is outside [0, 3]; clamped to 3.']);
    p = hashToS3State(`${base}&pt=x`, env);
    expect(p.state.point).toBe(0);
    expect(p.notices).toEqual(['pt = "x" is not an integer; using 0.']);
    p = hashToS3State(`${base}&pt=0&key=1`, env);
    expect(p.state.point).toBe(1);
  });

  it('the pole of stereo-pole (pole) is normalised, quantized, round-trips, and a bad one is reported and ignored', () => {
    const base = 'space=s3&v=1&kind=spline&q=1,0,0,0;0.8,0.6,0,0;0.6,0,0.8,0;0,0,1,0&p=0,0,0;0,0,0;0,0,0&proj=stereo-pole';
    let p = hashToS3State(`${base}&pole=0,3,0,4`, env);
    expect(p).toMatchObject({ notices: [] });
    expect(p.state.projection).toBe('stereo-pole');
    expect(p.state.pole).toEqual([0, 0.6, 0, 0.8]);
    const back = hashToS3State(s3StateToHash(p.state), env);
    expect(back.state.pole).toEqual(p.state.pole);
    expect(s3StateToHash(p.state)).toContain('&pole=0,0.6,0,0.8');
    expect(s3StateToHash(hashToS3State(base, env).state)).not.toContain('pole=');
    for (const bad of ['0,0,0,0', '1,2,3', 'a,b,c,d', '1,0,0,Infinity']) {
      p = hashToS3State(`${base}&pole=${bad}`, env);
      expect(p.state.pole).toBeUndefined();
      expect(p.notices.length).toBe(1);
      expect(p.notices[0]).toContain('pole');
    }
    expect(normalizedPole([0, 0, 0, 2])).toEqual([0, 0, 0, 1]);
    expect(normalizedPole([0, 0, 0, 0])).toBeUndefined();
  });

  it('the orientation view\'s camera (bcam) round-trips and is read field by field', () => {
    const s = env.defaultState();
    s.bodyCamera = { position: [1.5, -2.25, 7], target: [0, 0.5, 0] };
    const hash = s3StateToHash(s);
    expect(hash).toContain('&bcam=1.5,-2.25,7;0,0.5,0');
    expect(hashToS3State(hash, env)).toEqual({ state: s, notices: [] });
    // A bad bcam keeps the default body camera and the (valid) projection camera.
    const cam = 'cam=1,2,3;0,0,0';
    let p = hashToS3State(`space=s3&v=1&${cam}&bcam=1,2;3`, env);
    expect(p.state.camera).toEqual({ position: [1, 2, 3], target: [0, 0, 0] });
    expect(p.state.bodyCamera).toEqual(env.defaultState().bodyCamera);
    expect(p.notices).toEqual(['The orientation view’s camera in the link is not two points; using its default view.']);
    p = hashToS3State(`space=s3&v=1&${cam}&bcam=1,1,1;1,1,1`, env);
    expect(p.notices).toEqual(['The orientation view’s camera position equals its target; using its default view.']);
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
    // The same notices on a Chinese page: every one in Chinese, with the same values.
    setLang('zh');
    try {
      const zh = parseS3Link(bad, env).notices.map(noticeText);
      expect(zh.length).toBe(11);
      for (const x of zh) expect(x).toMatch(/[\u3400-\u9fff]/);
      expect(zh).toContain('λ2（参数组 A）= 99 超出允许范围 [-15, 15]；已截取为 15。');
      expect(zh).toContain('切向缩放 s = 7 超出 [0, 4]；已截取为 4。');
      expect(zh).toContain('xz 平面内的旋转角（500°）超出 [−180°, 180°]；已截取为 180°。');
    } finally {
      setLang('en');
    }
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
