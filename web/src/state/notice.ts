/**
 * The link parsers' notices as data — a key of the link tables (`i18n/link.en.ts`,
 * `link.zh.ts`), its values and its kind — and their text in the page's language. The parsers
 * never write prose: a page renders each notice with `noticeText` when it shows it, so a
 * Chinese page says in Chinese what was wrong with a link.
 *
 * A value is a number, a string shown as written (field names, symbols, user text quoted by
 * `show`), a phrase (another key with its own values: "segment 2 of set B") or a family (its
 * name is shown in the page's language).
 */
import { familyName, LINK, loadLinkTables, translator, unreadableHashLang, type LinkKey } from '../i18n';
import { show } from './fields';

export { LINK, loadLinkTables, type LinkKey };
const lt = translator(LINK);

/** A phrase placed inside a notice. */
export interface Phrase {
  key: LinkKey;
  vars?: Record<string, NoticeValue>;
}
/** A curve family, shown by its name in the page's language. */
export interface FamilyRef {
  family: string;
  name: string;
}
export type NoticeValue = string | number | Phrase | FamilyRef;

export interface LinkNotice extends Phrase {
  /** 'info' for what is not a problem (an older link was upgraded); 'warning' otherwise. */
  kind: 'info' | 'warning';
}

/** A warning notice. */
export const warn = (key: LinkKey, vars?: Record<string, NoticeValue>): LinkNotice => ({ key, vars, kind: 'warning' });
/** An informational notice. */
export const info = (key: LinkKey, vars?: Record<string, NoticeValue>): LinkNotice => ({ key, vars, kind: 'info' });
/** A phrase for a notice's value. */
export const phrase = (key: LinkKey, vars?: Record<string, NoticeValue>): Phrase => ({ key, vars });
/** A family for a notice's value. */
export const familyRef = (f: { id: string; name: string }): FamilyRef => ({ family: f.id, name: f.name });

function valueText(v: NoticeValue): string | number {
  if (typeof v === 'string' || typeof v === 'number') return v;
  if ('family' in v) return familyName({ id: v.family, name: v.name });
  return noticeText(v);
}

/** The text of a notice (or phrase) in the page's language (once `loadLinkTables` has resolved). */
export function noticeText(n: Phrase): string {
  const vars: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(n.vars ?? {})) vars[k] = valueText(v);
  return lt(n.key, vars);
}

/** The notice for a link whose `lang` field cannot be decoded (the page is then shown in its
 * default language), if it has one. */
export function langNotice(hash: string): LinkNotice | undefined {
  const bad = unreadableHashLang(hash);
  return bad === undefined ? undefined : warn('badLang', { text: show(bad) });
}
