/**
 * The app in headless Chromium (WebGL2 through SwiftShader), served from `dist/` under a
 * sub-path: loads without console errors or external requests, draws a non-blank curve,
 * reacts to sliders and drags, writes its state to the URL, and a fresh page opened on that
 * URL reproduces the same sampled points. Saves the README screenshot.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ROOT, openPage, settle, urlWritten, useSite, onR3, onS3 } from './harness';
import { analyse, pixelStats } from './pixels';

const site = useSite();

const sampled = (page: Page): Promise<number[]> => onR3(page, (f) => f.script.points());
const hash = (page: Page): Promise<string> => page.evaluate(() => location.hash);

/** Sets a lil-gui number controller (by its data-control key) through its text field, as a user typing would. */
async function setNumber(page: Page, key: string, value: number): Promise<void> {
  const input = page.locator(`[data-control="${key}"] input`);
  await input.fill(String(value));
  await input.press('Enter');
}

/** Waits until the debounced URL write has happened and returns the hash. */
async function settledHash(page: Page, previous: string): Promise<string> {
  await urlWritten(page, previous);
  return hash(page);
}

describe('app', () => {
  it('loads with no console errors, draws the curve, and saves the README screenshot', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    expect(await page.evaluate(() => document.body.dataset.ready)).toBe('true');
    await settle(page);
    const viewport = page.locator('.viewport');
    const shot = await viewport.screenshot();
    const stats = await analyse(shot);
    // The curve is drawn in #d62828: a real line of red pixels, not an empty canvas.
    expect(stats.curvePixels).toBeGreaterThan(800);
    expect(stats.distinctColours).toBeGreaterThan(20);
    mkdirSync(join(ROOT, 'docs'), { recursive: true });
    await page.screenshot({ path: join(ROOT, 'docs', 'screenshot.png') });
    expect(errors).toEqual([]);
    // Everything loaded came from the site itself, under its sub-path.
    expect(site.served.requests.every((p) => p.startsWith('/some/sub/path/'))).toBe(true);
    await page.context().close();
  });

  it('moving a slider changes the curve and the URL; the URL restores the same points in a fresh page', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const before = await sampled(page);
    const h0 = await hash(page);
    await setNumber(page, 'lambda', 0.75);
    const h1 = await settledHash(page, h0);
    expect(h1).toContain('g=0.75,0');
    const after = await sampled(page);
    expect(after).not.toEqual(before);
    expect(after.every(Number.isFinite)).toBe(true);
    // P′(0) direction changes but the end points stay.
    expect(after.slice(0, 3)).toEqual(before.slice(0, 3));

    const fresh = await openPage(site.browser, site.served.origin + new URL(page.url()).pathname + h1);
    expect(await sampled(fresh.page)).toEqual(after);
    expect(await hash(fresh.page)).toBe(h1);
    expect(errors).toEqual([]);
    expect(fresh.errors).toEqual([]);
    await page.context().close();
    await fresh.page.context().close();
  });

  it('dragging a control point with the mouse moves the curve and is kept in the URL', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const before = await sampled(page);
    const h0 = await hash(page);
    // Screen position of P1 from the app's own camera.
    const box = (await page.locator('.viewport canvas').first().boundingBox())!;
    const at = (await onR3(page, (f) => f.script.screenPosition(1)))!;
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await page.mouse.down();
    await page.mouse.move(box.x + at.x + 40, box.y + at.y - 60, { steps: 8 });
    await page.mouse.up();
    const h1 = await settledHash(page, h0);
    const state = await onR3(page, (f) => f.getState());
    expect(state.points[1]![0]).toBeGreaterThan(-1);
    expect(state.points[1]![1]).toBeGreaterThan(2);
    expect(await sampled(page)).not.toEqual(before);
    expect(h1).toContain(`pts=-3,-1,0;${state.points[1]!.join(',')};`);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('dragging a control point by touch moves it', async () => {
    const context = await site.browser.newContext({ viewport: { width: 800, height: 700 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    await page.goto(site.url);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    const box = (await page.locator('.viewport canvas').first().boundingBox())!;
    const at = (await onR3(page, (f) => f.script.screenPosition(2)))!;
    const before = await onR3(page, (f) => f.getState().points[2]!);
    const cdp = await context.newCDPSession(page);
    const x0 = box.x + at.x;
    const y0 = box.y + at.y;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
    for (let k = 1; k <= 8; k++) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + 5 * k, y: y0 + 6 * k }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await settle(page);
    const after = await onR3(page, (f) => f.getState().points[2]!);
    expect(after[0]).toBeGreaterThan(before[0]);
    expect(after[1]).toBeLessThan(before[1]);
    await context.close();
  });

  it('a bad link gives clear messages and keeps its valid fields', async () => {
    const bad = `${site.url}#v=2&family=lambda_mu&n=3&g=0.5,99&pts=-3,0,0;-1,2,0;oops;3,0,0&samples=100&cam=0,0,10;0,0,0&zzz=1`;
    const { page, errors } = await openPage(site.browser, bad);
    const state = await onR3(page, (f) => f.getState());
    expect(state.sets[0]!.global).toEqual([0.5, 5]);
    expect(state.samples).toBe(100);
    expect(state.points[0]).toEqual([-3, 0, 0]);
    expect(state.points[3]).toEqual([3, 0, 0]);
    const text = await page.locator('.messages').innerText();
    expect(text).toContain('μ = 99 is outside the allowed range [-7, 5]; clamped to 5');
    expect(text).toContain('Control point P2');
    expect(text).toContain('Unknown field "zzz"');
    // μ = 5 is beyond the non-negativity range: the persistent warning says so.
    expect(text).toContain('μ = 5 is outside [-3, 1]');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('keeps the state and shows the error when a typed value is out of range', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const start = await hash(page);
    await setNumber(page, 'lambda', 0.5);
    const h0 = await settledHash(page, start);
    expect(h0).toContain('g=0.5,0');
    const good = await sampled(page);
    // Typed key by key, as a user would: the value reaches the core unclamped on Enter, the
    // core refuses it with a message naming λ, the value and the hard range, and nothing changes.
    const input = page.locator('[data-control="lambda"] input');
    const type = async (text: string): Promise<void> => {
      await input.click({ clickCount: 3 });
      await input.pressSequentially(text);
      await input.press('Enter');
      await settle(page);
    };
    await type('1e9');
    expect(await page.locator('.messages').innerText()).toContain('λ = 1000000000 is outside the allowed range [-7, 5]');
    expect((await onR3(page, (f) => f.getState())).sets[0]!.global).toEqual([0.5, 0]);
    expect(await input.inputValue()).toBe('0.5');
    expect(await sampled(page)).toEqual(good);
    // Non-finite entries are refused the same way.
    await type('-Infinity');
    expect(await page.locator('.messages').innerText()).toContain('λ = -Infinity is not a finite number (allowed range [-7, 5])');
    await type('abc');
    expect(await page.locator('.messages').innerText()).toContain('λ = NaN is not a finite number (allowed range [-7, 5])');
    expect((await onR3(page, (f) => f.getState())).sets[0]!.global).toEqual([0.5, 0]);
    expect(await sampled(page)).toEqual(good);
    expect(await hash(page)).toBe(h0);
    // A typed value between the two ranges is accepted (with the amber warning).
    await type('3');
    expect((await onR3(page, (f) => f.getState())).sets[0]!.global).toEqual([3, 0]);
    expect(await page.locator('[data-control="lambda"]').getAttribute('class')).toContain('beyond-range');
    // Set by script (the figure's setParam): the slider shows the new value; a refused value
    // leaves the previous one on the slider and in the state.
    await onR3(page, (f) => f.script.setParam('global', 1, -0.75));
    expect(await page.locator('[data-control="mu"] input').inputValue()).toBe('-0.75');
    await onR3(page, (f) => f.script.setParam('global', 1, 99));
    expect(await page.locator('[data-control="mu"] input').inputValue()).toBe('-0.75');
    expect((await onR3(page, (f) => f.getState())).sets[0]!.global[1]).toBe(-0.75);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the S³ tab refuses a typed λ beyond the hard range the same way', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#space=s3&v=1&play=0`);
    const s3state = () => onS3(page, (f) => f.getState());
    const before = await s3state();
    const q0 = await onS3(page, (f) => f.script.quaternions(0));
    const input = page.locator('[data-control="seg-lambda1"] input');
    const shown = await input.inputValue();
    await input.click({ clickCount: 3 });
    await input.pressSequentially('1e9');
    await input.press('Enter');
    await settle(page);
    expect(await page.locator('.messages').innerText()).toMatch(/λ1.* = 1000000000 is outside the allowed range \[-11, 9\]/);
    const after = await s3state();
    expect(after.sets.map((x) => x.params)).toEqual(before.sets.map((x) => x.params));
    expect(await onS3(page, (f) => f.script.quaternions(0))).toEqual(q0);
    expect(await input.inputValue()).toBe(shown);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('dragging the λ slider with the mouse redraws the curve and the basis plot during the drag; the URL follows on release', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const h0 = await hash(page);
    const before = await sampled(page);
    const basisImage = (): Promise<string> => page.evaluate(() => document.querySelector<HTMLCanvasElement>('.plots canvas')!.toDataURL());
    const basis0 = await basisImage();
    const box = (await page.locator('[data-control="lambda"] .lil-slider').boundingBox())!;
    const y = box.y + box.height / 2;
    // λ = 0 sits at 7/12 of the slider's hard range [-7, 5].
    await page.mouse.move(box.x + (box.width * 7) / 12, y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.7, y, { steps: 6 });
    await settle(page);
    // Still pressed: the curve and the basis plot already show the new λ; the URL does not yet.
    const lambda = (await onR3(page, (f) => f.getState())).sets[0]!.global[0]!;
    expect(lambda).toBeGreaterThan(1);
    expect(lambda).toBeLessThan(2);
    const during = await sampled(page);
    expect(during).not.toEqual(before);
    expect(during.every(Number.isFinite)).toBe(true);
    expect(await basisImage()).not.toBe(basis0);
    expect(await hash(page)).toBe(h0);
    await page.mouse.up();
    const h1 = await settledHash(page, h0);
    expect(h1).toContain(`g=${lambda},0`);
    expect(await sampled(page)).toEqual(during);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('Share copies the link to the clipboard, and the link opens the same curve', async () => {
    const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, permissions: ['clipboard-read', 'clipboard-write'] });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${site.url}#v=2&family=lambda_mu&n=3&pts=-3,-1,0;-1,2,1;2,2.4,0;3,-1,0&g=0.25,-1.5`);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    await setNumber(page, 'mu', -0.5);
    await page.locator('[data-control="share"] button').click();
    await page.waitForFunction(() => document.querySelector('.messages')!.textContent!.includes('copied'), null, { timeout: 5000 });
    const link = await page.evaluate(() => location.href);
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toBe(link);
    expect(copied).toContain('g=0.25,-0.5');
    const points = await sampled(page);
    const fresh = await openPage(site.browser, copied);
    expect(await sampled(fresh.page)).toEqual(points);
    expect(fresh.errors).toEqual([]);
    expect(errors).toEqual([]);
    await fresh.page.context().close();
    await context.close();
  });

  it('switches to the generalized Bernstein family and a preset with a warning; no NaN reaches a GPU buffer', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    await page.locator('[data-control="family"] select').selectOption({ label: 'Generalized Bernstein Bézier (3.1.1)' });
    await settle(page);
    await setNumber(page, 'degree', 6);
    await settle(page);
    let state = await onR3(page, (f) => f.getState());
    expect(state.family).toBe('gen_bernstein');
    expect(state.points.length).toBe(7);
    expect(state.sets[0]!.global.length).toBe(6);
    const preset = page.locator('[data-control="preset"] select');
    await preset.selectOption({ label: 'Fig. 2-6: λ = 0, 1, 3 (μ = 0), planar' });
    await settle(page);
    state = await onR3(page, (f) => f.getState());
    expect(state.family).toBe('lambda_mu');
    expect(state.sets.map((s) => s.global)).toEqual([[0, 0], [1, 0], [3, 0]]);
    expect(await page.locator('.warnings').innerText()).toContain('Set C: λ = 3 is outside [-3, 1]');
    // Every set's sampled outputs (curve, polygon, net, comb, basis, curvature, …) are finite.
    const finite = await onR3(page, (f) => [0, 1, 2, 3].every((i) => f.script.curve(i).finite));
    expect(finite).toBe(true);
    const shot = await analyse(await page.locator('.viewport').screenshot());
    expect(shot.curvePixels).toBeGreaterThan(800);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('lays out on a 360 px phone screen', async () => {
    const { page, errors } = await openPage(site.browser, site.url, { width: 360, height: 740 });
    const stats = pixelStats(await analyse(await page.locator('.viewport').screenshot()));
    expect(stats).toBe('ok');
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth > window.innerWidth);
    expect(overflow).toBe(false);
    await page.screenshot({ path: join(ROOT, 'test-results', 'phone-360.png') });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
