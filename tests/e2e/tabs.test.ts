/**
 * The app page's space tabs swap the R³ and the S³ app in place (web/src/main.ts): no reload
 * (a global set before survives), the old figure destroyed through the Figure contract (its
 * WebGL contexts released: the number of live ones does not grow over many switches, nor the
 * canvases, nor the wasm memory), the new one drawn and exposed as
 * `window.shapeSplinesFigure`, each space's last link kept, the chrome (tabs, title, summary,
 * `<body data-space>`) following; a link into the other space and back / forward swap too.
 */
import type { ConsoleMessage, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { onR3, onS3, settle, urlWritten, useSite, waitForSpace } from './harness';

const site = useSite();

type Space = 'r3' | 's3';

/** Opens the app with a counter of the WebGL contexts the page creates (live: not lost). */
async function openCounted(path = ''): Promise<{ page: Page; errors: string[] }> {
  const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  await context.addInitScript(() => {
    const made: (WebGLRenderingContext | WebGL2RenderingContext)[] = [];
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, id: string, ...rest: unknown[]) {
      const ctx = (get as (this: HTMLCanvasElement, ...a: unknown[]) => RenderingContext | null).call(this, id, ...rest);
      if (ctx && (id === 'webgl' || id === 'webgl2') && !made.includes(ctx as WebGL2RenderingContext)) made.push(ctx as WebGL2RenderingContext);
      return ctx;
    } as typeof get;
    (window as unknown as { liveContexts: () => number }).liveContexts = () => made.filter((c) => !c.isContextLost()).length;
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error' || /WebGL/i.test(m.text())) errors.push(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(site.url + path);
  await page.waitForFunction(() => document.body.dataset.ready !== undefined, null, { timeout: 30_000 });
  return { page, errors };
}

/** What the page shows of its space and its figure. */
async function looks(page: Page): Promise<{
  marker: unknown;
  space: string | undefined;
  current: (string | null)[];
  title: string;
  summary: string;
  contexts: number;
  canvases: number;
  figures: number;
}> {
  return page.evaluate(() => ({
    marker: (window as unknown as { marker?: unknown }).marker,
    space: document.body.dataset.space,
    current: [...document.querySelectorAll('[data-space-tab]')].map((a) => a.getAttribute('aria-current')),
    title: document.title,
    summary: document.getElementById('summary')?.textContent ?? '',
    contexts: (window as unknown as { liveContexts: () => number }).liveContexts(),
    canvases: document.querySelectorAll('canvas').length,
    figures: document.querySelectorAll('#figure .figure').length,
  }));
}

/** Whether the exposed figure draws: its frame counter advances and its curves are finite. */
async function draws(page: Page, space: Space): Promise<void> {
  await page.waitForFunction(() => (window.shapeSplinesFigure?.script.frames ?? 0) > 0);
  if (space === 'r3') {
    const c = await onR3(page, (f) => f.getState().sets.map((_, k) => f.script.curve(k)));
    expect(c.length).toBeGreaterThan(0);
    for (const x of c) expect(x.drawn && x.finite).toBe(true);
  } else {
    const c = await onS3(page, (f) => f.getState().sets.map((_, k) => f.script.curve(k).line));
    for (const line of c) {
      expect(line.length).toBeGreaterThan(0);
      expect(line.every(Number.isFinite)).toBe(true);
    }
    expect(await onS3(page, (f) => f.script.scene().every((o) => !o.visible || o.finite))).toBe(true);
  }
  const before = await page.evaluate(() => window.shapeSplinesFigure!.script.frames);
  const after = await page.evaluate(() => window.shapeSplinesFigure!.script.render());
  expect(after).toBeGreaterThan(before);
}

async function tab(page: Page, space: Space): Promise<void> {
  await page.locator(`[data-space-tab="${space}"]`).click();
  await waitForSpace(page, space);
  await settle(page);
}

const hash = (page: Page): Promise<string> => page.evaluate(() => location.hash);
const wasm = (page: Page): Promise<number> => page.evaluate(() => window.shapeSplinesFigure!.script.wasmBytes());

describe('space tabs', () => {
  it('swap the apps in place, keep each space\'s link, free the old figure and leak nothing over many switches', async () => {
    const { page, errors } = await openCounted();
    expect(await page.evaluate(() => document.body.dataset.ready)).toBe('true');
    await page.evaluate(() => ((window as unknown as { marker: number }).marker = 1));
    const r3 = await looks(page);
    expect([r3.space, r3.current, r3.figures]).toEqual(['r3', ['page', null], 1]);
    expect(r3.contexts).toBeGreaterThan(0);
    await draws(page, 'r3');
    // A change in R³: its link is what the R³ tab brings back.
    const h0 = await hash(page);
    await onR3(page, (f) => f.script.setParam('global', 0, 0.375));
    const r3hash = await urlWritten(page, h0);
    const oldR3 = await page.evaluate(() => {
      (window as unknown as { old: unknown }).old = window.shapeSplinesFigure;
      return window.shapeSplinesFigure!.space;
    });
    expect(oldR3).toBe('r3');

    await tab(page, 's3');
    const s3 = await looks(page);
    expect([s3.marker, s3.space, s3.current, s3.figures]).toEqual([1, 's3', [null, 'page'], 1]);
    expect(s3.title).not.toBe(r3.title);
    expect(s3.summary).not.toBe('');
    expect(s3.summary).not.toBe(r3.summary);
    expect(await hash(page)).toMatch(/^#space=s3/);
    // The old figure went through the contract's destroy; the page exposes the new one.
    expect(await page.evaluate(() => (window as unknown as { old: { isDestroyed: boolean } }).old.isDestroyed)).toBe(true);
    await draws(page, 's3');
    // Paused (a running player moves t, and the link with it), then changed.
    await onS3(page, (f) => f.script.pause());
    const h1 = await urlWritten(page);
    await onS3(page, (f) => f.script.setParam(0, 0.625));
    const s3hash = await urlWritten(page, h1);

    await tab(page, 'r3');
    expect(await hash(page)).toBe(r3hash);
    expect((await onR3(page, (f) => f.getState())).sets[0]!.global[0]).toBe(0.375);
    await draws(page, 'r3');
    const back = await looks(page);
    expect([back.marker, back.space, back.current, back.title, back.contexts, back.canvases]).toEqual([1, 'r3', ['page', null], r3.title, r3.contexts, r3.canvases]);

    await tab(page, 's3');
    expect(await hash(page)).toBe(s3hash);
    await draws(page, 's3');
    const wasmS3 = await wasm(page);
    await tab(page, 'r3');
    const wasmR3 = await wasm(page);
    // More switches: nothing accumulates (contexts, canvases, figures, wasm memory).
    for (let i = 0; i < 4; i++) {
      await tab(page, 's3');
      await draws(page, 's3');
      const a = await looks(page);
      expect([a.marker, a.contexts, a.canvases, a.figures, a.title]).toEqual([1, s3.contexts, s3.canvases, 1, s3.title]);
      expect(await hash(page)).toBe(s3hash);
      expect(await wasm(page)).toBe(wasmS3);
      await tab(page, 'r3');
      await draws(page, 'r3');
      const b = await looks(page);
      expect([b.marker, b.contexts, b.canvases, b.figures, b.title]).toEqual([1, r3.contexts, r3.canvases, 1, r3.title]);
      expect(await hash(page)).toBe(r3hash);
      expect(await wasm(page)).toBe(wasmR3);
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a link into the other space and back / forward swap the apps too, with no reload', async () => {
    const { page, errors } = await openCounted('#space=s3&v=1&play=0');
    await waitForSpace(page, 's3');
    await page.evaluate(() => ((window as unknown as { marker: number }).marker = 1));
    const s3 = await looks(page);
    // A followed link (a new history entry) into R³, with its state.
    await page.evaluate(() => {
      const a = document.createElement('a');
      a.href = '#n=3';
      document.body.appendChild(a);
      a.click();
      a.remove();
    });
    await waitForSpace(page, 'r3');
    await draws(page, 'r3');
    const r3 = await looks(page);
    expect([r3.marker, r3.space, r3.current, r3.figures]).toEqual([1, 'r3', ['page', null], 1]);
    const r3hash = await urlWritten(page);
    // Back: the S³ entry, its figure again; forward: the R³ one.
    await page.goBack();
    await waitForSpace(page, 's3');
    await draws(page, 's3');
    expect((await onS3(page, (f) => f.getState())).kind).toBe('spline');
    let now = await looks(page);
    expect([now.marker, now.space, now.current, now.contexts, now.canvases]).toEqual([1, 's3', [null, 'page'], s3.contexts, s3.canvases]);
    await page.goForward();
    await waitForSpace(page, 'r3');
    await draws(page, 'r3');
    expect(await hash(page)).toBe(r3hash);
    now = await looks(page);
    expect([now.marker, now.space, now.contexts, now.canvases]).toEqual([1, 'r3', r3.contexts, r3.canvases]);
    // A hash typed into the address bar (no new figure of the same space: the app reads it).
    await page.evaluate(() => (location.hash = '#space=s3&v=1&kind=bezier&play=0'));
    await waitForSpace(page, 's3');
    expect((await onS3(page, (f) => f.getState())).kind).toBe('bezier');
    await draws(page, 's3');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
