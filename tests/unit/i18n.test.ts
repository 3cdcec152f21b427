/**
 * The language tables (web/src/i18n/): en and zh have the same keys and placeholders, the
 * Chinese tables are translated, every key the code uses exists, the language is read from
 * the URL as documented, and every formula of the teaching page (display TeX and the inline
 * `$…$` of both languages) typesets with KaTeX.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import katex from 'katex';
import { beforeAll, describe, expect, it } from 'vitest';
import type { ShapeSplines } from '../../web/src/core/api';
import { familyName, format, hashLang, lang, langOf, loadTables, presetLabel, setLang, stripHashLang, t, UI, withLang } from '../../web/src/i18n';
import { FAMILY_ZH, PRESET_ZH } from '../../web/src/i18n/names.zh';
import { TEACH, tt } from '../../web/src/i18n/teach';
import { LINK } from '../../web/src/state/notice';
import { PRESETS } from '../../web/src/presets';
import { buildS3Presets } from '../../web/src/presets_s3';
import { SECTIONS } from '../../web/src/teach/index';
import { localizeTex, tokens } from '../../web/src/teach/render';
import type { Block, FigureSpec } from '../../web/src/teach/types';
import { loadCore, loadS3Core } from './wasm';

// The Chinese tables are a chunk a page loads when it needs them.
beforeAll(() => loadTables('zh'));

const SRC = resolve(import.meta.dirname, '../../web/src');
const CJK = /[\u3400-\u9fff]/;
const placeholders = (s: string): string[] => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!).sort();

/** zh values that may equal the en ones: language names and pure formulas / symbols. */
const SAME_IN_BOTH = new Set(['lang.en', 'lang.zh', 's11.fig.lambda', 's11.fig.mu', 's11.fig.flat', 's31.gb.fig.n5']);

let ss: ShapeSplines;
beforeAll(async () => {
  ss = await loadCore();
});

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** Literals that are not UI prose: the product's name, metadata inside exported files, a developer error. */
const ALLOWED_LITERALS = new Set(["'Shape Splines'", "'Shape Splines orientation'"]);
/** A string literal: '…', "…" or a template (\u0060…\u0060) on one line. */
const LIT = String.raw`(?:'[^'\n]*'|\u0060[^\u0060\n]*\u0060|"[^"\n]*")`;
const LITERAL_RULES: [string, RegExp][] = [
  // An English label passed to lil-gui directly.
  ['lil-gui name', new RegExp(String.raw`\.name\(${LIT}\)`, 'g')],
  ['lil-gui folder', new RegExp(String.raw`addFolder\(${LIT}\)`, 'g')],
  // Messages, texts, titles and accessible names written as literals.
  ['message', new RegExp(String.raw`(?:notices\.show|notify|\.push)\(\s*${LIT}`, 'g')],
  ['text', new RegExp(String.raw`(?:textContent|innerText|\.title|\.placeholder|\.alt)\s*=\s*${LIT}`, 'g')],
  ['attribute', new RegExp(String.raw`setAttribute\(\s*'(?:aria-label|aria-description|title|placeholder|alt)'\s*,\s*${LIT}`, 'g')],
  ['error', new RegExp(String.raw`\berror:\s*${LIT}`, 'g')],
  // Any literal holding an English sentence (three words or more).
  ['sentence', new RegExp(String.raw`(?:'[A-Za-z][a-z]+(?: [A-Za-z,.’()-]+){2,}[^'\n]*'|\u0060[A-Za-z][a-z]+(?: [A-Za-z,.’()-]+){2,}[^\u0060\n]*\u0060)`, 'g')],
];

/** English prose written as a literal in source code (outside comments): `rule: literal`, once per literal. */
function literalProblems(text: string): string[] {
  const code = text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/^\s*\/\/.*$/gm, '').replace(/\s\/\/ .*$/gm, '');
  const found = new Map<string, string>();
  for (const [rule, re] of LITERAL_RULES) {
    for (const m of code.matchAll(re)) {
      const quoted = new RegExp(`${LIT}\\s*\\)?$`).exec(m[0])?.[0].replace(/\s*\)$/, '') ?? m[0];
      // Literals without words (symbols such as '×' or '⚠', placeholders, markup only) are not prose.
      if (!/[A-Za-z]{2}/.test(quoted.replace(/\$\{[^}]*\}/g, '').replace(/<[^>]*>/g, ''))) continue;
      if (ALLOWED_LITERALS.has(quoted)) continue;
      if (!found.has(quoted)) found.set(quoted, rule);
    }
  }
  return [...found].map(([quoted, rule]) => `${rule}: ${quoted}`);
}

