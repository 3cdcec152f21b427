/**
 * The teaching page's formulas, typeset by KaTeX at build time (issue 18: no typesetting in
 * the browser). The page's TeX is static: the display formulas and errata of its sections
 * (web/src/teach/s*.ts) and the `$…$` of its prose (web/src/i18n/teach.*.ts). This plugin
 * serves `virtual:teach-math/en` and `virtual:teach-math/zh`, each a table from a formula's
 * key (`D` or `I` for display or inline, then its TeX as written, `\T{key}` and all) to
 * KaTeX's HTML + MathML for that language (`\T{key}` replaced by the language's word, as
 * web/src/teach/render.ts `localizeTex` does). The page loads the table of its language and
 * builds each formula's elements as it comes into view (web/src/teach/lazyMath.ts).
 *
 * Every formula of those sources is typeset, with `throwOnError`: a TeX error fails the build.
 */
import { fileURLToPath } from 'node:url';
import katex from 'katex';
import { runnerImport, type Plugin } from 'vite';

const PREFIX = 'virtual:teach-math/';
/** The stylesheet of the formulas' styles (imported by the page's entry). */
const CSS_ID = 'virtual:teach-math.css';
export const LANGS = ['en', 'zh'] as const;
/**
 * A formula as DOM to build, not HTML to parse (the page parses no HTML string: the
 * front-end lint forbids every HTML sink): a text, or [tag, attributes or 0, ...children].
 */
export type MathNode = string | [string, Record<string, string> | 0, ...MathNode[]];
type Table = Record<string, MathNode>;

