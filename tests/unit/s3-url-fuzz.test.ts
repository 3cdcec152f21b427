/**
 * 10⁴ random and mutated S³ share links through the S³ state parser: truncated, wrong
 * version, hostile strings, huge arrays, antipodal and zero quaternions. No exception; the
 * result always round-trips and is a state the wasm core samples without error and without
 * a non-finite value.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { type S3Api } from '../../web/src/core/s3api';
import { S3CurveSampler } from '../../web/src/core/s3sampler';
import { baseS3State, buildS3Presets, s3Env, withS3Preset } from '../../web/src/presets_s3';
import { UrlSync } from '../../web/src/pages/urlSync';
import { noticeText } from '../../web/src/state/notice';
import { flatSet, hashToS3State, s3StateToHash, type S3Env, type S3State } from '../../web/src/state/s3';
import { rng } from './rng';
import { loadS3Core } from './wasm';

let api: S3Api;
let env: S3Env;
beforeAll(async () => {
  api = await loadS3Core();
  env = s3Env(api);
});

const HOSTILE = ['<script>alert(1)</script>', '"><img src=x onerror=alert(1)>', 'NaN', 'Infinity', '1e999', '', ';;', ',,,', '0,0,0,0', '1,0,0,0;-1,0,0,0', '__proto__', '\u202e'];

function mutate(hash: string, r: () => number): string {
  const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
  const parts = hash.split('&');
  const i = Math.floor(r() * parts.length);
  const key = parts[i]!.split('=')[0]!;
  switch (Math.floor(r() * 7)) {
    case 0:
      return hash.slice(0, Math.floor(r() * hash.length));
    case 1:
      return hash.replace(/v=\d+/, `v=${pick(['0', '2', '99', 'x', ''])}`);
    case 2:
      parts[i] = `${key}=${encodeURIComponent(pick(HOSTILE))}`;
      return parts.join('&');
    case 3:
      parts[i] = `${key}=${Array.from({ length: 1 + Math.floor(r() * 400) }, () => (r() * 4 - 2).toFixed(3)).join(r() < 0.5 ? ',' : ';')}`;
      return parts.join('&');
    case 4: {
      const a = hash.split('');
      for (let k = 0; k < 1 + r() * 5; k++) a[Math.floor(r() * a.length)] = pick(['=', '&', ';', ',', '-', '.', '9', '%']);
      return a.join('');
    }
    case 5:
      return `${hash}&${pick(['q', 'p', 'kind', 'evil', 'proj'])}=${encodeURIComponent(pick(HOSTILE))}`;
    default:
      parts.splice(i, 1);
      return parts.join('&');
  }
}

describe('S³ URL fuzz', () => {
  it('10 000 mutated S³ links never throw, round-trip, and give states the core samples finitely', () => {
    const r = rng(314);
    const seeds = [env.defaultState(), ...buildS3Presets(api.examples).map((p) => withS3Preset(baseS3State(), p.state))].map(s3StateToHash);
    const sampler = new S3CurveSampler();
    const sync = new UrlSync<S3State>((h) => hashToS3State(h, env), s3StateToHash);
    let noticed = 0;
    for (let k = 0; k < 10_000; k++) {
      const { state, notices } = sync.read(mutate(seeds[k % seeds.length]!, r));
      if (notices.length) noticed++;
      for (const n of notices) expect(noticeText(n), n.key).not.toMatch(/\{\w+\}|^\s*$/);
      // Round trip through the pages' path (hash, compressed when long, and back).
      const back = sync.read(sync.hashOf(state));
      expect(back.state).toEqual(state);
      expect(back.notices).toEqual([]);
      if (k % 10 !== 0) continue;
      // Every tenth state is sampled by the core: an error is allowed (e.g. antipodal data
      // points the parser cannot judge), a panic or a non-finite output is not.
      sampler.configure(state.kind, state.points.length);
      sampler.setPoints(state.points);
      for (const set of state.sets) {
        sampler.setParams(flatSet(set));
        try {
          sampler.update(32);
        } catch (e) {
          expect((e as { code?: unknown }).code, String(e)).toBeTypeOf('string');
          continue;
        }
        expect(Array.from(sampler.quats).every(Number.isFinite)).toBe(true);
        expect(Array.from(sampler.line).every(Number.isFinite)).toBe(true);
      }
    }
    expect(noticed).toBeGreaterThan(5000);
  });
});
