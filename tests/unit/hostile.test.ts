/**
 * Hostile links and files (issue: a 1,425-character link must not freeze the page). Each attack
 * is handled within a time bound, with a notice or the refusal message, and the valid fields
 * are kept:
 * - a million digits and a bad last character in a number field (the old number pattern
 *   backtracked quadratically: minutes), through a link, a compressed link and a state file;
 * - a decompression bomb, and a payload too long to decode at all;
 * - every field at and just past its length limit;
 * - malformed %-escapes in every field and in `lang`;
 * - wrong JSON types for every key of a state file.
 */
import { deflateSync, strToU8 } from 'fflate';
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines } from '../../web/src/core/api';
import type { S3Api } from '../../web/src/core/s3api';
import { FORMAT, MAX_IMPORT_BYTES, jsonToState, stateToJson } from '../../web/src/export/json';
import { jsonToS3State, s3StateToJson } from '../../web/src/export/s3json';
import { hashLang, langOf, unreadableHashLang } from '../../web/src/i18n';
import { UrlSync } from '../../web/src/pages/urlSync';
import { s3Env } from '../../web/src/presets_s3';
import { FIELD_LIMITS, MAX_NUMBER_CHARS, parseNumber } from '../../web/src/state/fields';
import { MAX_INFLATED, MAX_PACKED, unpackHash } from '../../web/src/state/link';
import { langNotice, noticeText } from '../../web/src/state/notice';
import { hashToS3State, s3FieldLimit, s3StateToHash, type S3Env } from '../../web/src/state/s3';
import { defaultState } from '../../web/src/state/schema';
import { hashToState, r3FieldLimit, stateToHash } from '../../web/src/state/url';
import { rng } from './rng';
import { loadCore, loadS3Core } from './wasm';

let ss: ShapeSplines;
let s3: S3Api;
let env: S3Env;
beforeAll(async () => {
  [ss, s3] = await Promise.all([loadCore(), loadS3Core()]);
  env = s3Env(s3);
});

/**
 * CPU milliseconds `f` takes (its result too): the process's user + system time, not the wall
 * clock, so that a bound holds on a machine busy with other work (the quadratic pattern this
 * guards against costs minutes of CPU, not a few ms).
 */
function timed<T>(f: () => T): [T, number] {
  const t0 = process.cpuUsage();
  const r = f();
  const d = process.cpuUsage(t0);
  return [r, (d.user + d.system) / 1000];
}

const toBase64Url = (bytes: Uint8Array): string => Buffer.from(bytes).toString('base64url');
const packed = (readable: string): string => `z=1.${toBase64Url(deflateSync(strToU8(readable), { level: 9 }))}`;

/** Reads a link as the app does (unpack, then the R³ parser). */
const readR3 = (hash: string): ReturnType<typeof hashToState> => {
  const u = unpackHash(hash);
  const p = hashToState(u.hash, ss.registry);
  if (u.notice) p.notices.unshift(u.notice);
  return p;
};
const texts = (notices: Parameters<typeof noticeText>[0][]): string => notices.map(noticeText).join('\n');

const R3_BASE = 'v=2&family=beta&n=3&pts=3,0,1;1.5,2.6,-1;-1.5,2.6,1;-3,0,-1;-1.5,-2.6,1;1.5,-2.6,-1&closed=1&s=0,0;1,-1;0,0;-1,0.5;0,0;0,0&j=1,0;1.5,2;1,8;0.6,0;1,0;1,0&samples=64&cam=1,2,9;0,0,0';

