/**
 * Every Chinese table of the app, in one chunk of its own: a page loads it (`loadTables` in
 * ./index.ts) only when its language is Chinese, so an English page does not download it.
 */
export { UI_ZH } from './ui.zh';
export { FAMILY_ZH, PRESET_ZH } from './names.zh';
export { LINK_ZH } from './link.zh';
export { curveErrorZh, zhPhraseOf } from './errors.zh';
