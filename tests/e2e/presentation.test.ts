/**
 * The figures as students and a lecture hall see them: the phone layout (the view and the
 * shape-parameter sliders on the first screen, finger-sized controls), projector mode (by its
 * checkbox and by the link field `projector=1`, in both spaces: thick lines, large labels, the
 * figure still drawing, a bad value refused with a notice and the rest of the link kept), and
 * axe-core on both (0 violations of any impact).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ROOT, SHOTS, onR3, onS3, openPage, settle, urlWritten, useSite, waitForText } from './harness';
import { analyse } from './pixels';

const site = useSite();
const AXE = readFileSync(join(ROOT, 'node_modules/axe-core/axe.min.js'), 'utf8');
const R3 = '#v=2&family=lambda_mu&g=0.5,0';
const S3 = '#space=s3&v=1&play=0';
const PHONES = [
  { width: 360, height: 740 },
  { width: 390, height: 844 },
] as const;

/** A touch phone's page (`bypassCSP` lets axe's script in), ready and drawn. */
async function phone(browser: Browser, url: string, viewport: { width: number; height: number }, bypassCSP = false): Promise<Page> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: true, isMobile: true, bypassCSP });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60_000 });
  await settle(page);
  return page;
}

/** axe's violations on the page, one line per rule and node. */
async function violations(page: Page): Promise<string[]> {
  await page.evaluate(AXE);
  const found = await page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(ctx: Document, o: object): Promise<{ violations: unknown[] }> } }).axe;
    return (await axe.run(document, { resultTypes: ['violations'] })).violations;
  });
  type V = { id: string; impact: string; nodes: { target: string[] }[] };
  return (found as V[]).flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${n.target.join(' ')}`));
}

/** The box of the first shape-parameter slider (named by its thesis symbol) and of the main view's canvas, and the scroll positions. */
function firstScreen(page: Page): Promise<{ canvas: DOMRect; slider: DOMRect; scrolled: number }> {
  return page.evaluate(() => {
    const slider = document.querySelector('.lil-controller:has(.param-symbol) .lil-slider')!;
    const canvas = document.querySelector('.viewport canvas')!;
    const scrolled = window.scrollY + (document.querySelector('.side')?.scrollTop ?? 0);
    return { canvas: canvas.getBoundingClientRect().toJSON() as DOMRect, slider: slider.getBoundingClientRect().toJSON() as DOMRect, scrolled };
  });
}

/** How many controls the panel shows, and every one whose hit area (its own box, a checkbox's: its row) is under 40 × 40 px. */
function smallTargets(page: Page): Promise<{ shown: number; small: string[] }> {
  return page.evaluate(() => {
    const out: string[] = [];
    let count = 0;
    const shown = (e: Element): boolean => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
    for (const e of document.querySelectorAll('.side .lil-gui :is(button, input, select, .lil-slider)')) {
      if (!shown(e)) continue;
      count++;
      const target = e instanceof HTMLInputElement && e.type === 'checkbox' ? (e.closest('label') ?? e) : e;
      const r = target.getBoundingClientRect();
      if (r.width < 40 || r.height < 40) {
        const id = e.closest<HTMLElement>('[data-control]')?.dataset.control ?? e.closest('.lil-controller')?.textContent?.slice(0, 30) ?? e.className;
        out.push(`${id} ${e.tagName.toLowerCase()}: ${Math.round(r.width)} × ${Math.round(r.height)}`);
      }
    }
    return { shown: count, small: out };
  });
}

/** Opens every folded group of the panel (as a student tapping each heading). */
async function unfold(page: Page): Promise<void> {
  for (;;) {
    const closed = page.locator('.side .lil-gui.lil-closed > .lil-title:visible');
    if ((await closed.count()) === 0) return;
    await closed.first().click();
    // lil-gui animates a folder open (300 ms of height and opacity): axe must not measure the
    // contrast of text still fading in, so wait until no folder is in transition.
    await page.waitForFunction(() => document.querySelector('.lil-gui.lil-transition') === null);
    await settle(page);
  }
}

describe('the phone layout', () => {
  for (const viewport of PHONES) {
    for (const [space, hash] of [['R³', R3], ['S³', S3]] as const) {
      it(`${space} at ${viewport.width} × ${viewport.height}: the view and the shape-parameter slider on the first screen, targets ≥ 40 px`, async () => {
        const page = await phone(site.browser, `${site.url}${hash}`, viewport);
        const { canvas, slider, scrolled } = await firstScreen(page);
        expect(scrolled).toBe(0);
        expect(canvas.top).toBeGreaterThanOrEqual(0);
        expect(canvas.height).toBeGreaterThan(viewport.height * 0.3);
        expect(canvas.left).toBeGreaterThanOrEqual(0);
        expect(canvas.right).toBeLessThanOrEqual(viewport.width + 0.5);
        expect(slider.top).toBeGreaterThanOrEqual(canvas.bottom - 0.5);
        expect(slider.bottom, 'the slider is on the first screen').toBeLessThanOrEqual(viewport.height);
        expect(slider.height).toBeGreaterThanOrEqual(40);
        // The slider is really reachable there: the topmost element at its centre is the slider.
        const hit = await page.evaluate(([x, y]) => !!document.elementFromPoint(x!, y!)?.closest('.lil-slider'), [slider.left + slider.width / 2, slider.top + slider.height / 2]);
        expect(hit).toBe(true);
        expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(viewport.width);
        await page.screenshot({ path: join(SHOTS, `phone-${space === 'R³' ? 'r3' : 's3'}-${viewport.width}.png`) });
        // Every group unfolded, every control is finger-sized.
        await unfold(page);
        const targets = await smallTargets(page);
        expect(targets.shown).toBeGreaterThan(20);
        expect(targets.small).toEqual([]);
        await page.context().close();
      }, 120_000);
    }
  }

  it('the shape-parameter slider moves the curve on a phone (a touch drag)', async () => {
    const page = await phone(site.browser, `${site.url}${R3}`, PHONES[0]);
    const before = await onR3(page, (f) => f.getState().sets[0]?.global[0]);
    const box = (await page.locator('[data-control="lambda"] .lil-slider').boundingBox())!;
    await page.touchscreen.tap(box.x + box.width * 0.9, box.y + box.height / 2);
    await page.waitForFunction((b) => (window.shapeSplinesFigure?.getState() as { sets: { global: number[] }[] } | undefined)?.sets[0]?.global[0] !== b, before as number);
    expect(await onR3(page, (f) => f.script.curve().finite)).toBe(true);
    await page.context().close();
  });
});

/** The px size of the first point label's text. */
const labelSize = (page: Page): Promise<number> => page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('.point-label')!).fontSize));

describe('projector mode', () => {
  it('R³: the checkbox turns it on and off, the link keeps it, the curve is drawn thicker', async () => {
    const { page, errors } = await site.open(R3);
    const curve0 = (await analyse(await page.locator('.viewport').screenshot())).curvePixels;
    const size0 = await labelSize(page);
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(false);
    const hash0 = await urlWritten(page);
    await page.locator('[data-control="projector"] input').check();
    const hash1 = await urlWritten(page, hash0);
    expect(new URLSearchParams(hash1.slice(1)).get('projector')).toBe('1');
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(true);
    await settle(page);
    const curve1 = (await analyse(await page.locator('.viewport').screenshot())).curvePixels;
    expect(curve1, 'thicker curve').toBeGreaterThan(curve0 * 1.8);
    expect(await labelSize(page)).toBeGreaterThanOrEqual(size0 * 1.4);
    expect(await onR3(page, (f) => f.script.curve().finite && f.script.scene().every((o) => o.finite))).toBe(true);
    await page.screenshot({ path: join(SHOTS, 'projector-r3.png') });
    // The link round trip: a fresh page from this link is in projector mode with the same curve.
    const again = await site.open(hash1);
    expect(await again.page.locator('[data-control="projector"] input').isChecked()).toBe(true);
    expect(await onR3(again.page, (f) => [f.getState().display.projector, f.getState().sets[0]?.global])).toEqual([true, [0.5, 0]]);
    expect(await again.page.locator('.messages').innerText()).toBe('');
    await again.page.context().close();
    // Off again: the field leaves the link.
    await page.locator('[data-control="projector"] input').uncheck();
    const hash2 = await urlWritten(page, hash1);
    expect(new URLSearchParams(hash2.slice(1)).has('projector')).toBe(false);
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('R³: by the link, the figure draws (frames advance, scene finite); a preset keeps it', async () => {
    const { page, errors } = await site.open('#v=2&family=beta&projector=1');
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(true);
    const frames = await onR3(page, (f) => f.script.frames);
    await onR3(page, (f) => f.script.render());
    expect(await onR3(page, (f) => f.script.frames)).toBeGreaterThan(frames);
    expect(await onR3(page, (f) => f.script.scene().every((o) => o.finite) && f.script.curve().drawn)).toBe(true);
    expect(await labelSize(page)).toBeGreaterThanOrEqual(18);
    await page.locator('[data-control="preset"] select').selectOption({ index: 2 });
    await settle(page);
    expect(await onR3(page, (f) => f.getState().display.projector)).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('R³: a bad value gives a notice, projector mode stays off and the rest of the link is kept', async () => {
    const { page, errors } = await site.open('#v=2&family=beta&n=3&projector=yes&samples=100');
    await waitForText(page, /projector = "yes"/);
    const s = await onR3(page, (f) => f.getState());
    expect([s.family, s.samples, s.display.projector ?? false]).toEqual(['beta', 100, false]);
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('S³: by the checkbox and by the link; a bad value gives a notice and keeps the rest', async () => {
    const { page, errors } = await site.open(S3);
    const hash0 = await urlWritten(page);
    await page.locator('[data-control="projector"] input').check();
    const hash1 = await urlWritten(page, hash0);
    expect(new URLSearchParams(hash1.slice(1)).get('projector')).toBe('1');
    expect(await page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(true);
    const frames = await onS3(page, (f) => f.script.frames);
    await onS3(page, (f) => f.script.render());
    expect(await onS3(page, (f) => f.script.frames)).toBeGreaterThan(frames);
    expect(await onS3(page, (f) => f.script.scene().every((o) => o.finite))).toBe(true);
    await page.screenshot({ path: join(SHOTS, 'projector-s3.png') });
    await page.context().close();
    const linked = await site.open(hash1);
    expect(await linked.page.locator('.figure').evaluate((e) => e.classList.contains('projector'))).toBe(true);
    expect(await linked.page.locator('[data-control="projector"] input').isChecked()).toBe(true);
    expect(await labelSize(linked.page)).toBeGreaterThanOrEqual(18);
    await linked.page.context().close();
    const bad = await openPage(site.browser, `${site.url}#space=s3&v=1&kind=bezier&play=0&projector=2`);
    await waitForText(bad.page, /projector = "2"/);
    expect(await onS3(bad.page, (f) => [f.getState().kind, f.getState().display.projector ?? false])).toEqual(['bezier', false]);
    expect([...errors, ...bad.errors]).toEqual([]);
    await bad.page.context().close();
  }, 120_000);
});

describe('axe-core: 0 violations', () => {
  const cases: [string, string, { width: number; height: number }, boolean][] = [
    ['R³ in projector mode', `${R3}&projector=1`, { width: 1280, height: 800 }, false],
    ['S³ in projector mode', `${S3}&projector=1`, { width: 1280, height: 800 }, false],
    ['R³ on a phone', R3, PHONES[0], true],
    ['S³ on a phone', S3, PHONES[0], true],
    ['R³ on a phone in projector mode, in Chinese', `?lang=zh${R3}&projector=1`, PHONES[0], true],
  ];
  for (const [name, path, viewport, touch] of cases) {
    it(name, async () => {
      const context = await site.browser.newContext({ viewport, deviceScaleFactor: 1, hasTouch: touch, isMobile: touch, bypassCSP: true });
      const page = await context.newPage();
      await page.goto(`${site.url}${path}`);
      await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60_000 });
      await settle(page);
      expect(await violations(page)).toEqual([]);
      // And with every group unfolded.
      await unfold(page);
      expect(await violations(page)).toEqual([]);
      await context.close();
    }, 120_000);
  }
});