describe('numbers', () => {
  it('a million digits with a bad last character are refused at once', () => {
    const digits = '1'.repeat(1_000_000);
    for (const t of [`${digits}x`, `${digits}.${digits}x`, `1.${digits}e`, `${digits}e+x`, `.${digits}-`]) {
      const [x, ms] = timed(() => parseNumber(t));
      expect(x).toBeUndefined();
      expect(ms).toBeLessThan(50);
    }
  });

  it('the scanner accepts exactly decimal and exponent notation', () => {
    const ok: [string, number][] = [['0', 0], ['-1.5', -1.5], ['+2', 2], ['.5', 0.5], ['5.', 5], ['1e3', 1000], ['1E-3', 0.001], ['-2.5e+2', -250], [' 7 ', 7]];
    for (const [t, v] of ok) expect(parseNumber(t), t).toBe(v);
    for (const t of ['', ' ', '.', '-', '+.', 'e3', '1e', '1e+', '1.2.3', '0x10', 'Infinity', 'NaN', '1e999', '1_000', '١٢', '1 2', '--1', '1e3.5']) expect(parseNumber(t), t).toBeUndefined();
    // A number of up to MAX_NUMBER_CHARS characters is read; one longer is not.
    expect(parseNumber(`0.${'1'.repeat(MAX_NUMBER_CHARS - 2)}`)).toBeCloseTo(1 / 9, 12);
    expect(parseNumber(`0.${'1'.repeat(MAX_NUMBER_CHARS - 1)}`)).toBeUndefined();
  });

  it('each field is checked against its length limit before it is parsed', () => {
    const [p, ms] = timed(() => readR3(`v=2&samples=${'1'.repeat(1_000_000)}x`));
    expect(ms, 'a million-digit field').toBeLessThan(250);
    expect(p.state.samples).toBe(defaultState(ss.registry).samples);
    expect(texts(p.notices)).toMatch(/Field "samples" is too long \(1000001 characters; at most 64\)/);
  });
});

describe('the 1,425-character link', () => {
  it('a million-digit samples field deflated into a #z=1. link is refused with a notice in under 100 ms, the other fields kept', () => {
    // Five such links (the fastest counts: the first call also compiles the inflater); each
    // is a different link, so that none is served from the page's unpacked-link cache.
    let best = Infinity;
    for (const g of ['0.5,-1', '0.25,-1', '0.75,-1', '0.125,-1', '0.375,-1']) {
      const readable = `v=2&family=lambda_mu&g=${g}&samples=${'1'.repeat(1_000_000)}x`;
      const link = packed(readable);
      expect(link.length).toBeLessThan(1500);
      const [p, ms] = timed(() => readR3(link));
      best = Math.min(best, ms);
      expect(texts(p.notices)).toMatch(/"samples" is too long/);
      expect(p.state.family).toBe('lambda_mu');
      expect(p.state.sets[0]!.global).toEqual(g.split(',').map(Number));
    }
    expect(best, 'the 1,425-character link').toBeLessThan(100);
  });

  it('the same in an S³ link (four fields past their limit) and in state files', () => {
    const big = `${'9'.repeat(200_000)}x`;
    const [p, ms] = timed(() => hashToS3State(`space=s3&v=1&kind=bezier&samples=${big}&t=${big}&speed=${big}&s=${big}`, env));
    expect(ms, 'four long S³ fields').toBeLessThan(250);
    expect(p.notices.filter((n) => n.key === 'tooLong').length).toBe(4);
    // State files: 60,000 digits (3.5 s before) and a full 1 MB file.
    const file = JSON.parse(stateToJson(defaultState(ss.registry))) as { state: Record<string, unknown> };
    for (const digits of [60_000, MAX_IMPORT_BYTES - JSON.stringify(file).length - 16]) {
      const s = structuredClone(file);
      s.state.samples = `${'1'.repeat(digits)}x`;
      const [r, t] = timed(() => jsonToState(JSON.stringify(s), ss.registry));
      expect(t, `a state file with ${digits} digits`).toBeLessThan(250);
      expect(r.ok).toBe(true);
      if (r.ok) expect(texts(r.parsed.notices)).toMatch(/"samples" is too long/);
    }
  });
});

