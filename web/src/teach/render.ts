/**
 * Text and formulas of the teaching page. Formulas are typeset by KaTeX from the bundled
 * package (no network), which builds their DOM nodes itself from this page's static TeX;
 * prose is inserted as text nodes. No HTML string is ever parsed.
 *
 * - Prose: `$…$` is inline TeX, `**…**` bold; everything else is text.
 * - TeX: `\T{key}` is a word of the current language (`\text{…}` of the teaching table's key),
 *   so that display formulas need no per-language copies.
 */
import katex from 'katex';
import { tt, type TeachKey } from '../i18n/teach';
import { deferTypeset } from './lazyMath';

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

/** Typesets TeX into `el` at once (see {@link typeset}). */
export function typesetNow(el: HTMLElement, tex: string, display: boolean): void {
  try {
    katex.render(localizeTex(tex), el, { displayMode: display, throwOnError: true, output: 'htmlAndMathml', strict: 'ignore', trust: false });
  } catch (e) {
    el.textContent = tex;
    el.classList.add('tex-error');
    console.error(`KaTeX could not typeset ${JSON.stringify(tex)}: ${e instanceof Error ? e.message : String(e)}`);
  }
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