/** Every figure and every block of the teaching page. */
const blocks: Block[] = SECTIONS.flatMap((s) => s.blocks);
const figures: FigureSpec[] = blocks.flatMap((b) => (b.kind === 'figure' ? [b.figure] : []));

describe('tables', () => {
  for (const [name, tables] of [
    ['UI', UI],
    ['teaching page', TEACH],
    ['share-link notices', LINK],
  ] as const) {
    it(`${name}: en and zh have the same keys, non-empty, with the same placeholders`, () => {
      const en = tables.en as Record<string, string>;
      const zh = tables.zh as Record<string, string>;
      expect(Object.keys(zh).sort()).toEqual(Object.keys(en).sort());
      for (const k of Object.keys(en)) {
        expect(en[k]!.trim(), k).not.toBe('');
        expect(zh[k]!.trim(), k).not.toBe('');
        expect(placeholders(zh[k]!), k).toEqual(placeholders(en[k]!));
      }
    });

    it(`${name}: the Chinese table is translated`, () => {
      const en = tables.en as Record<string, string>;
      const zh = tables.zh as Record<string, string>;
      for (const k of Object.keys(en)) {
        if (SAME_IN_BOTH.has(k)) continue;
        expect(zh[k], `${k} is not translated`).not.toBe(en[k]);
        // Outside formulas, a translated text has Chinese characters (or is a symbol-only label).
        const prose = zh[k]!.replace(/\$[^$]*\$/g, '');
        if (/[A-Za-z]{3,}/.test(en[k]!.replace(/\$[^$]*\$/g, '').replace(/\{\w+\}/g, '').replace(/\b(Wu|Xia|Liu|Tan|Xu|Wang|Bézier|Bernstein|Shape|Splines)\b/g, ''))) {
          expect(prose, `${k} has no Chinese text`).toMatch(CJK);
        }
      }
    });
  }

  it('every registry family and every preset has a Chinese name', () => {
    for (const f of ss.registry.families) {
      expect(FAMILY_ZH[f.id]?.name, f.id).toMatch(CJK);
      expect(FAMILY_ZH[f.id]?.summary, f.id).toMatch(CJK);
    }
    for (const p of PRESETS) expect(PRESET_ZH[p.id], p.id).toMatch(CJK);
    expect(Object.keys(FAMILY_ZH).sort()).toEqual(ss.registry.families.map((f) => f.id).sort());
  });

  it('English names come from the registry and the presets, Chinese from the tables', () => {
    const f = ss.registry.family('gamma')!;
    setLang('en');
    expect(familyName(f)).toBe(f.name);
    expect(presetLabel(PRESETS[0]!)).toBe(PRESETS[0]!.label);
    setLang('zh');
    expect(familyName(f)).toBe(FAMILY_ZH.gamma!.name);
    expect(presetLabel(PRESETS[0]!)).toBe(PRESET_ZH[PRESETS[0]!.id]);
    setLang('en');
  });
});