describe('bounded inflation', () => {
  it('a 1.39 MB compressed link is refused by its length, before it is decoded', () => {
    const link = `z=1.${'A'.repeat(1_390_000)}`;
    const [u, ms] = timed(() => unpackHash(link));
    expect(ms).toBeLessThan(50);
    expect(u.hash).toBe('');
    expect(noticeText(u.notice!)).toMatch(/too long \(1390000 characters; at most 786432\)/);
  });

  it('a decompression bomb stops as soon as the output passes 1 MiB', () => {
    // 128 MB of zeros deflate to ~125 KB (≈ 170 KB of base64): under MAX_PACKED, so it is
    // inflated, and must stop early (inflating all of it takes 128 MB).
    const bomb = deflateSync(new Uint8Array(128 << 20), { level: 9 });
    const link = `z=1.${toBase64Url(bomb)}`;
    expect(link.length).toBeLessThan(MAX_PACKED);
    const heap0 = process.memoryUsage().arrayBuffers;
    const [u, ms] = timed(() => unpackHash(link));
    // Inflating all of it takes 128 MB and about a second of CPU; stopping early, a few ms (and
    // some JIT warm-up on a first call).
    expect(ms).toBeLessThan(250);
    expect(process.memoryUsage().arrayBuffers - heap0).toBeLessThan(50 << 20);
    expect(u.hash).toBe('');
    expect(noticeText(u.notice!)).toMatch(/expands to more than 1048576 bytes/);
  });

  it('a payload just under the limit inflates; a readable link past it is refused', () => {
    const readable = `${R3_BASE}&pad=${'x'.repeat(MAX_INFLATED - R3_BASE.length - 10)}`;
    expect(unpackHash(packed(readable)).hash).toBe(readable);
    const long = `${R3_BASE}&pad=${'x'.repeat(MAX_INFLATED)}`;
    const [u, ms] = timed(() => unpackHash(long));
    expect(ms).toBeLessThan(50);
    expect(u.hash).toBe('');
    expect(noticeText(u.notice!)).toMatch(/The link is too long/);
  });

  it('nested, truncated and damaged payloads give a notice, never an exception', () => {
    const inner = packed(R3_BASE);
    const cases = [packed(inner), packed(packed(inner)), inner.slice(0, inner.length / 2), `${inner}!!`, 'z=1.', 'z=1', 'z=2.AAAA', `z=1.${toBase64Url(new Uint8Array([0x78, 0x9c]))}`];
    for (const c of cases) {
      const [p, ms] = timed(() => readR3(c));
      expect(ms).toBeLessThan(50);
      expect(p.state.points.length).toBeGreaterThan(0);
    }
  });

  it('a page unpacks its link once', () => {
    const link = packed(`${R3_BASE}&pad=${'y'.repeat(200_000)}`);
    const [, first] = timed(() => unpackHash(link));
    const [, again] = timed(() => {
      for (let i = 0; i < 50; i++) unpackHash(link);
    });
    expect(again).toBeLessThan(Math.max(5, first * 5));
    const sync = new UrlSync((h) => hashToState(h, ss.registry), stateToHash);
    expect(sync.read(`#${link}`).state.family).toBe('beta');
  });
});

describe('malformed %-escapes', () => {
  it('lang=%E0 and lang=% give the default language and a notice, never a throw', () => {
    for (const bad of ['%E0', '%', '%E0%A4%A', '%zz']) {
      const hash = `#v=2&lang=${bad}`;
      expect(() => hashLang(hash)).not.toThrow();
      expect(hashLang(hash)).toBeUndefined();
      expect(langOf({ search: '', hash })).toBe('en');
      expect(unreadableHashLang(hash)).toBe(bad);
      expect(noticeText(langNotice(hash)!)).toMatch(/language field lang=.* could not be read/);
    }
    expect(langNotice('#v=2&lang=zh')).toBeUndefined();
    expect(hashLang('#v=2&lang=zh')).toBe('zh');
    // The link's other fields are kept, the notice is among them.
    const sync = new UrlSync((h) => hashToState(h, ss.registry), stateToHash);
    const p = sync.read('#v=2&family=lambda_mu&g=0.25,0&lang=%E0');
    expect(p.state.sets[0]!.global).toEqual([0.25, 0]);
    expect(texts(p.notices)).toMatch(/lang=/);
  });

  it('a malformed escape in any field of either link kind costs one notice, the rest kept', () => {
    const r3 = R3_BASE.split('&');
    for (let i = 0; i < r3.length; i++) {
      const parts = [...r3];
      parts[i] = `${parts[i]!.split('=')[0]}=%E0%${i % 2 ? '' : 'G'}`;
      const [p, ms] = timed(() => readR3(parts.join('&')));
      expect(ms).toBeLessThan(50);
      expect(p.state.points.length).toBeGreaterThan(0);
    }
    const s3hash = s3StateToHash(env.defaultState()).split('&');
    for (let i = 0; i < s3hash.length; i++) {
      const parts = [...s3hash];
      parts[i] = `${parts[i]!.split('=')[0]}=%E0%`;
      const [p, ms] = timed(() => hashToS3State(parts.join('&'), env));
      expect(ms).toBeLessThan(50);
      expect(p.state.points.length).toBeGreaterThan(0);
    }
  });
});

