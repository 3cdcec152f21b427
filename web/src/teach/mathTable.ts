/**
 * The teaching page's formulas as KaTeX typeset them at build time (build/teachMath.ts): one
 * table per language, loaded before the page is built.
 */
let table: Readonly<Record<string, string>> = {};

/** Loads the formulas of `lang` (Chinese and English are chunks of their own). */
export async function loadMath(lang: 'en' | 'zh'): Promise<void> {
  table = (lang === 'zh' ? await import('virtual:teach-math/zh') : await import('virtual:teach-math/en')).default;
}

/** KaTeX's HTML + MathML for `tex` (as written in the page's sources), or undefined. */
export function mathHtml(tex: string, display: boolean): string | undefined {
  return table[`${display ? 'D' : 'I'}${tex}`];
}
