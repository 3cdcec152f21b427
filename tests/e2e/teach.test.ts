/**
 * The teaching page (teach.html): every section and figure in both languages (a pixel check
 * per figure), KaTeX formulas (bundled fonts, no raw TeX, no console errors, nothing from
 * another origin), the language switch and `lang=zh` (also in the app), every figure's
 * "open in the app" link reproducing its state, and the 360 px layout. Screenshots are saved
 * under test-results/ (teach-*.png).
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { BASE_PATH, openPage, settle, useSite, SHOTS, onR3, onS3, onTeach, exposedSpace } from './harness';
import { analyse, pixelStats } from './pixels';


const FIGURES = ['fig-1-1', 'fig-1-2', 'fig-2-1', 'fig-2-2', 'fig-3-1-1', 'fig-3-1-2', 'fig-3-2', 'fig-3-4'];
const SECTIONS = ['s1-1', 's1-2', 's2-1', 's2-2', 's3-1', 's3-2', 's3-4'];
const site = useSite();

/** Scrolls a figure into view and waits until its component has mounted. */
async function mountFigure(page: Page, id: string): Promise<void> {
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction((i) => ['ready', 'error'].includes(document.getElementById(i)!.dataset.state!), id, { timeout: 30_000 });
  expect(await page.locator(`#${id}`).getAttribute('data-state'), `${id} did not start`).toBe('ready');
  await settle(page);
}

/** The figure's curve view (the first viewport: R³ view, or the projected S³ view). */
const curveView = (page: Page, id: string) => page.locator(`#${id} .viewport`).first();

/** The pixel check of a figure's curve view ('ok' or what is wrong), retried while it draws. */
async function drawn(page: Page, id: string): Promise<string> {
  let verdict = '';
  for (let attempt = 0; attempt < 8; attempt++) {
    verdict = pixelStats(await analyse(await curveView(page, id).screenshot()));
    if (verdict === 'ok') break;
    await settle(page);
  }
  return verdict;
}

/** Text of the page outside the KaTeX output. */
const proseText = (page: Page) =>
  page.evaluate(() => {
    const main = document.getElementById('teach-main')!.cloneNode(true) as HTMLElement;
    for (const k of main.querySelectorAll('.katex, .figure-host')) k.remove();
    return main.textContent ?? '';
  });

