/** The teaching page's string tables and their lookup (see ./index.ts for the language). */
import { translator, type Tables } from './index';
import { TEACH_EN } from './teach.en';
import { TEACH_ZH } from './teach.zh';

export type TeachKey = keyof typeof TEACH_EN;
export const TEACH: Tables<TeachKey> = { en: TEACH_EN, zh: TEACH_ZH };

/** The teaching page's text in the current language. */
export const tt = translator(TEACH);
