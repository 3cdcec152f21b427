/**
 * A core error's message in the page's language. The core writes the English message and sets
 * the error's fields (`web/src/core/errors.ts`); in Chinese the message is composed from those
 * fields by ./errors.zh.ts (in the Chinese chunk, installed by `loadTables`), the core's labels
 * and phrases translated where its table knows them (kept in English where it does not: a
 * rarely seen technical phrase is better left as written than guessed).
 */
import { isCurveError } from '../core/errors';
import { lang, ZH_ERRORS } from './index';

/** The text to show for anything a call threw: a CurveError in the page's language, or the error's own message. */
export function errorMessage(e: unknown): string {
  if (isCurveError(e) && lang() === 'zh') return ZH_ERRORS.curveError?.(e) ?? e.message;
  return e instanceof Error ? e.message : String(e);
}

/** A label or phrase of the core in Chinese once the Chinese tables are loaded (as written before). */
export function zhPhrase(text: string): string {
  return ZH_ERRORS.phrase?.(text) ?? text;
}