describe('field length limits', () => {
  it('every R³ and S³ field at its limit is parsed, past it refused by length; each within 100 ms of CPU', () => {
    const r3Keys = ['v', 'family', 'n', 'pts', 'closed', 'g', 's', 'j', 'g1', 's1', 'j1', 'active', 'sel', 'pt', 'all', 'samples', 'comb', 'cs', 'net', 'x', 'cam'];
    for (const k of r3Keys) {
      const limit = r3FieldLimit(k);
      for (const n of [limit, limit + 1]) {
        const value = `${'7'.repeat(n - 1)}x`;
        const base = ['v=2', 'family=beta', 'n=3'].filter((f) => !f.startsWith(`${k}=`));
        const [p, ms] = timed(() => hashToState([...base, `${k}=${value}`].join('&'), ss.registry));
        expect(ms, k).toBeLessThan(100);
        const tooLong = p.notices.some((x) => x.key === 'tooLong' && x.vars?.field === k);
        expect(tooLong, `${k} at ${n}`).toBe(n > limit);
      }
    }
    const s3Keys = ['v', 'kind', 'q', 'p', 'p1', 'lab', 's', 'proj', 'rot', 'pole', 'samples', 'active', 'seg', 'all', 'poly', 'net', 'grid', 'play', 't', 'speed', 'key', 'pt', 'cam', 'bcam'];
    for (const k of s3Keys) {
      const limit = s3FieldLimit(k);
      for (const n of [limit, limit + 1]) {
        const value = `${'7'.repeat(n - 1)}x`;
        // Set B (p1) is read only after set A (p).
        const base = ['space=s3', 'v=1', ...(k === 'p1' ? ['p=0,0,0'] : [])].filter((f) => !f.startsWith(`${k}=`));
        const [p, ms] = timed(() => hashToS3State([...base, `${k}=${value}`].join('&'), env));
        expect(ms, k).toBeLessThan(50);
        const tooLong = p.notices.some((x) => x.key === 'tooLong' && x.vars?.field === k);
        expect(tooLong, `${k} at ${n}`).toBe(n > limit);
      }
    }
    expect(FIELD_LIMITS.scalar).toBeLessThan(100);
  });
});

describe('hostile link fuzzing with a time budget', () => {
  it('2,000 hostile links (digit runs, fields at and past their limits, escapes, compressible payloads): each within 50 ms of CPU, no exception', () => {
    const r = rng(1425);
    const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
    const keys = R3_BASE.split('&').map((p) => p.split('=')[0]!);
    const run = (n: number): string => pick(['1', '9', '0']).repeat(n);
    const values = [
      () => `${run(10_000 + Math.floor(r() * 200_000))}${pick(['x', '.', 'e', '-', ',', ';', '%'])}`,
      () => `${run(60)}.${run(60)}e${run(30)}x`,
      () => Array.from({ length: 2000 }, () => `${run(40)}x`).join(pick([',', ';'])),
      () => pick(['%E0', '%', '%%', '%E0%A4%A', '%zz', '%00%']),
      () => `${run(r3FieldLimit('pts') - 1)}x`,
      () => '7'.repeat(65),
    ];
    let worst = 0;
    for (let k = 0; k < 2000; k++) {
      const parts = R3_BASE.split('&');
      const i = Math.floor(r() * parts.length);
      parts[i] = `${keys[i]}=${pick(values)()}`;
      const readable = parts.join('&');
      const link = r() < 0.5 ? readable : packed(readable);
      const [p, ms] = timed(() => readR3(link));
      worst = Math.max(worst, ms);
      expect(p.state.points.length).toBeGreaterThan(0);
    }
    expect(worst).toBeLessThan(50);
  });
});

