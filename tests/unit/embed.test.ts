/**
 * The Embed dialog's snippet (web/src/ui/embedDialog.ts) and the S³ presets in Chinese: the
 * embed URL carries exactly the chosen controls, plots and language, malformed ids are
 * dropped and the markup is escaped; the translated preset set labels are valid labels and
 * survive a link round trip.
 */
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { loadTables, setLang } from '../../web/src/i18n';
import { buildS3Presets, defaultS3State, s3Env, withS3Preset } from '../../web/src/presets_s3';
import { hashToS3State, isValidLabel, s3StateToHash } from '../../web/src/state/s3';
import { embedSnippet, embedUrl } from '../../web/src/ui/embedDialog';
import { loadS3Core } from './wasm';

// The Chinese tables are a chunk a page loads when it needs them.
beforeAll(() => loadTables('zh'));

afterEach(() => setLang('en'));

describe('embed snippet', () => {
  const base = 'https://example.org/ss/embed.html';
  it('writes the chosen controls (also none), plots and language into the query', () => {
    expect(embedUrl(base, 'v=2&family=lambda_mu', { width: 640, height: 420, controls: ['lambda', 'mu'], plots: [] })).toBe(`${base}?controls=lambda,mu#v=2&family=lambda_mu`);
    expect(embedUrl(base, 'h', { width: 1, height: 1, controls: [], plots: ['basis', 'torsion'], lang: 'zh' })).toBe(`${base}?controls=&plots=basis,torsion&lang=zh#h`);
    expect(embedUrl(base, 'h', { width: 1, height: 1, controls: ['seg-lambda1'], plots: ['body'], lang: 'en' })).toBe(`${base}?controls=seg-lambda1&plots=body#h`);
    // Ids that are not data-control ids never reach the URL.
    expect(embedUrl(base, 'h', { width: 1, height: 1, controls: ['mu', 'a b', '"><x', ''], plots: ['x&y'] })).toBe(`${base}?controls=mu#h`);
  });

  it('escapes the src and localizes the title', () => {
    const s = embedSnippet(base, 'v=2&family=beta', { width: 500, height: 300, controls: ['beta1'], plots: ['curvature'] });
    expect(s).toBe(
      `<iframe src="${base}?controls=beta1&amp;plots=curvature#v=2&amp;family=beta" width="500" height="300" style="border:0" title="Shape Splines figure" loading="lazy" sandbox="allow-scripts allow-popups allow-popups-to-escape-sandbox"></iframe>`,
    );
    // The isolated sandbox is the default; allow-same-origin only when asked for.
    expect(embedSnippet(base, 'h', { width: 1, height: 1, controls: [], plots: [], sandbox: 'same-origin' })).toContain('sandbox="allow-scripts allow-same-origin allow-popups allow-popups-to-escape-sandbox"');
    expect(embedSnippet(base, 'a"b<c', { width: 1, height: 1, controls: [], plots: [] })).toContain('#a&quot;b&lt;c"');
    setLang('zh');
    expect(embedSnippet(base, 'h', { width: 1, height: 1, controls: [], plots: [] })).toContain('title="Shape Splines 图形"');
  });
});

describe('S³ presets in Chinese', () => {
  it('translate labels and notes; their set labels are valid and survive a link', async () => {
    const api = await loadS3Core();
    const en = buildS3Presets(api.examples);
    setLang('zh');
    const zh = buildS3Presets(api.examples);
    expect(zh.map((p) => p.id)).toEqual(en.map((p) => p.id));
    const env = s3Env(api);
    for (const [i, p] of zh.entries()) {
      expect(p.label, p.id).not.toBe(en[i]!.label);
      expect(p.note, p.id).toMatch(/[\u3400-\u9fff]/);
      expect(p.state.sets.map((s) => s.params)).toEqual(en[i]!.state.sets.map((s) => s.params));
      for (const s of p.state.sets) expect(isValidLabel(s.label), s.label).toBe(true);
      const state = withS3Preset(defaultS3State(zh), p.state);
      const back = hashToS3State(s3StateToHash(state), env);
      expect(back.notices, p.id).toEqual([]);
      expect(back.state.sets.map((s) => s.label)).toEqual(state.sets.map((s) => s.label));
    }
    expect(zh.find((p) => p.id === 'ex3')!.state.sets.map((s) => s.label)).toEqual(['A (本文取值)', 'B (本文取值)', 'C (本文取值, 逐段不同)']);
    expect(zh.find((p) => p.id === 'ex1-caption')!.state.sets.map((s) => s.label)).toContain('B (图注)');
  });
});
