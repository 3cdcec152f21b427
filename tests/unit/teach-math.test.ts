/**
 * The teaching page's formulas typeset at build time (build/teachMath.ts): every formula the
 * page shows — each display formula and erratum of every section, each `$…$` of every text,
 * found here by walking the page's own blocks and tokenising its prose as the page does — has
 * its HTML in both languages' tables; no `style` attribute is left (the page's CSP allows no
 * inline style) and every class made from one has its rule; the words of `\T{…}` are the
 * language's.
 */
import { describe, expect, it } from 'vitest';
import { mathKey, markupTree, typesetFrom, type MathNode } from '../../build/teachMath';
import { SECTIONS } from '../../web/src/teach/index';
import { TEACH_EN } from '../../web/src/i18n/teach.en';
import { TEACH_ZH } from '../../web/src/i18n/teach.zh';
import { tokens } from '../../web/src/teach/render';
import type { Block } from '../../web/src/teach/types';

const words = { en: TEACH_EN as Record<string, string>, zh: TEACH_ZH as Record<string, string> };
const out = typesetFrom(SECTIONS, words);

/** Every element of a tree, depth first. */
function* elements(n: MathNode): Generator<[string, Record<string, string> | 0]> {
  if (typeof n === 'string') return;
  yield [n[0], n[1]];
  for (const c of n.slice(2) as MathNode[]) yield* elements(c);
}
const classesOf = (n: MathNode) => [...elements(n)].flatMap(([, a]) => (a && a.class ? a.class.split(' ') : []));

/** The formulas the page asks for: display ones from the blocks, inline ones from the prose (bold nested). */
function wanted(): string[] {
  const keys = new Set<string>();
  const prose = (text: string): void => {
    for (const t of tokens(text)) {
      if (t.kind === 'math') keys.add(mathKey(t.value, false));
      else if (t.kind === 'bold') prose(t.value);
    }
  };
  for (const table of [words.en, words.zh]) for (const v of Object.values(table)) prose(v);
  for (const s of SECTIONS)
    for (const b of s.blocks as Block[]) {
      if (b.kind === 'math') keys.add(mathKey(b.tex, true));
      if (b.kind === 'erratum') {
        keys.add(mathKey(b.corrected, true));
        if (b.printed) keys.add(mathKey(b.printed, true));
      }
    }
  return [...keys];
}

describe('formulas typeset at build time', () => {
  it('every formula of the page, in both languages, as KaTeX HTML and MathML', () => {
    const keys = wanted();
    expect(keys.length).toBeGreaterThan(300);
    for (const lang of ['en', 'zh'] as const) {
      const missing = keys.filter((k) => out.tables[lang][k] === undefined);
      expect(missing, lang).toEqual([]);
      for (const k of keys) {
        const tree = out.tables[lang][k]!;
        const els = [...elements(tree)];
        expect(els[0]![0], k).toBe('span');
        expect(classesOf(tree)[0], k).toMatch(/^katex(-display)?$/);
        expect(els.some(([t]) => t === 'math'), k).toBe(true);
        expect(classesOf(tree), k).not.toContain('katex-error');
      }
    }
  });

  it('no style attribute is left, and each class made from one has its rule', () => {
    const rules = new Set([...out.css.matchAll(/\.katex \.(ks[0-9a-z]+)\{/g)].map((m) => m[1]));
    expect(rules.size).toBeGreaterThan(50);
    for (const lang of ['en', 'zh'] as const) {
      for (const tree of Object.values(out.tables[lang])) {
        for (const [, a] of elements(tree)) expect(a !== 0 && 'style' in a).toBe(false);
        for (const c of classesOf(tree).filter((c) => /^ks[0-9a-z]+$/.test(c))) expect(rules.has(c), c).toBe(true);
      }
    }
    // A rule keeps the declarations of its style, each as strong as the inline style was.
    expect(out.css).toMatch(/\.katex \.ks[0-9a-z]+\{height:[0-9.]+em!important\}/);
  });

  it('\\T{key} is the word of the page’s language', () => {
    const key = Object.keys(out.tables.en).find((k) => /\\T\{tex\.cubic\}/.test(k));
    expect(key).toBeDefined();
    expect(JSON.stringify(out.tables.zh[key!])).toContain('三次');
    expect(JSON.stringify(out.tables.en[key!])).not.toContain('三次');
  });

  it('markup becomes the same tree of elements and texts (entities decoded, empty elements closed)', () => {
    expect(markupTree('<span class="a b"><math xmlns="m"><mi>x</mi><mo>&lt;</mo><mspace width="1em"/></math>a&amp;b&#x27;</span>')).toEqual([
      'span',
      { class: 'a b' },
      ['math', { xmlns: 'm' }, ['mi', 0, 'x'], ['mo', 0, '<'], ['mspace', { width: '1em' }]],
      "a&b'",
    ]);
    expect(() => markupTree('<span><b></span>')).toThrow();
  });
});