describe('teaching page', () => {
  it('walks through the thesis in order, with KaTeX formulas, no raw TeX, no errors, nothing external', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}teach.html`);
    expect(await page.locator('.teach-section').evaluateAll((s) => s.map((x) => x.id))).toEqual(SECTIONS);
    expect(await page.locator('.teach-section h2 .section-number').allTextContents()).toEqual(['§1.1', '§1.2', '§2.1', '§2.2', '§3.1', '§3.2', '§3.4']);
    expect(await page.locator('.teach-toc a').count()).toBe(SECTIONS.length);
    // Formulas are KaTeX output (HTML and MathML), with no TeX error and no TeX left in the text.
    const katexCount = await page.locator('.katex').count();
    expect(katexCount).toBeGreaterThan(300);
    expect(await page.locator('.math-display .katex-display').count()).toBeGreaterThan(60);
    expect(await page.locator('.katex-mathml').count()).toBe(katexCount);
    expect(await page.locator('.tex-error').count()).toBe(0);
    // At desktop width no display formula needs its own scroll bar.
    const scrolling = await page.evaluate(() =>
      [...document.querySelectorAll('.math-body')].filter((b) => b.scrollWidth > b.clientWidth + 1).map((b) => b.querySelector('annotation')?.textContent?.slice(0, 60)),
    );
    expect(scrolling).toEqual([]);
    const text = await proseText(page);
    expect(text).not.toMatch(/\\[a-zA-Z]+|\$|\*\*/);
    expect(text).toContain('λμ-B');
    // Every erratum shows a corrected formula; the ones with the printed form show it too.
    const errata = page.locator('.erratum');
    expect(await errata.count()).toBeGreaterThanOrEqual(20);
    expect(await page.locator('.erratum .erratum-row.corrected .katex').count()).toBe(await errata.count());
    expect(await page.locator('#erratum-beta-squared .printed').textContent()).toContain('β');
    // KaTeX's fonts come from the bundle and load.
    const fonts = await page.evaluate(async () => {
      await document.fonts.ready;
      await document.fonts.load('16px KaTeX_Main');
      await document.fonts.load('italic 16px KaTeX_Math');
      return [...document.fonts].filter((f) => f.family.replace(/"/g, '').startsWith('KaTeX') && f.status === 'loaded').map((f) => f.family);
    });
    expect(fonts.length).toBeGreaterThanOrEqual(2);
    // Figures mount when they scroll into view: they start pending.
    expect(await page.locator('.teach-figure').evaluateAll((f) => f.map((x) => x.id))).toEqual(FIGURES);
    expect(await page.locator('#fig-3-4').getAttribute('data-state')).toBe('pending');
    for (const id of FIGURES) await mountFigure(page, id);
    expect(errors).toEqual([]);
    expect(site.served.requests.filter((r) => !r.startsWith(BASE_PATH))).toEqual([]);
    await page.context().close();
  }, 180_000);

  for (const lang of ['en', 'zh'] as const) {
    it(`every teaching figure renders (pixel check) — ${lang === 'en' ? 'English' : 'Chinese'}`, async () => {
      const { page, errors } = await openPage(site.browser, `${site.url}teach.html${lang === 'zh' ? '?lang=zh' : ''}`);
      expect(await page.evaluate(() => document.documentElement.lang)).toBe(lang === 'zh' ? 'zh-CN' : 'en');
      for (const id of FIGURES) {
        await mountFigure(page, id);
        expect(await drawn(page, id), `${id} (${lang})`).toBe('ok');
        await page.locator(`#${id}`).screenshot({ path: join(SHOTS, `teach-${lang}-${id}.png`) });
        // Reduced controls: the family / kind chooser and the export actions are not shown.
        expect(await page.locator(`#${id} [data-control="family"]`).isVisible()).toBe(false);
        expect(await page.locator(`#${id} [data-control="kind"]`).isVisible()).toBe(false);
        expect(await page.locator(`#${id} [data-control="share"]`).isVisible()).toBe(false);
        // Each figure overlays its parameter sets and has an "open in the app" link.
        expect(await onTeach(page, id, (f) => f.getState().sets.length)).toBeGreaterThan(0);
        expect(await page.locator(`#${id} a.teach-open`).getAttribute('href')).toMatch(/^\.\/index\.html/);
      }
      // The figures' panels speak the page's language.
      const panelTitles = await page.locator('#fig-1-1 .lil-title').allTextContents();
      expect(panelTitles).toContain(lang === 'en' ? 'Shape parameters' : '形状参数');
      expect(await page.locator('#fig-1-1 > figcaption').innerText()).toContain(lang === 'en' ? 'Figure 1' : '图 1');
      expect(errors).toEqual([]);
      await page.context().close();
    }, 180_000);
  }

  it('a figure that fails — WebGL refused at its start, or an error in one of its actions — leaves the page and the other figures working', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}teach.html`);
    // A browser that refuses one more WebGL context (its limit reached) while the flag is set.
    await page.evaluate(() => {
      const w = window as unknown as { __refuseWebGL?: boolean };
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (w.__refuseWebGL && type.startsWith('webgl')) return null;
        return (original as (this: HTMLCanvasElement, ...a: unknown[]) => RenderingContext | null).call(this, type, ...rest);
      } as typeof original;
    });
    await mountFigure(page, 'fig-1-1');
    await mountFigure(page, 'fig-1-2');
    expect(await page.locator('#fig-2-1').getAttribute('data-state')).toBe('pending');
    await page.evaluate(() => ((window as unknown as { __refuseWebGL?: boolean }).__refuseWebGL = true));
    await page.locator('#fig-2-1').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => document.getElementById('fig-2-1')!.dataset.state === 'error', null, { timeout: 30_000 });
    await page.evaluate(() => ((window as unknown as { __refuseWebGL?: boolean }).__refuseWebGL = false));
    const failed = await page.locator('#fig-2-1 .figure-error').innerText();
    expect(failed).toMatch(/could not start/);
    expect(failed).toMatch(/WebGL/);
    // An action of figure 1-2 throws: the page says so, in a message that can be dismissed.
    // (Back near the viewport first: a figure far off-screen is suspended, without a live view.)
    await mountFigure(page, 'fig-1-2');
    // (Its WebGL draw calls throw: the next render of the figure fails, as a bug in it would.)
    await page.evaluate(() => {
      const gl = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
      for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) {
        const original = gl[name]!;
        gl[name] = function (this: WebGL2RenderingContext, ...a: unknown[]) {
          if ((this.canvas as HTMLCanvasElement).closest?.('#fig-1-2')) throw new Error('forced failure in figure 1-2');
          return original.apply(this, a);
        };
      }
    });
    await page.locator('#fig-1-2 .figure-choices button[data-choice="liu_tan_quartic"]').click();
    const message = page.locator('.page-messages .notice-error');
    await message.first().waitFor({ timeout: 5000 });
    expect(await message.first().innerText()).toContain('forced failure in figure 1-2');
    // Every other figure still starts, draws and responds.
    for (const id of FIGURES.filter((f) => f !== 'fig-2-1' && f !== 'fig-1-2')) {
      await mountFigure(page, id);
      expect(await drawn(page, id), id).toBe('ok');
    }
    await mountFigure(page, 'fig-1-1');
    const input = page.locator('#fig-1-1 [data-control="lambda"] input');
    await input.fill('-2');
    await input.press('Enter');
    await page.waitForFunction(() => document.querySelector('#fig-1-1 a.teach-open')!.getAttribute('href')!.includes('g=-2,0'));
    expect(await drawn(page, 'fig-1-1')).toBe('ok');
    // The page is not blank, and the message goes when dismissed.
    expect((await page.locator('#teach-main').innerText()).length).toBeGreaterThan(2000);
    await page.screenshot({ path: join(SHOTS, 'teach-figure-error.png') });
    await message.first().locator('.notice-close').click();
    expect(await page.locator('.page-messages .notice-error').count()).toBe(0);
    // The only errors are the two forced ones (and the console lines reporting them).
    expect(errors.filter((e) => !/forced failure in figure 1-2|WebGL|fig-2-1/.test(e))).toEqual([]);
    expect(errors.length).toBeGreaterThan(0);
    await page.context().close();
  }, 180_000);

  it('a figure’s buttons switch its state, and its sliders edit it', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}teach.html`);
    await mountFigure(page, 'fig-1-2');
    const figure = (i: string) => onTeach(page, i, (f) => f.getState() as { family?: string });
    expect((await figure('fig-1-2')).family).toBe('wu_b');
    const before = await onTeach(page, 'fig-1-2', (f) => (f.script.space === 'r3' ? f.script.points(0) : f.script.quaternions(0)));
    await page.locator('#fig-1-2 .figure-choices button[data-choice="liu_tan_quartic"]').click();
    await page.waitForFunction(() => document.getElementById('fig-1-2')!.dataset.choice === 'liu_tan_quartic');
    expect((await figure('fig-1-2')).family).toBe('liu_tan_quartic');
    expect(await page.locator('#fig-1-2 button[data-choice="liu_tan_quartic"]').getAttribute('aria-pressed')).toBe('true');
    expect(await page.locator('#fig-1-2 button[data-choice="wu_b"]').getAttribute('aria-pressed')).toBe('false');
    expect(await onTeach(page, 'fig-1-2', (f) => (f.script.space === 'r3' ? f.script.points(0) : f.script.quaternions(0)))).not.toEqual(before);
    expect(await page.locator('#fig-1-2 a.teach-open').getAttribute('href')).toContain('family=liu_tan_quartic');
    // The λ slider of the edited set: the curve and the link follow.
    await mountFigure(page, 'fig-1-1');
    const input = page.locator('#fig-1-1 [data-control="lambda"] input');
    await input.fill('-2');
    await input.press('Enter');
    await page.waitForFunction(() => document.querySelector('#fig-1-1 a.teach-open')!.getAttribute('href')!.includes('g=-2,0'));
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('the language switch, lang=zh in the query or the hash, and the app in Chinese', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}teach.html#s2-1`);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
    expect(await page.locator('h1').innerText()).toBe('Splines with shape parameters in R³ and on S³');
    expect(await page.locator('.lang-switch a[aria-current="true"]').innerText()).toBe('English');
    // Switch to Chinese: same page, ?lang=zh, the section anchor kept.
    await Promise.all([page.waitForURL(/lang=zh/), page.locator('.lang-switch a[data-lang="zh"]').click()]);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    expect(new URL(page.url()).search).toBe('?lang=zh');
    expect(new URL(page.url()).hash).toBe('#s2-1');
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await page.locator('h1').innerText()).toBe('R³ 与 S³ 中带形状参数的样条曲线');
    expect(await page.locator('#s2-2-title').innerText()).toContain('Beta 样条');
    expect(await page.locator('#erratum-beta-squared .erratum-title').textContent()).toContain('勘误');
    expect(await page.locator('.lang-switch a[aria-current="true"]').innerText()).toBe('中文');
    expect(await page.locator('.site-nav a.nav-link').innerText()).toBe('打开应用');
    expect(await page.locator('.site-nav a.nav-link').getAttribute('href')).toBe('./index.html?lang=zh');
    await mountFigure(page, 'fig-2-1');
    expect(await page.locator('#fig-2-1 a.teach-open').getAttribute('href')).toMatch(/^\.\/index\.html\?lang=zh#v=2/);
    // And back to English.
    await Promise.all([page.waitForURL((u) => !u.search.includes('lang')), page.locator('.lang-switch a[data-lang="en"]').click()]);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    expect(await page.locator('h1').innerText()).toBe('Splines with shape parameters in R³ and on S³');
    expect(errors).toEqual([]);
    await page.context().close();

    // lang=zh in the hash.
    const hashed = await openPage(site.browser, `${site.url}teach.html#lang=zh`);
    expect(await hashed.page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await hashed.page.locator('.teach-toc h2').innerText()).toBe('目录');
    expect(hashed.errors).toEqual([]);
    await hashed.page.context().close();

    // The app: English by default, Chinese with ?lang=zh or a lang field in its state hash.
    const en = await openPage(site.browser, `${site.url}index.html`);
    expect(await en.page.locator('[data-control="family"] .lil-name').innerText()).toBe('Family');
    expect(await en.page.locator('.site-nav a.nav-link').innerText()).toBe('Teaching page');
    expect(await en.page.locator('[data-space-tab="s3"]').innerText()).toBe('S³ curves');
    expect(await en.page.locator('.site-nav a.nav-link').getAttribute('href')).toBe('./teach.html');
    await en.page.context().close();
    const zh = await openPage(site.browser, `${site.url}index.html#v=2&family=gamma&lang=zh`);
    expect(await zh.page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await zh.page.locator('[data-control="family"] .lil-name').innerText()).toBe('曲线族');
    expect(await zh.page.locator('[data-control="family"] select option:checked').innerText()).toContain('含 λ、μ 的 Gamma 样条');
    expect(await zh.page.locator('#summary').innerText()).toContain('论文 §2.1.2');
    expect(await zh.page.locator('.site-nav a.nav-link').getAttribute('href')).toBe('./teach.html?lang=zh');
    // The lang field is not a state field (no "unknown field" notice); it moved to the query.
    expect(await zh.page.locator('.messages').innerText()).not.toContain('lang');
    await zh.page.waitForFunction(() => location.hash.includes('family=gamma'));
    expect(new URL(zh.page.url()).search).toBe('?lang=zh');
    expect(new URL(zh.page.url()).hash).not.toContain('lang');
    expect(await onR3(zh.page, (f) => f.getState().family)).toBe('gamma');
    // Its switch goes back to English with the same state.
    await Promise.all([zh.page.waitForURL((u) => !u.search.includes('lang')), zh.page.locator('.lang-switch a[data-lang="en"]').click()]);
    await zh.page.waitForFunction(() => document.body.dataset.ready === 'true');
    expect(await zh.page.locator('[data-control="family"] .lil-name').innerText()).toBe('Family');
    expect(await onR3(zh.page, (f) => f.getState().family)).toBe('gamma');
    expect(zh.errors).toEqual([]);
    await zh.page.context().close();
    // The S³ app has the same header links and switch.
    const s3 = await openPage(site.browser, `${site.url}index.html?lang=zh#space=s3&v=1`);
    expect(await s3.page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await s3.page.locator('.site-nav a.nav-link').innerText()).toBe('教学页面');
    expect(await s3.page.locator('.site-nav a.nav-link').getAttribute('href')).toBe('./teach.html?lang=zh');
    expect(await s3.page.locator('.lang-switch a[aria-current="true"]').innerText()).toBe('中文');
    expect(await onS3(s3.page, (f) => f.getState().kind)).toBeTruthy();
    // The S³ panel, plot and tabs speak Chinese too (the data-control ids are unchanged).
    const s3Titles = await s3.page.locator('.lil-title').allTextContents();
    expect(s3Titles).toContain('视图');
    expect(s3Titles).toContain('姿态（刚体）');
    expect(s3Titles.some((x) => x.startsWith('形状参数'))).toBe(true);
    expect(await s3.page.locator('[data-control="proj"] .lil-name').innerText()).toBe('投影');
    expect(await s3.page.locator('[data-control="play"] .lil-name').innerText()).toMatch(/^(▶ 播放|❚❚ 暂停)$/);
    expect(await s3.page.locator('[data-space-tab="s3"]').innerText()).toBe('S³ 曲线');
    expect(await s3.page.locator('#summary').innerText()).toContain('论文 §');
    expect(s3.errors).toEqual([]);
    await s3.page.context().close();
  }, 180_000);

  it('typesets the first screen before it is ready, the rest in the background, and all of it before printing', async () => {
    const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e: Error) => errors.push(e.message));
    // Printing is asked for as soon as the page is built: nothing may be left as TeX on paper.
    await page.addInitScript(() => {
      new MutationObserver((_, mo) => {
        if (document.body?.dataset.ready === undefined) return;
        mo.disconnect();
        const w = window as unknown as { atReady: { pendingOnScreen: number; pending: number; typeset: number } };
        const pend = [...document.querySelectorAll<HTMLElement>('.tex-pending')];
        w.atReady = {
          pendingOnScreen: pend.filter((e) => e.getBoundingClientRect().top < innerHeight).length,
          pending: pend.length,
          typeset: document.querySelectorAll('.katex').length,
        };
        window.dispatchEvent(new Event('beforeprint'));
      }).observe(document, { attributes: true, subtree: true, childList: true });
    });
    await page.goto(`${site.url}teach.html`);
    await page.waitForFunction(() => document.body.dataset.ready !== undefined);
    const atReady = await page.evaluate(() => (window as unknown as { atReady: { pendingOnScreen: number; pending: number; typeset: number } }).atReady);
    // On screen: typeset. Off screen: most still waiting (the page did not typeset all at once).
    expect(atReady.pendingOnScreen).toBe(0);
    expect(atReady.typeset).toBeGreaterThan(0);
    expect(atReady.pending).toBeGreaterThan(200);
    // beforeprint typeset every one in the same task.
    expect(await page.evaluate(() => [document.body.dataset.math, document.querySelectorAll('.tex-pending').length, document.querySelectorAll('.katex').length])).toEqual(['done', 0, atReady.pending + atReady.typeset]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('each figure’s “open in the app” link reproduces that figure’s state in the app', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}teach.html`);
    // One figure on a non-default choice, to show that the link follows the figure.
    await mountFigure(page, 'fig-2-2');
    await page.locator('#fig-2-2 button[data-choice="open"]').click();
    await page.waitForFunction(() => document.getElementById('fig-2-2')!.dataset.choice === 'open');
    for (const id of FIGURES) {
      await mountFigure(page, id);
      const fig = await onTeach(page, id, (f, i) => ({
        space: f.space,
        href: document.querySelector(`#${i} a.teach-open`)!.getAttribute('href')!,
        sets: f.getState().sets.map((_, k) => (f.script.space === 'r3' ? f.script.points(k) : f.script.quaternions(k))),
      }), id);
      expect(await page.locator(`#${id} a.teach-open`).getAttribute('target')).toBe('_blank');
      const url = new URL(fig.href, page.url()).href;
      const app = await openPage(site.browser, url);
      expect(await app.page.evaluate(() => document.body.dataset.ready), `${id}: ${url}`).toBe('true');
      expect(await exposedSpace(app.page), id).toBe(fig.space);
      const got = await app.page.evaluate(() => {
        const f = window.shapeSplinesFigure!;
        const s = f.script;
        return f.getState().sets.map((_, k) => (s.space === 's3' ? s.quaternions(k) : s.points(k)));
      });
      expect(got.length, `${id}: parameter sets`).toBe(fig.sets.length);
      fig.sets.forEach((pts, k) => {
        expect(pts.length, `${id} set ${k}`).toBeGreaterThan(100);
        expect(got[k]!.length, `${id} set ${k}`).toBe(pts.length);
        const diff = Math.max(...pts.map((v, i) => Math.abs(v - got[k]![i]!)));
        expect(diff, `${id} set ${k}`).toBeLessThan(1e-12);
      });
      expect(app.errors, id).toEqual([]);
      await app.page.context().close();
    }
    expect(errors).toEqual([]);
    await page.context().close();
  }, 240_000);

  it('lays out at 360 px (English and Chinese)', async () => {
    for (const lang of ['en', 'zh'] as const) {
      const { page, errors } = await openPage(site.browser, `${site.url}teach.html${lang === 'zh' ? '?lang=zh' : ''}`, { width: 360, height: 740 });
      await page.screenshot({ path: join(SHOTS, `teach-360-${lang}-top.png`) });
      for (const id of ['fig-1-1', 'fig-2-2', 'fig-3-2']) {
        await mountFigure(page, id);
        expect(await drawn(page, id), `${id} at 360 px`).toBe('ok');
        const w = await page.locator(`#${id} canvas`).first().evaluate((c) => c.clientWidth);
        expect(w, id).toBeGreaterThan(250);
        expect(w, id).toBeLessThanOrEqual(360);
        await page.locator(`#${id}`).screenshot({ path: join(SHOTS, `teach-360-${lang}-${id}.png`) });
      }
      await page.locator('#erratum-beta-squared').scrollIntoViewIfNeeded();
      await page.screenshot({ path: join(SHOTS, `teach-360-${lang}-erratum.png`) });
      // Nothing is wider than the screen: wide formulas scroll inside their own box.
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(360);
      const overflowing = await page.evaluate(() =>
        [...document.querySelectorAll('.teach-main p, .teach-main h1, .teach-main h2, .teach-main h3, .teach-main li, .math-display, .erratum, .teach-figure, figcaption, .teach-bar')]
          .filter((e) => e.getBoundingClientRect().right > 360.5 || e.getBoundingClientRect().left < -0.5)
          .map((e) => `${e.tagName}.${e.className}: ${(e.textContent ?? '').slice(0, 40)}`),
      );
      expect(overflowing).toEqual([]);
      expect(await page.locator('.lang-switch').isVisible()).toBe(true);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  }, 180_000);
});

describe('the app header at 360 px', () => {
  it('keeps the teaching-page link and the language switch on screen', async () => {
    for (const q of ['', '?lang=zh', '?lang=zh#space=s3&v=1']) {
      const { page, errors } = await openPage(site.browser, `${site.url}index.html${q}`, { width: 360, height: 740 });
      for (const sel of ['.site-nav a.nav-link', '.lang-switch a[data-lang="en"]', '.lang-switch a[data-lang="zh"]']) {
        const box = await page.locator(sel).boundingBox();
        expect(box, `${q} ${sel}`).not.toBeNull();
        expect(box!.x, `${q} ${sel}`).toBeGreaterThanOrEqual(0);
        expect(box!.x + box!.width, `${q} ${sel}`).toBeLessThanOrEqual(360);
      }
      if (q === '?lang=zh') await page.screenshot({ path: join(SHOTS, 'teach-360-app-zh.png') });
      expect(errors).toEqual([]);
      await page.context().close();
    }
  }, 120_000);
});