describe('keys used in the code exist', () => {
  const sources = files(SRC).map((p) => ({ p, text: readFileSync(p, 'utf8') }));
  const uiKeys = new Set(Object.keys(UI.en));
  const teachKeys = new Set(Object.keys(TEACH.en));

  it('t(…) and tt(…) calls, and key literals in ternaries', () => {
    let seen = 0;
    for (const { p, text } of sources) {
      if (p.includes(`${join('i18n', '')}`) && /\.(en|zh)\.ts$/.test(p)) continue;
      // Direct calls: t('key' / tt('key'.
      for (const m of text.matchAll(/\b(tt|t)\(\s*'([^']+)'/g)) {
        seen++;
        const keys = m[1] === 'tt' ? teachKeys : uiKeys;
        expect(keys.has(m[2]!), `${p}: ${m[1]}('${m[2]}')`).toBe(true);
      }
      // Keys chosen by a condition: t(cond ? 'a' : 'b', …).
      for (const m of text.matchAll(/\bt\(\s*[^'()]+\?\s*'([^']+)'\s*:\s*'([^']+)'/g)) {
        seen++;
        expect(uiKeys.has(m[1]!), `${p}: ${m[1]}`).toBe(true);
        expect(uiKeys.has(m[2]!), `${p}: ${m[2]}`).toBe(true);
      }
    }
    expect(seen).toBeGreaterThan(100);
  });

  it('the app files route their strings through the tables', () => {
    // Every file of the app's user-facing code: panels, figures, scenes, link state, exports, pages.
    const dirs = ['ui', 'figure', 'scene', 'state', 'export', 'pages'];
    const checked = sources.filter(({ p }) => dirs.some((d) => p.startsWith(join(SRC, d, ''))));
    expect(checked.length).toBeGreaterThan(30);
    expect(checked.flatMap(({ p, text }) => literalProblems(text).map((m) => `${p.slice(SRC.length + 1)} ${m}`))).toEqual([]);
  });

  it('the string check finds English literals and lets symbols, markup and comments pass', () => {
    const bad = [
      "folder.add(m, 'x').name('Family');",
      "gui.addFolder('Display');",
      "notices.show('Something went wrong', 'error');",
      "notices.show(`The file ${name} is bad`, 'error');",
      "figure.notify(\"Copied\");",
      "el.textContent = 'Drag to orbit';",
      "b.title = 'Reset';",
      "el.setAttribute('aria-label', 'Dismiss message');",
      "return { ok: false, error: 'Not a state' };",
      "const msg = 'the curve is undefined here';",
    ];
    for (const code of bad) expect(literalProblems(code), code).toHaveLength(1);
    const good = [
      "close.textContent = '×';",
      "d.textContent = `⚠ ${l}`;",
      "out.push('</svg>');",
      "notices.show(t('figure.opened', { file }), 'info');",
      "// A comment that says a whole sentence in English.",
      "/** Doc comments say what code does in English. */",
      "el.className = 'notice notice-info';",
      "const brand = 'Shape Splines';",
    ];
    for (const code of good) expect(literalProblems(code), code).toEqual([]);
  });

  it('every key of every teaching section exists, in both languages', () => {
    const used: string[] = [];
    for (const s of SECTIONS) {
      used.push(s.title);
      for (const b of s.blocks) {
        if (b.kind === 'p' || b.kind === 'h3' || b.kind === 'note') used.push(b.key);
        else if (b.kind === 'list') used.push(...b.keys);
        else if (b.kind === 'erratum') used.push(b.title, b.why);
        else if (b.kind === 'figure') used.push(b.figure.caption, ...b.figure.choices.map((c) => c.label));
      }
    }
    for (const b of blocks) {
      const texs = b.kind === 'math' ? [b.tex] : b.kind === 'erratum' ? [b.printed ?? '', b.corrected] : [];
      for (const tex of texs) for (const m of tex.matchAll(/\\T\{([\w.-]+)\}/g)) used.push(m[1]!);
    }
    expect(used.length).toBeGreaterThan(150);
    for (const k of used) {
      expect(teachKeys.has(k), k).toBe(true);
      expect((TEACH.zh as Record<string, string>)[k], k).toBeTruthy();
    }
  });

  it('the sections are the thesis’s, in order, and every figure state exists', async () => {
    expect(SECTIONS.map((s) => s.number)).toEqual(['1.1', '1.2', '2.1', '2.2', '3.1', '3.2', '3.4']);
    expect(new Set(figures.map((f) => f.id)).size).toBe(figures.length);
    const s3Presets = buildS3Presets((await loadS3Core()).examples).map((p) => p.id);
    for (const f of figures) {
      if (f.space === 's3') for (const c of f.choices) expect(s3Presets, `${f.id}/${c.id}`).toContain(c.preset);
      else {
        for (const c of f.choices) {
          const fam = ss.registry.family(c.preset.family);
          expect(fam, `${f.id}/${c.id}`).toBeDefined();
          expect(ss.registry.validPointCount(fam!, c.preset.degree, c.preset.points.length, c.preset.closed ?? false), `${f.id}/${c.id}`).toBe(true);
        }
      }
    }
    // Every section has at least one live figure; the S³ sections an S³ one.
    for (const s of SECTIONS) {
      const figs = s.blocks.filter((b) => b.kind === 'figure');
      expect(figs.length, s.number).toBeGreaterThan(0);
      if (s.number.startsWith('3.') && s.number !== '3.1') expect(figs.every((b) => b.kind === 'figure' && b.figure.space === 's3'), s.number).toBe(true);
    }
  });
});

describe('formulas typeset', () => {
  const render = (tex: string, display: boolean): string => katex.renderToString(tex, { displayMode: display, throwOnError: true, strict: 'ignore' });

  it('every display formula and erratum, in both languages', () => {
    let n = 0;
    for (const l of ['en', 'zh'] as const) {
      setLang(l);
      for (const b of blocks) {
        const texs = b.kind === 'math' ? [b.tex] : b.kind === 'erratum' ? [...(b.printed ? [b.printed] : []), b.corrected] : [];
        for (const tex of texs) {
          const local = localizeTex(tex);
          expect(local).not.toMatch(/\\T\{/);
          expect(() => render(local, true), tex).not.toThrow();
          n++;
        }
      }
    }
    setLang('en');
    expect(n).toBeGreaterThan(100);
  });

  it('every inline formula of every text, in both languages', () => {
    let n = 0;
    for (const table of [TEACH.en, TEACH.zh] as Record<string, string>[]) {
      for (const [k, text] of Object.entries(table)) {
        expect((text.match(/\$/g) ?? []).length % 2, `${k}: unbalanced $`).toBe(0);
        for (const tok of tokens(text)) {
          if (tok.kind !== 'math') continue;
          expect(() => render(tok.value, false), `${k}: ${tok.value}`).not.toThrow();
          n++;
        }
      }
    }
    expect(n).toBeGreaterThan(300);
  });

  it('prose is split into text, bold and math', () => {
    expect(tokens('a $x^2$ **b $y$** c')).toEqual([
      { kind: 'text', value: 'a ' },
      { kind: 'math', value: 'x^2' },
      { kind: 'text', value: ' ' },
      { kind: 'bold', value: 'b $y$' },
      { kind: 'text', value: ' c' },
    ]);
  });
});

describe('language selection', () => {
  it('reads lang from the query, then the hash; English by default', () => {
    expect(langOf({ search: '?lang=zh', hash: '' })).toBe('zh');
    expect(langOf({ search: '?lang=zh-CN', hash: '' })).toBe('zh');
    expect(langOf({ search: '', hash: '#v=2&family=beta&lang=zh' })).toBe('zh');
    expect(langOf({ search: '', hash: '#lang=zh' })).toBe('zh');
    expect(langOf({ search: '?lang=en', hash: '#lang=zh' })).toBe('en');
    expect(langOf({ search: '', hash: '' })).toBe('en');
    expect(langOf({ search: '?lang=fr', hash: '#s2-1' })).toBe('en');
    expect(hashLang('#s1-2')).toBeUndefined();
  });

  it('strips lang from a state hash and sets it in the query', () => {
    expect(stripHashLang('#v=2&lang=zh&family=beta')).toBe('#v=2&family=beta');
    expect(stripHashLang('#lang=zh')).toBe('#');
    expect(stripHashLang('#v=2&g=1,0')).toBe('#v=2&g=1,0');
    expect(withLang('https://h/p/index.html#v=2&lang=zh&g=1', 'zh')).toBe('https://h/p/index.html?lang=zh#v=2&g=1');
    expect(withLang('https://h/p/teach.html?lang=zh#s2-1', 'en')).toBe('https://h/p/teach.html#s2-1');
  });

  it('t() looks up the current language and fills placeholders', () => {
    setLang('en');
    expect(lang()).toBe('en');
    expect(t('figure.cannotUse', { name: 'Beta', n: 3 })).toBe('Beta cannot use 3 control points.');
    expect(tt('page.figure', { n: 4 })).toBe('Figure 4');
    setLang('zh');
    expect(t('panel.family')).toBe('曲线族');
    expect(tt('page.figure', { n: 4 })).toBe('图 4');
    expect(localizeTex(String.raw`\T{tex.cubic}\ x`)).toBe(String.raw`\text{三次：}\ x`);
    setLang('en');
    expect(format('{a} and {b}', { a: 1 })).toBe('1 and {b}');
  });
});
