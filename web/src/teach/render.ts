/**
 * Text and formulas of the teaching page. Formulas were typeset by KaTeX at build time
 * (build/teachMath.ts) from this page's own static TeX — never from anything a user or a link
 * supplies — and their elements are built as they come into view; prose is inserted as text
 * nodes. No HTML string is parsed.
 *
 * - Prose: `$…$` is inline TeX, `**…**` bold; everything else is text.
 * - TeX: `\T{key}` is a word of the current language (`\text{…}` of the teaching table's key),
 *   so that display formulas need no per-language copies.
 */
import { tt, type TeachKey } from '../i18n/teach';
import { deferTypeset } from './lazyMath';
import { buildMath, mathTree } from './mathTable';

/** Replaces `\T{key}` by `\text{<translation>}`. */
export function localizeTex(tex: string): string {
  return tex.replace(/\\T\{([\w.-]+)\}/g, (_, key: string) => `\\text{${tt(key as TeachKey)}}`);
}

/**
 * Typesets TeX into `el` (KaTeX HTML + MathML), when its turn comes (teach/lazyMath.ts: at
 * once near the first screen, otherwise in short background slices). `katex.render` builds DOM nodes directly —
 * no HTML string is parsed. A TeX error is reported, never hidden.
 */
export function typeset(el: HTMLElement, tex: string, display: boolean): void {
  deferTypeset(el, tex, (e, t) => typesetNow(e, t, display));
}

/** Builds the build-time typesetting of `tex` into `el` at once (see {@link typeset}). A formula
 * missing from the table (not in the sources the build reads) is reported, never hidden. */
export function typesetNow(el: HTMLElement, tex: string, display: boolean): void {
  const tree = mathTree(tex, display);
  if (tree === undefined) {
    el.textContent = tex;
    el.classList.add('tex-error');
    console.error(`the formula ${JSON.stringify(tex)} was not typeset at build time (build/teachMath.ts reads the sections and the teaching tables)`);
    return;
  }
  // KaTeX's output of the page's own TeX, made at build time with trust: false, as elements.
  el.replaceChildren(buildMath(tree));
}

/** Splits prose into text, bold and inline-math pieces. */
export function tokens(text: string): { kind: 'text' | 'bold' | 'math'; value: string }[] {
  const out: { kind: 'text' | 'bold' | 'math'; value: string }[] = [];
  const re = /\$([^$]+)\$|\*\*([^*]+)\*\*/g;
  let last = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    if (m.index > last) out.push({ kind: 'text', value: text.slice(last, m.index) });
    if (m[1] !== undefined) out.push({ kind: 'math', value: m[1] });
    else out.push({ kind: 'bold', value: m[2]! });
    last = m.index + m[0].length;
  }
  if (last < text.length) out.push({ kind: 'text', value: text.slice(last) });
  return out;
}

/** Appends prose with inline formulas to `el`. */
export function rich(el: HTMLElement, text: string): HTMLElement {
  for (const tok of tokens(text)) {
    if (tok.kind === 'text') el.append(document.createTextNode(tok.value));
    else if (tok.kind === 'bold') {
      const b = document.createElement('strong');
      rich(b, tok.value);
      el.append(b);
    } else {
      const span = document.createElement('span');
      span.className = 'math-inline';
      typeset(span, tok.value, false);
      el.append(span);
    }
  }
  return el;
}

/** A display formula, scrolling sideways on its own when wider than the page. */
export function displayMath(tex: string, tag?: string): HTMLElement {
  const box = document.createElement('div');
  box.className = 'math-display';
  const inner = document.createElement('div');
  inner.className = 'math-body';
  typeset(inner, tex, true);
  box.append(inner);
  if (tag) {
    const n = document.createElement('span');
    n.className = 'math-tag';
    n.textContent = `(${tag})`;
    box.append(n);
  }
  return box;
}
