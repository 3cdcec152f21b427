/**
 * Hostile links and files in the real browser (the attacks of the "1,425-character link"
 * issue): the regular-expression link is refused with a notice and the page works; a
 * decompression bomb is refused without the renderer growing by more than 50 MB; a malformed
 * %-escape in `lang` gives each page in English with a notice (it used to leave the page
 * blank); a state file with `"display": "x"` gives the refusal message; an isolated embed (no
 * allow-same-origin) on a same-origin host renders and cannot reach its host.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { deflateSync, strToU8 } from 'fflate';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, useSite, onR3 } from './harness';
import { analyse } from './pixels';

const ISOLATED = 'allow-scripts allow-popups allow-popups-to-escape-sandbox';
const EMBED = 'embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0';


const site = useSite({
    'host.html': `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Host</title></head><body data-ready="host"><h1>Host page</h1><p id="secret">host text</p><iframe id="f" src="${EMBED}" width="640" height="420" style="border:0" title="figure" sandbox="${ISOLATED}"></iframe></body></html>`,
  });


const packed = (readable: string): string => `z=1.${Buffer.from(deflateSync(strToU8(readable), { level: 9 })).toString('base64url')}`;
/** The 1,425-character link of the issue: a million digits and an `x` in `samples`. */
const REGEX_LINK = packed(`v=2&family=lambda_mu&g=0.5,-1&samples=${'1'.repeat(1_000_000)}x`);

const messages = (page: Page, sel = '.messages'): Promise<string> => page.locator(sel).first().innerText();
const waitForMessage = (page: Page, re: RegExp, sel = '.messages'): Promise<unknown> =>
  page.waitForFunction(([s, src]) => new RegExp(src).test(document.querySelector(s)?.textContent ?? ''), [sel, re.source] as const, { timeout: 30_000 });

/** Peak resident memory (kB) summed over this test process's Chromium renderer processes. */
function rendererPeakKb(): number {
  const parent = new Map<number, number>();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      parent.set(Number(d), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
    } catch {
      // The process ended meanwhile.
    }
  }
  const isMine = (pid: number): boolean => {
    for (let p = parent.get(pid), n = 0; p !== undefined && n < 50; p = parent.get(p), n++) if (p === process.pid) return true;
    return false;
  };
  let kb = 0;
  for (const pid of parent.keys()) {
    if (!isMine(pid)) continue;
    try {
      if (!readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('--type=renderer')) continue;
      kb += Number(/VmHWM:\s+(\d+)/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))?.[1] ?? 0);
    } catch {
      // The process ended meanwhile.
    }
  }
  return kb;
}

