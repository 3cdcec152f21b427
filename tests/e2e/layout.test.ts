/**
 * Layout at three sizes (1280 × 800, 768 × 1024, 360 × 740; issue 18): for every R³ preset,
 * every S³ preset and every teaching figure, with a real message shown (a bad link field, a
 * refused value, a preset's note and warnings), no message box (notice or warning) overlaps
 * the box of the drawn curves of the main view, no two point labels overlap, and every
 * labelled point and its label are inside the canvas. The curves' box and the labels come
 * from the scripting handle (`curveBox()`, `labels()`); the message boxes from the DOM a user
 * sees. One page per size and page; the two embeds whose side is not a column beside the views
 * at the README's 640 × 420. Screenshots go to test-results/layout/.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ScreenBox, ScreenLabel } from '../../web/src/figure/scripting';
import { settle, SHOTS, useSite } from './harness';

const site = useSite();
const SIZES = [
  { width: 1280, height: 800 },
  { width: 768, height: 1024 },
  { width: 360, height: 740 },
] as const;
const FIGURES = ['fig-1-1', 'fig-1-2', 'fig-2-1', 'fig-2-2', 'fig-3-1-1', 'fig-3-1-2', 'fig-3-2', 'fig-3-4'];
const DIR = join(SHOTS, 'layout');

/** What one figure shows, read in the page: the curves' box and the labels (client px), the message boxes. */
interface Seen {
  curve: ScreenBox | undefined;
  labels: ScreenLabel[];
  canvas: { width: number; height: number };
  messages: { text: string; box: ScreenBox }[];
}

/** Reads figure `where` (an expression of the page) and the messages inside `root`. */
function seen(page: Page, where: string, root: string): Promise<Seen> {
  return page.evaluate(
    `(() => {
      const f = ${where};
      const root = document.querySelector(${JSON.stringify(root)});
      const canvas = root.querySelector('.viewport canvas');
      const c = canvas.getBoundingClientRect();
      const shift = (b) => b && { left: b.left + c.left, top: b.top + c.top, right: b.right + c.left, bottom: b.bottom + c.top };
      const messages = [...root.querySelectorAll('.notice, .warning')].filter((e) => e.getClientRects().length > 0).map((e) => {
        const r = e.getBoundingClientRect();
        return { text: e.textContent, box: { left: r.left, top: r.top, right: r.right, bottom: r.bottom } };
      });
      return { curve: shift(f.script.curveBox()), labels: f.script.labels(), canvas: { width: c.width, height: c.height }, messages };
    })()`,
  ) as Promise<Seen>;
}

/** Overlap of two boxes (px² over 0.5 px of slack each way; 0 when they only touch). */
const overlap = (a: ScreenBox, b: ScreenBox, slack = 0.5): number =>
  Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left) - slack) * Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) - slack);

/** What is wrong with what a figure shows (empty: nothing). */
function problems(s: Seen, needMessage: boolean): string[] {
  const out: string[] = [];
  if (!s.curve) out.push('no curve drawn');
  if (needMessage && s.messages.length === 0) out.push('no message shown');
  for (const m of s.messages) if (s.curve && overlap(m.box, s.curve) > 0) out.push(`message over the curve: ${m.text}`);
  s.labels.forEach((a, i) => {
    s.labels.slice(i + 1).forEach((b) => {
      if (overlap(a.box, b.box) > 0) out.push(`labels overlap: ${a.text} ${b.text}`);
    });
    const { x, y } = a.point;
    if (!(x >= 0 && y >= 0 && x <= s.canvas.width && y <= s.canvas.height)) out.push(`point ${a.text} outside the canvas`);
    const r = a.box;
    if (r.left < -1 || r.top < -1 || r.right > s.canvas.width + 1 || r.bottom > s.canvas.height + 1) out.push(`label ${a.text} outside the canvas`);
  });
  return out;
}

const APP = 'window.shapeSplinesFigure';
const tag = (s: { width: number; height: number }): string => `${s.width}x${s.height}`;

/** A file name's part from a label ("Fig. 2-8 (λ varied)" → "fig-2-8-varied"). */
const slug = (label: string): string => label.toLowerCase().normalize('NFKD').replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 40);

