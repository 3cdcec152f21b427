/**
 * The prologue both link readers share (`state/url.ts` for R³, `state/s3url.ts` for S³): the
 * hash as fields, each read with its length limit (a longer value is dropped, with a `tooLong`
 * notice), and the 0/1 flags.
 */
import { show } from './fields';
import { warn, type LinkKey, type LinkNotice } from './notice';

export interface LinkFields {
  /** The fields as parsed. */
  readonly q: URLSearchParams;
  /** Field `k`'s value; undefined when absent or longer than its limit (then with a notice). */
  get(k: string): string | undefined;
  /** Field `k` as a 0/1 flag; anything else gives a `notFlag` notice and `fallback`. */
  flag(k: string, fallback: boolean): boolean;
}

/**
 * `hash` (with or without its `#`) as link fields, limited per field by `limit`; notices go to
 * `notices`. Undefined when there is nothing to read: an empty hash (no notice), or one that
 * cannot be parsed (the notice `unreadable`) — the caller then returns its defaults.
 */
export function linkFields(hash: string, limit: (k: string) => number, notices: LinkNotice[], unreadable: LinkKey): LinkFields | undefined {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (raw.trim() === '') return undefined;
  let q: URLSearchParams;
  try {
    q = new URLSearchParams(raw);
  } catch {
    notices.push(warn(unreadable));
    return undefined;
  }
  const get = (k: string): string | undefined => {
    const value = q.get(k);
    if (value === null) return undefined;
    const max = limit(k);
    if (value.length > max) {
      notices.push(warn('tooLong', { field: k, length: value.length, max }));
      return undefined;
    }
    return value;
  };
  const flag = (k: string, fallback: boolean): boolean => {
    const t = get(k);
    if (t === undefined) return fallback;
    if (t === '1' || t === '0') return t === '1';
    notices.push(warn('notFlag', { field: k, text: show(t), fallback: fallback ? 1 : 0 }));
    return fallback;
  };
  return { q, get, flag };
}