describe('hostile links', () => {
  it(`the ${REGEX_LINK.length}-character link opens the app and the embed at once, with a notice, the other fields kept`, async () => {
    expect(REGEX_LINK.length).toBeLessThan(1500);
    for (const path of [`#${REGEX_LINK}`, `embed.html?controls=lambda,mu#${REGEX_LINK}`]) {
      const t0 = Date.now();
      const { page, errors } = await openPage(site.browser, `${site.url}${path}`);
      expect(await page.evaluate(() => document.body.dataset.ready)).toBe('true');
      // The freeze measured ~20 minutes; parsing is now well under 100 ms (tests/unit/hostile).
      expect(Date.now() - t0).toBeLessThan(60_000);
      await waitForMessage(page, /"samples" is too long/);
      const state = await onR3(page, (f) => f.getState());
      expect(state.family).toBe('lambda_mu');
      expect(state.sets[0]!.global).toEqual([0.5, -1]);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('a 1.39 MB link and a bomb that inflates to 512 MB are refused without the renderer growing by 50 MB', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0.25,0`);
    const long = `z=1.${'A'.repeat(1_390_000)}`;
    const bomb = `z=1.${Buffer.from(deflateSync(new Uint8Array(512 << 20), { level: 9 })).toString('base64url')}`;
    for (const [link, notice] of [[long, /compressed link is too long \(1390000 characters/], [bomb, /expands to more than 1048576 bytes/]] as const) {
      const before = rendererPeakKb();
      expect(before).toBeGreaterThan(0);
      await page.evaluate((h) => (location.hash = h), link);
      await waitForMessage(page, notice);
      expect(rendererPeakKb() - before, String(notice)).toBeLessThan(50 * 1024);
    }
    // The page goes on: a good link after the refused ones is read.
    await page.evaluate(() => (location.hash = '#v=2&family=lambda_mu&g=0.75,0'));
    await page.waitForFunction(() => window.shapeSplinesFigure?.script.space === 'r3' && (window.shapeSplinesFigure.getState() as { sets: { global: number[] }[] }).sets[0]!.global[0] === 0.75);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('lang=%E0 and lang=% show every page in English with a notice, never a blank page', async () => {
    const cases: [string, string][] = [
      ['#v=2&family=lambda_mu&lang=%E0', '.messages'],
      ['#space=s3&v=1&lang=%', '.messages'],
      ['embed.html#v=2&family=lambda_mu&lang=%E0', '.messages'],
      ['teach.html#s1-1&lang=%E0', '.page-messages'],
    ];
    for (const [path, sel] of cases) {
      const { page, errors } = await openPage(site.browser, `${site.url}${path}`);
      expect(await page.evaluate(() => document.body.dataset.ready), path).toBe('true');
      expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
      await waitForMessage(page, /language field lang=.* could not be read/, sel);
      // Not blank: the page's own content is there (a figure, or the teaching page's sections).
      expect(await page.locator('canvas, #teach h2').count(), path).toBeGreaterThan(0);
      expect(errors, path).toEqual([]);
      await page.context().close();
    }
  });
});

describe('hostile files', () => {
  it('a state file with "display": "x" gives the refusal message and keeps the state', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0.5,0`);
    const before = await onR3(page, (f) => f.getState());
    const doc = { format: 'shape-splines', version: 2, space: 'r3', state: { ...before, display: 'x' } };
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(doc)) });
    await waitForMessage(page, /bad\.json: The file is not a valid state: "display" should be an object, not string; nothing was changed/);
    expect(await messages(page)).not.toMatch(/Something went wrong/);
    expect(await onR3(page, (f) => f.getState())).toEqual(before);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('the embed sandbox', () => {
  it('an isolated embed (no allow-same-origin) on a same-origin host renders, works and cannot reach the host', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}host.html`);
    const frame = page.frameLocator('#f');
    await frame.locator('body[data-ready="true"]').waitFor({ timeout: 30_000 });
    await page.waitForFunction(() => document.querySelector('iframe')!.getBoundingClientRect().width > 0);
    const inner = page.frames().find((f) => f.url().includes('embed.html'))!;
    await inner.waitForFunction(() => window.shapeSplinesFigure?.space === 'r3');
    expect(await inner.evaluate(() => window.origin)).toBe('null');
    const reach = await inner.evaluate(() => {
      try {
        return window.parent.document.getElementById('secret')?.textContent ?? 'no element';
      } catch (e) {
        return `blocked: ${(e as Error).name}`;
      }
    });
    expect(reach).toMatch(/^blocked: SecurityError/);
    // It draws, and its slider works.
    await expect.poll(async () => (await analyse(await page.locator('#f').screenshot())).curvePixels, { timeout: 20_000 }).toBeGreaterThan(300);
    await onR3(inner, (f) => f.setState({ ...f.getState(), sets: [{ ...f.getState().sets[0]!, global: [-2, 0.5] }] }));
    await inner.waitForFunction(() => (window.shapeSplinesFigure?.getState() as { sets: { global: number[] }[] } | undefined)?.sets[0]!.global[0] === -2);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the Embed dialog offers the isolated sandbox when the site sends the CORS header, and says what allow-same-origin costs', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0.5,0`);
    const button = page.locator('[data-control="export-embed"] button');
    if (!(await button.isVisible())) await page.locator('.lil-gui:has(> .lil-children > [data-control="export-embed"]) > .lil-title').click();
    await button.click();
    const dialog = page.locator('dialog.embed-dialog');
    await dialog.waitFor();
    await page.waitForFunction(() => document.querySelector<HTMLElement>('dialog.embed-dialog')?.dataset.cors === '1');
    const snippet = () => dialog.locator('textarea').inputValue();
    expect(await dialog.locator('select[name="sandbox"]').inputValue()).toBe('isolated');
    expect(await snippet()).toContain(`sandbox="${ISOLATED}"`);
    expect(await dialog.locator('.embed-sandbox-note').innerText()).toMatch(/cannot touch the page/);
    await dialog.locator('select[name="sandbox"]').selectOption('same-origin');
    expect(await snippet()).toContain('allow-same-origin');
    expect(await dialog.locator('.embed-sandbox-note').innerText()).toMatch(/same origin as embed\.html the figure could read and change that page/);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
