/**
 * Languages: English (the default) and Chinese (中文). The language is chosen by the URL only —
 * `?lang=zh` in the query string, or `lang=zh` as an `&`-separated field of the hash — and the
 * page's language switch navigates to the same page with `?lang=…` set (the hash, i.e. the
 * state or the section, is kept). Nothing is stored or sent anywhere.
 *
 * Strings live in per-language tables with the same keys (the compiler checks it: the zh
 * tables are typed `Record<key of the en table, string>`, and tests/unit/i18n.test.ts checks it
 * again at run time). `t(key, vars)` looks a key up in the UI table and fills `{name}`
 * placeholders; `translator(tables)` makes such a lookup for another table pair (the teaching
 * page's prose).
 *
 * The Chinese tables of the app (UI, names, link notices) are a chunk of their own (./zh.ts):
 * a page awaits `loadTables()` before it renders, which fetches them only for a Chinese page
 * (a missing key falls back to English).
 */
import { UI_EN } from './ui.en';
import type { LINK_EN } from './link.en';

export type Lang = 'en' | 'zh';
export const LANGS: readonly Lang[] = ['en', 'zh'];
/** The value of `<html lang>` per language. */
export const HTML_LANG: Record<Lang, string> = { en: 'en', zh: 'zh-CN' };

export type UiKey = keyof typeof UI_EN;
export type Vars = Record<string, string | number>;

/** Reads a language code ('zh', 'zh-CN', 'en', …); undefined for anything else. */
export function parseLang(code: string | null | undefined): Lang | undefined {
  const c = (code ?? '').trim().toLowerCase();
  if (c === 'zh' || c.startsWith('zh-') || c === 'cn') return 'zh';
  if (c === 'en' || c.startsWith('en-')) return 'en';
  return undefined;
}

/** The raw value of a hash's `lang` field ('#a=1&lang=zh' → 'zh'), if any. */
function hashLangField(hash: string): string | undefined {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  for (const part of raw.split('&')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq) === 'lang') return part.slice(eq + 1);
  }
  return undefined;
}

/** `decodeURIComponent` that gives undefined for a malformed escape ('%E0', '%') instead of
 * throwing: this runs while the page's modules load, before any error handler exists. */
function decodeOrUndefined(text: string): string | undefined {
  try {
    return decodeURIComponent(text);
  } catch {
    return undefined;
  }
}

/** The `lang` field of a hash ('#a=1&lang=zh'), if any and readable. */
export function hashLang(hash: string): Lang | undefined {
  const field = hashLangField(hash);
  return field === undefined ? undefined : parseLang(decodeOrUndefined(field));
}

/** The raw text of a hash's `lang` field when it cannot be decoded (a malformed %-escape);
 * undefined when the field is absent or readable. The pages say so in a notice. */
export function unreadableHashLang(hash: string): string | undefined {
  const field = hashLangField(hash);
  return field !== undefined && decodeOrUndefined(field) === undefined ? field : undefined;
}

/** The hash without its `lang` field (the rest unchanged). */
export function stripHashLang(hash: string): string {
  const sharp = hash.startsWith('#');
  const raw = sharp ? hash.slice(1) : hash;
  if (!/(^|&)lang=/.test(raw)) return hash;
  const kept = raw.split('&').filter((p) => !p.startsWith('lang='));
  return `${sharp ? '#' : ''}${kept.join('&')}`;
}

/** The language a URL selects: `?lang=` first, then the hash's `lang=`, else English. */
export function langOf(url: { search: string; hash: string }): Lang {
  return parseLang(new URLSearchParams(url.search).get('lang')) ?? hashLang(url.hash) ?? 'en';
}

let current: Lang = typeof location === 'undefined' ? 'en' : langOf(location);

/** The page's language. */
export function lang(): Lang {
  return current;
}

/** Sets the language (tests, and pages that re-render in place). */
export function setLang(l: Lang): void {
  current = l;
}

/** Fills `{name}` placeholders. */
export function format(text: string, vars?: Vars): string {
  if (!vars) return text;
  return text.replace(/\{(\w+)\}/g, (m, k: string) => (k in vars ? String(vars[k]) : m));
}