const ENTITIES: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };
const decode = (t: string): string =>
  t.replace(/&(#x[0-9a-fA-F]+|#[0-9]+|[a-z]+);/g, (m, e: string) =>
    e[0] === '#' ? String.fromCodePoint(e[1] === 'x' ? parseInt(e.slice(2), 16) : Number(e.slice(1))) : (ENTITIES[e] ?? m),
  );

/** KaTeX's markup (well-formed: double-quoted attributes, `/>` for empty elements) as a tree. */
export function markupTree(html: string): MathNode {
  const root: [string, 0, ...MathNode[]] = ['#root', 0];
  const stack: unknown[][] = [root];
  const tag = /<(\/?)([a-zA-Z][\w:-]*)((?:\s+[\w:-]+="[^"]*")*)\s*(\/?)>/g;
  let at = 0;
  for (let m = tag.exec(html); m; m = tag.exec(html)) {
    if (m.index > at) stack.at(-1)!.push(decode(html.slice(at, m.index)));
    at = m.index + m[0].length;
    const [, close, name, attrText, selfClose] = m as unknown as [string, string, string, string, string];
    if (close) {
      const open = stack.pop() as [string, unknown];
      if (!open || open[0] !== name) throw new Error(`KaTeX markup: </${name}> closes ${String(open?.[0])}`);
      continue;
    }
    const attrs: Record<string, string> = {};
    for (const a of attrText.matchAll(/([\w:-]+)="([^"]*)"/g)) attrs[a[1]!] = decode(a[2]!);
    const el: [string, Record<string, string> | 0, ...MathNode[]] = [name, Object.keys(attrs).length ? attrs : 0];
    stack.at(-1)!.push(el);
    if (!selfClose) stack.push(el);
  }
  if (at < html.length) stack.at(-1)!.push(decode(html.slice(at)));
  if (stack.length !== 1 || root.length !== 3) throw new Error('KaTeX markup: not one closed element');
  return root[2]!;
}

/** The key of a formula in the tables. */
export const mathKey = (tex: string, display: boolean): string => `${display ? 'D' : 'I'}${tex}`;

const src = (p: string) => fileURLToPath(new URL(`../web/src/${p}`, import.meta.url));

/** Every formula of the page's sources: its TeX and whether it is displayed. */
function collect(sections: unknown, tables: Record<string, string>[]): [string, boolean][] {
  const out = new Map<string, [string, boolean]>();
  const walk = (o: unknown): void => {
    if (Array.isArray(o)) o.forEach(walk);
    else if (o && typeof o === 'object') {
      for (const [k, v] of Object.entries(o)) {
        if ((k === 'tex' || k === 'printed' || k === 'corrected') && typeof v === 'string') out.set(mathKey(v, true), [v, true]);
        else walk(v);
      }
    }
  };
  walk(sections);
  for (const t of tables) for (const v of Object.values(t)) for (const m of String(v).matchAll(/\$([^$]+)\$/g)) out.set(mathKey(m[1]!, false), [m[1]!, false]);
  return [...out.values()];
}

/**
 * The page's Content-Security-Policy allows no inline style (`style-src 'self'`), and KaTeX's
 * HTML sets struts, raises and widths in `style` attributes. Each distinct style becomes a
 * class of a stylesheet served with the page (`!important`: as strong as the inline style
 * was against KaTeX's own rules); no `style` attribute is left.
 */
function classify(html: string, styles: Map<string, string>): string {
  const cls = (style: string): string => {
    let c = styles.get(style);
    if (c === undefined) styles.set(style, (c = `ks${styles.size.toString(36)}`));
    return c;
  };
  const out = html
    .replace(/class="([^"]*)" style="([^"]*)"/g, (_, c: string, st: string) => `class="${c} ${cls(st)}"`)
    .replace(/ style="([^"]*)"/g, (_, st: string) => ` class="${cls(st)}"`);
  if (/\sstyle=/.test(out)) throw new Error('a KaTeX style attribute was left in a teaching-page formula');
  return out;
}

/** The stylesheet of the classes {@link classify} made. */
function stylesheet(styles: Map<string, string>): string {
  const rules: string[] = [];
  for (const [style, c] of styles) {
    const decls = style
      .split(';')
      .map((d) => d.trim())
      .filter(Boolean)
      .map((d) => `${d}!important`);
    rules.push(`.katex .${c}{${decls.join(';')}}`);
  }
  return rules.join('\n');
}

export interface Typeset {
  tables: Record<(typeof LANGS)[number], Table>;
  css: string;
}

/** Typesets every formula of `sections` and the two teaching tables, for each language. */
export function typesetFrom(sections: unknown, words: Record<(typeof LANGS)[number], Record<string, string>>): Typeset {
  const formulas = collect(sections, [words.en, words.zh]);
  const out = { en: {} as Table, zh: {} as Table };
  const styles = new Map<string, string>();
  for (const lang of LANGS) {
    for (const [tex, display] of formulas) {
      const local = tex.replace(/\\T\{([\w.-]+)\}/g, (_, k: string) => {
        const w = words[lang][k];
        if (w === undefined) throw new Error(`teaching page formula ${JSON.stringify(tex)}: no word ${k} in the ${lang} table`);
        return `\\text{${w}}`;
      });
      const html = katex.renderToString(local, { displayMode: display, throwOnError: true, output: 'htmlAndMathml', strict: 'ignore', trust: false });
      out[lang][mathKey(tex, display)] = markupTree(classify(html, styles));
    }
  }
  return { tables: out, css: stylesheet(styles) };
}

async function typesetAll(): Promise<Typeset> {
  const opts = { configFile: false as const, logLevel: 'silent' as const };
  const [{ module: idx }, { module: en }, { module: zh }] = await Promise.all([
    runnerImport<{ SECTIONS: unknown }>(src('teach/index.ts'), opts),
    runnerImport<{ TEACH_EN: Record<string, string> }>(src('i18n/teach.en.ts'), opts),
    runnerImport<{ TEACH_ZH: Record<string, string> }>(src('i18n/teach.zh.ts'), opts),
  ]);
  return typesetFrom(idx.SECTIONS, { en: en.TEACH_EN, zh: zh.TEACH_ZH });
}

export function teachMath(): Plugin {
  let tables: ReturnType<typeof typesetAll> | undefined;
  return {
    name: 'shape-splines-teach-math',
    resolveId: (id) => (id.startsWith(PREFIX) || id === CSS_ID ? `\0${id}` : undefined),
    async load(id) {
      if (id === `\0${CSS_ID}`) {
        tables ??= typesetAll();
        return (await tables).css;
      }
      if (!id.startsWith(`\0${PREFIX}`)) return undefined;
      const lang = id.slice(PREFIX.length + 1) as (typeof LANGS)[number];
      if (!LANGS.includes(lang)) throw new Error(`unknown teaching-page language ${lang}`);
      tables ??= typesetAll();
      // A JSON string parsed once: faster for the engine than an object literal this large.
      return `export default JSON.parse(${JSON.stringify(JSON.stringify((await tables).tables[lang]))});`;
    },
    // The dev server: an edit of the page's text or sections typesets again.
    handleHotUpdate({ file }) {
      if (/web\/src\/(teach|i18n)\//.test(file)) tables = undefined;
    },
  };
}