describe('state files with wrong JSON types', () => {
  it('display "x" (and every container of a wrong type) gives the refusal message, not an exception', () => {
    const r3 = JSON.parse(stateToJson(defaultState(ss.registry))) as { state: Record<string, unknown> };
    for (const [key, value] of [['display', 'x'], ['display', [1]], ['display', null], ['camera', 'x'], ['camera', 3], ['sets', 'x'], ['sets', [1]], ['sets', [null]]] as [string, unknown][]) {
      const doc = structuredClone(r3);
      doc.state[key] = value;
      const r = jsonToState(JSON.stringify(doc), ss.registry);
      expect(r.ok, key).toBe(false);
      if (!r.ok) expect(r.error).toMatch(new RegExp(`not a valid state: "${key.replace(/[[\]]/g, '\\$&')}(\\[0\\])?" should be an (object|array)`));
    }
    const s3doc = JSON.parse(s3StateToJson(env.defaultState())) as { state: Record<string, unknown> };
    for (const key of ['display', 'camera', 'bodyCamera', 'sets']) {
      const doc = structuredClone(s3doc);
      doc.state[key] = 'x';
      const r = jsonToS3State(JSON.stringify(doc), env);
      expect(r.ok, key).toBe(false);
      if (!r.ok) expect(r.error).toMatch(/not a valid state/);
    }
  });

  it('wrong JSON types for every key: the refusal message or notices, never a throw, within 50 ms', () => {
    const wrong: unknown[] = ['x', 3, -1e308, true, null, [], [[]], {}, { a: 1 }, ['x', 1], [[1, 2, 3, 'x']], '1'.repeat(100_000) + 'x', [[null]], { length: 3 }];
    const r3 = JSON.parse(stateToJson(defaultState(ss.registry))) as { state: Record<string, unknown> };
    const s3doc = JSON.parse(s3StateToJson(env.defaultState())) as { state: Record<string, unknown> };
    for (const [doc, read] of [
      [r3, (t: string) => jsonToState(t, ss.registry)],
      [s3doc, (t: string) => jsonToS3State(t, env)],
    ] as const) {
      const nested = (o: Record<string, unknown>, prefix = ''): string[] =>
        Object.entries(o).flatMap(([k, v]) => [prefix + k, ...(typeof v === 'object' && v !== null && !Array.isArray(v) ? nested(v as Record<string, unknown>, `${prefix}${k}.`) : [])]);
      for (const path of nested(doc.state)) {
        for (const w of wrong) {
          const d = structuredClone(doc);
          const keys = path.split('.');
          let o = d.state;
          for (const k of keys.slice(0, -1)) o = o[k] as Record<string, unknown>;
          o[keys.at(-1)!] = w;
          const [res, ms] = timed(() => read(JSON.stringify(d)));
          expect(ms, path).toBeLessThan(50);
          if (res.ok) expect(res.parsed.state).toBeDefined();
          else expect(res.error).toMatch(/nothing was changed/);
        }
      }
    }
  });

  it('a top-level version, format or state of a wrong type is refused', () => {
    for (const doc of [{ format: FORMAT, version: {}, state: 'x' }, { format: [FORMAT], state: {} }, { format: FORMAT, space: {}, state: {} }]) {
      const r = jsonToState(JSON.stringify(doc), ss.registry);
      expect(r.ok).toBe(false);
    }
  });
});