/** A table pair: English complete; Chinese complete once loaded (see `loadTables`). */
export type Tables<K extends string> = { en: Record<K, string>; zh: Partial<Record<K, string>> };

/** A lookup over a pair of tables, in the current language. */
export function translator<K extends string>(tables: Tables<K>): (key: K, vars?: Vars) => string {
  return (key, vars) => format(tables[current][key] ?? tables.en[key] ?? key, vars);
}

export const UI: Tables<UiKey> = { en: UI_EN, zh: {} };
export type LinkKey = keyof typeof LINK_EN;
/**
 * The link parsers' notices (state/notice.ts): English once `loadLinkTables` has loaded it (a
 * chunk of its own, fetched only when a page has a notice to show), Chinese with `loadTables`.
 */
export const LINK: Tables<LinkKey> = { en: {} as Record<LinkKey, string>, zh: {} };
let linkLoaded: Promise<void> | undefined;
/** Loads the English link-notice table (see `LINK`); never rejects (a later call retries). */
export function loadLinkTables(): Promise<void> {
  linkLoaded ??= import('./link.en').then(
    (m) => void Object.assign(LINK.en, m.LINK_EN),
    () => {
      linkLoaded = undefined;
    },
  );
  return linkLoaded;
}
/** Chinese names of the families (by id) and the presets (by id), once loaded. */
const FAMILY_ZH: Record<string, { name: string; summary: string } | undefined> = {};
const PRESET_ZH: Record<string, string | undefined> = {};

/** The Chinese composition of the core's errors and phrases (./errors.zh.ts), once loaded. */
export const ZH_ERRORS: { curveError?: (e: import('../core/errors').CurveError) => string | undefined; phrase?: (text: string) => string } = {};

let zhLoaded: Promise<void> | undefined;
/**
 * Loads the tables of language `l` (the page's by default); English is always there. Never
 * rejects: if the Chinese chunk cannot be fetched the page stays in English.
 */
export function loadTables(l: Lang = current): Promise<void> {
  if (l === 'en') return Promise.resolve();
  zhLoaded ??= import('./zh').then(
    (zh) => {
      Object.assign(UI.zh, zh.UI_ZH);
      Object.assign(LINK.zh, zh.LINK_ZH);
      Object.assign(FAMILY_ZH, zh.FAMILY_ZH);
      Object.assign(PRESET_ZH, zh.PRESET_ZH);
      ZH_ERRORS.curveError = zh.curveErrorZh;
      ZH_ERRORS.phrase = zh.zhPhraseOf;
    },
    () => {
      // The chunk did not load: the page shows English rather than nothing; a later call retries.
      zhLoaded = undefined;
    },
  );
  return zhLoaded;
}

/** The app's UI strings in the current language. */
export const t = translator(UI);

/** A family's display name and one-line summary (English: the registry's own text). */
export function familyName(f: { id: string; name: string }): string {
  return (current === 'zh' && FAMILY_ZH[f.id]?.name) || f.name;
}
export function familySummary(f: { id: string; summary: string }): string {
  return (current === 'zh' && FAMILY_ZH[f.id]?.summary) || f.summary;
}
/** A preset's label (English: the label in presets.ts). */
export function presetLabel(p: { id: string; label: string }): string {
  return (current === 'zh' && PRESET_ZH[p.id]) || p.label;
}

/**
 * A URL (relative to the current page, or absolute) with the language set: `lang` in the
 * query for Chinese, removed for English (the default); a `lang` field in the hash is removed.
 */
export function withLang(href: string, l: Lang, base = typeof location === 'undefined' ? 'http://localhost/' : location.href): string {
  const u = new URL(href, base);
  if (l === 'en') u.searchParams.delete('lang');
  else u.searchParams.set('lang', l);
  u.hash = stripHashLang(u.hash);
  return u.href;
}

/** A relative link to another page of the site in the current language ('./teach.html', …). */
export function pageLink(page: string, hash = ''): string {
  const q = current === 'en' ? '' : `?lang=${current}`;
  return `${page}${q}${hash ? `#${hash.replace(/^#/, '')}` : ''}`;
}

/** Applies the language to the document: `<html lang>`. */
export function applyDocumentLang(): void {
  document.documentElement.lang = HTML_LANG[current];
}