/** Opens `link` in the app at `size` and checks the figure after each preset of its panel. */
async function presets(space: 'r3' | 's3', link: string, size: { width: number; height: number }): Promise<void> {
  mkdirSync(DIR, { recursive: true });
  const failures: string[] = [];
  const { page, errors } = await site.open(link, size);
  await settle(page);
  const select = page.locator('[data-control="preset"] select');
  // The first option is the prompt ("choose"), not a preset.
  const labels = (await select.locator('option').allTextContents()).slice(1);
  expect(labels.length, space).toBeGreaterThan(2);
  for (const [k, label] of labels.entries()) {
    await select.selectOption({ index: k + 1 });
    await settle(page);
    const s = await seen(page, APP, '.figure');
    for (const p of problems(s, true)) failures.push(`${label}: ${p}`);
    await page.screenshot({ path: join(DIR, `${space}-${k + 1}-${slug(label)}-${tag(size)}.png`) });
  }
  expect(errors).toEqual([]);
  await page.context().close();
  expect(failures).toEqual([]);
}

describe('layout: messages beside the curve, labels apart and inside', () => {
  for (const size of SIZES) {
    // A bad link field: its message stays while the presets change (each adds its own note).
    it(`every R³ preset in the app at ${tag(size)}`, () => presets('r3', '#v=2&family=lambda_mu&g=99,0', size), 90_000);
    it(`every S³ preset in the app at ${tag(size)}`, () => presets('s3', '#space=s3&v=1&play=0&kind=nope', size), 90_000);
  }

  it('the embeds: R³ (its side floats over the view) and S³ without controls or plots (no side): the message under the views', async () => {
    mkdirSync(DIR, { recursive: true });
    const failures: string[] = [];
    for (const [name, link] of [
      ['r3', 'embed.html#v=2&family=lambda_mu&g=99,0'],
      ['s3-bare', 'embed.html?controls=&plots=#space=s3&v=1&play=0&kind=nope'],
    ] as const) {
      const { page, errors } = await site.open(link, { width: 640, height: 420 });
      await settle(page);
      const s = await seen(page, APP, '.figure');
      for (const p of problems(s, true)) failures.push(`${name}: ${p}`);
      await page.screenshot({ path: join(DIR, `embed-${name}-640x420.png`) });
      expect(errors, name).toEqual([]);
      await page.context().close();
    }
    expect(failures).toEqual([]);
  });

  for (const size of SIZES) {
    it(`every teaching figure, with a refused value, at ${tag(size)}`, async () => {
      mkdirSync(DIR, { recursive: true });
      const failures: string[] = [];
      const { page, errors } = await site.open('teach.html', size);
      for (const id of FIGURES) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        await page.waitForFunction((i) => document.getElementById(i)!.dataset.state === 'ready', id, { timeout: 30_000 });
        // The player paused (the layout is the same; the machine's time is not spent drawing it).
        const where = `document.getElementById(${JSON.stringify(id)}).figure`;
        await page.evaluate(`(() => { const f = ${where}; if (f.script.space === 's3') f.script.pause(); })()`);
        // A value beyond every range typed into the figure's first number field: refused, with a message.
        // (a shape parameter: its name shows its range, e.g. "λ [-3, 1]").
        const input = page.locator(`#${id} .panel .lil-controller.lil-number`).filter({ has: page.locator('.lil-name', { hasText: '[' }) }).locator('input >> visible=true').first();
        await input.fill('1e9');
        await input.press('Enter');
        await page.waitForFunction((i) => document.querySelector(`#${i} :is(.notice, .warning)`) !== null, id, { timeout: 10_000 });
        await settle(page);
        const s = await seen(page, where, `#${id}`);
        for (const p of problems(s, true)) failures.push(`${id}: ${p}`);
        await page.locator(`#${id}`).screenshot({ path: join(DIR, `teach-${id}-${tag(size)}.png`) });
      }
      expect(errors).toEqual([]);
      await page.context().close();
      expect(failures).toEqual([]);
    }, 90_000);
  }
});
