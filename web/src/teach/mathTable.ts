/**
 * The teaching page's formulas as KaTeX typeset them at build time (build/teachMath.ts): one
 * table per language, loaded before the page is built. A formula is a tree of elements, built
 * here with the DOM's own constructors — no HTML string is parsed.
 */
export type MathNode = string | [string, Record<string, string> | 0, ...MathNode[]];

let table: Readonly<Record<string, MathNode>> = {};

/** Loads the formulas of `lang` (Chinese and English are chunks of their own). */
export async function loadMath(lang: 'en' | 'zh'): Promise<void> {
  table = (lang === 'zh' ? await import('virtual:teach-math/zh') : await import('virtual:teach-math/en')).default;
}

/** The tree of `tex` (as written in the page's sources), or undefined. */
export function mathTree(tex: string, display: boolean): MathNode | undefined {
  return table[`${display ? 'D' : 'I'}${tex}`];
}

const NS: Record<string, string> = { math: 'http://www.w3.org/1998/Math/MathML', svg: 'http://www.w3.org/2000/svg' };

/** The DOM of a tree: MathML and SVG elements in their namespaces, text as text nodes. */
export function buildMath(n: MathNode, ns?: string): Node {
  if (typeof n === 'string') return document.createTextNode(n);
  const [tag, attrs, ...children] = n;
  const inNs = NS[tag] ?? ns;
  const el = inNs ? document.createElementNS(inNs, tag) : document.createElement(tag);
  if (attrs) for (const [k, v] of Object.entries(attrs)) if (k !== 'xmlns') el.setAttribute(k, v);
  for (const c of children) el.append(buildMath(c, inNs));
  return el;
}
