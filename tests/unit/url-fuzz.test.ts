/**
 * 10⁴+ random and mutated share links through the state parser: truncated, wrong version,
 * wrong types, huge arrays, script and HTML strings. No exception; the result is always a
 * valid state (the core accepts it); valid fields are kept; what was dropped is said.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines } from '../../web/src/core/api';
import { CurveSampler } from '../../web/src/core/sampler';
import { PRESETS } from '../../web/src/presets';
import { UrlSync } from '../../web/src/pages/urlSync';
import { unpackHash } from '../../web/src/state/link';
import { noticeText } from '../../web/src/state/notice';
import { defaultState, withPreset, type ViewState } from '../../web/src/state/schema';
import { hashToState, stateToHash } from '../../web/src/state/url';
import { loadCore } from './wasm';
import { rng } from './rng';

let ss: ShapeSplines;
beforeAll(async () => {
  ss = await loadCore();
});

const HOSTILE = [
  '<script>alert(1)</script>', '"><img src=x onerror=alert(1)>', 'javascript:alert(1)', '${alert(1)}', '__proto__',
  'constructor', 'NaN', 'Infinity', '-Infinity', '1e999', '-0', '0x10', '١٢', '', ' ', ';;;;', ',,,', '%00', '%E0%A4%A', '\u202e',
];

function mutate(hash: string, r: () => number): string {
  const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
  const parts = hash.split('&');
  switch (Math.floor(r() * 9)) {
    case 0: // truncate anywhere
      return hash.slice(0, Math.floor(r() * hash.length));
    case 1: // wrong version
      return hash.replace(/v=\d+/, `v=${pick(['0', '1', '3', '99', 'x', '-1', '2.5', ''])}`);
    case 2: { // replace one value by a hostile string
      const i = Math.floor(r() * parts.length);
      const [k] = parts[i]!.split('=');
      parts[i] = `${k}=${encodeURIComponent(pick(HOSTILE))}`;
      return parts.join('&');
    }
    case 3: { // huge array
      const i = Math.floor(r() * parts.length);
      const [k] = parts[i]!.split('=');
      parts[i] = `${k}=${Array.from({ length: 1 + Math.floor(r() * 5000) }, () => (r() * 1e6).toFixed(2)).join(r() < 0.5 ? ',' : ';')}`;
      return parts.join('&');
    }
    case 4: // unknown / duplicated fields
      return `${hash}&${pick(['x', 'evil', 'g', 'pts', 'family', 'onload'])}=${encodeURIComponent(pick(HOSTILE))}`;
    case 5: // drop a field
      parts.splice(Math.floor(r() * parts.length), 1);
      return parts.join('&');
    case 6: { // flip characters
      const a = hash.split('');
      for (let k = 0; k < 1 + r() * 6; k++) a[Math.floor(r() * a.length)] = pick(['=', '&', ';', ',', '-', '.', 'e', '9', '#', '%']);
      return a.join('');
    }
    case 7: // a damaged compressed payload
      return `z=1.${Array.from({ length: Math.floor(r() * 80) }, () => pick('ABCDEFabcdef0123456789-_'.split(''))).join('')}`;
    default: // wrong types everywhere
      return parts.map((p) => (r() < 0.3 ? `${p.split('=')[0]}=${pick(HOSTILE)}` : p)).join('&');
  }
}

describe('URL fuzz', () => {
  it('10 000 mutated links never throw and always give a state the core accepts', () => {
    const r = rng(7);
    const seeds = [defaultState(ss.registry), ...PRESETS.map((p) => withPreset(ss.registry, defaultState(ss.registry), p.state))].map(stateToHash);
    const sampler = new CurveSampler();
    const sync = new UrlSync<ViewState>((h) => hashToState(h, ss.registry), stateToHash);
    let withNotices = 0;
    for (let k = 0; k < 10_000; k++) {
      const link = mutate(seeds[k % seeds.length]!, r);
      const unpacked = unpackHash(link);
      const { state, notices } = hashToState(unpacked.hash, ss.registry);
      if (notices.length || unpacked.notice) withNotices++;
      // Every notice has a text: no placeholder left unfilled, nothing empty.
      for (const n of [...notices, ...(unpacked.notice ? [unpacked.notice] : [])]) {
        const text = noticeText(n);
        expect(text.trim()).not.toBe('');
        expect(text, n.key).not.toMatch(/\{\w+\}/);
      }
      // The parsed state is valid for the core, set by set.
      sampler.setFamily(state.family, state.degree);
      sampler.setTopology(state.points.length, state.closed);
      sampler.setPoints(state.points);
      for (const set of state.sets) {
        sampler.setParams(set.global);
        sampler.setSegmentParams(set.segment);
        sampler.setJointParams(set.joint);
        sampler.samplePoints(8);
      }
      // And it round-trips through the pages' path (hash, compressed when long, and back).
      const back = sync.read(sync.hashOf(state));
      expect(back.state).toEqual(state);
      expect(back.notices).toEqual([]);
    }
    expect(withNotices).toBeGreaterThan(5000);
  });

  it('keeps the valid fields of a link with one hostile field', () => {
    const good = withPreset(ss.registry, defaultState(ss.registry), PRESETS[0]!.state);
    for (const h of HOSTILE) {
      const link = `${stateToHash(good)}&family=${encodeURIComponent(h)}`.replace(/family=lambda_mu&/, '');
      const { state, notices } = hashToState(link, ss.registry);
      expect(state.points).toEqual(good.points);
      expect(state.sets).toEqual(good.sets);
      if (h !== '') expect(notices.map(noticeText).join('\n')).toContain('Unknown curve family');
    }
  });
});
