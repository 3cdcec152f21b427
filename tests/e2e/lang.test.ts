/**
 * The Chinese tables are a chunk of their own (web/src/i18n/zh.ts): an English page never
 * fetches it and still names 中文 in its language switch; a Chinese page (app, S³ app, embed,
 * teaching page) fetches it before it renders and shows its interface in Chinese.
 */

import { describe, expect, it } from 'vitest';
import { openPage, useSite } from './harness';


const site = useSite();


const CJK = /[\u4e00-\u9fff]/;
const zhChunk = (paths: readonly string[]): boolean => paths.some((p) => /\/assets\/zh-[^/]*\.js$/.test(p));

/** Opens `path` (relative to the site) and returns the paths it requested and its panels' (or sections') titles. */
async function visit(path: string): Promise<{ requested: string[]; title: string; errors: string[] }> {
  const from = site.served.requests.length;
  const { page, errors } = await openPage(site.browser, site.url + path);
  expect(await page.evaluate(() => document.body.dataset.ready)).toBe('true');
  const title = (await page.locator(path.startsWith('teach') ? 'h2' : '.lil-gui .lil-title').allTextContents()).join(' | ');
  const switchText = await page.locator('.lang-switch').first().textContent();
  expect(switchText).toContain('中文');
  expect(switchText).toContain('English');
  await page.context().close();
  return { requested: site.served.requests.slice(from), title, errors };
}

describe('language tables', () => {
  it('an English page does not fetch the Chinese tables', async () => {
    for (const path of ['', '#space=s3&v=1', 'teach.html']) {
      const { requested, title, errors } = await visit(path);
      expect(zhChunk(requested), path).toBe(false);
      expect(title, path).not.toMatch(CJK);
      expect(errors).toEqual([]);
    }
  });

  it('a Chinese page fetches them and shows its interface in Chinese', async () => {
    for (const path of ['?lang=zh', '?lang=zh#space=s3&v=1', 'teach.html?lang=zh', 'index.html#lang=zh']) {
      const { requested, title, errors } = await visit(path);
      expect(zhChunk(requested), path).toBe(true);
      expect(title, path).toMatch(CJK);
      expect(errors).toEqual([]);
    }
  });
});
