/**
 * The R³ half in the browser: every family renders, polygons are edited by pointer and
 * keyboard, per-joint parameters, joint badges, overlays of parameter sets and the comb.
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, settle, urlWritten, useSite, onR3 } from './harness';
import { analyse } from './pixels';


const site = useSite();


const state = (page: Page) => onR3(page, (f) => f.getState());

/** Counts pixels near an sRGB colour in a screenshot of the viewport. */
async function colourPixels(page: Page, hex: string): Promise<number> {
  const { PNG } = await import('pngjs');
  const img = PNG.sync.read(await page.locator('.viewport').screenshot());
  const r0 = parseInt(hex.slice(1, 3), 16);
  const g0 = parseInt(hex.slice(3, 5), 16);
  const b0 = parseInt(hex.slice(5, 7), 16);
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (Math.abs(img.data[i]! - r0) < 40 && Math.abs(img.data[i + 1]! - g0) < 40 && Math.abs(img.data[i + 2]! - b0) < 40) n++;
  }
  return n;
}

/** Types a value into a lil-gui number field (by data-control id) and commits it. */
async function setNumber(page: Page, key: string, value: number): Promise<void> {
  const input = page.locator(`[data-control="${key}"] input`);
  await input.fill(String(value));
  await input.press('Enter');
  await settle(page);
}

/** The text of the plots' SVG export. */
async function plotsSvg(page: Page): Promise<string> {
  const folder = page.locator('.lil-gui .lil-title', { hasText: 'Export / import' });
  if (!(await page.locator('[data-control="export-svg"]').isVisible())) await folder.click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator('[data-control="export-svg"] button').click()]);
  return readFileSync((await dl.path())!, 'utf8');
}

/** Clicks control point i where the figure draws it (a press without a move selects it). */
async function clickPoint(page: Page, i: number): Promise<void> {
  // The pointer picks what was last drawn: let a pending redraw (a rebuilt polygon) happen first.
  await settle(page);
  const box = (await page.locator('.viewport canvas').first().boundingBox())!;
  const at = (await onR3(page, (f, k) => f.script.screenPosition(k), i))!;
  await page.mouse.click(box.x + at.x, box.y + at.y);
  await settle(page);
}

async function preset(page: Page, label: string): Promise<void> {
  await page.locator('[data-control="preset"] select').selectOption({ label });
  await settle(page);
}

describe('R³ families and analysis', () => {
  it('every family of chapters 1–2 can be chosen and draws a finite curve without errors', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    // The families come from the registry (what the core's families() publishes), so a family
    // added there is tested here without being listed; the selector offers exactly those.
    const families = await onR3(page, (f) => f.script.families().map((x) => [x.id, `${x.name} (${x.section})`] as const));
    expect(families.length).toBeGreaterThan(0);
    const offered = await page.locator('[data-control="family"] select option').allTextContents();
    expect(offered).toEqual(families.map((f) => f[1]));
    for (const [id, label] of families) {
      await page.locator('[data-control="family"] select').selectOption({ label });
      await settle(page);
      const s = await state(page);
      expect(s.family).toBe(id);
      const curve = await onR3(page, (f) => f.script.curve(0));
      expect(curve.drawn && curve.finite, id).toBe(true);
      expect((await analyse(await page.locator('.viewport').screenshot())).curvePixels, id).toBeGreaterThan(300);
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('adds, inserts and deletes control points by buttons and keys; segment lists follow', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=xu_wang_cubic`);
    expect((await state(page)).points.length).toBe(7);
    await page.getByText('Add at the end (A)').click();
    let s = await state(page);
    expect(s.points.length).toBe(8);
    expect(s.sets[0]!.segment.length).toBe(5);
    // Select P2 by clicking it (where the figure draws it), then insert and delete with the keyboard.
    await clickPoint(page, 2);
    expect((await state(page)).point).toBe(2);
    await page.locator('.viewport canvas').first().focus();
    await page.keyboard.press('Insert');
    s = await state(page);
    expect(s.points.length).toBe(9);
    await page.keyboard.press('Delete');
    await page.keyboard.press('Delete');
    s = await state(page);
    expect(s.points.length).toBe(7);
    expect(s.sets[0]!.segment.length).toBe(4);
    // Arrow keys nudge the selected point.
    await clickPoint(page, 1);
    expect((await state(page)).point).toBe(1);
    const before = (await state(page)).points[1]!;
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowRight');
    const after = (await state(page)).points[1]!;
    expect(after[1]).toBeCloseTo(before[1] + 0.1, 9);
    expect(after[0]).toBeCloseTo(before[0] + 0.1, 9);
    // Too few points is refused with a message, the polygon kept.
    for (let k = 0; k < 4; k++) await page.keyboard.press('Delete');
    s = await state(page);
    expect(s.points.length).toBe(4);
    expect(await page.locator('.messages').innerText()).toContain('cannot use 3 control points');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('per-joint parameters: one joint at a time, or all at once; badges show G2 at every Beta joint', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=beta`);
    await page.locator('[data-control="all"] input').uncheck();
    await page.locator('[data-control="jointSel"] input').fill('2');
    await page.locator('[data-control="jointSel"] input').press('Enter');
    await page.locator('[data-control="joint-beta1"] input').fill('2.5');
    await page.locator('[data-control="joint-beta1"] input').press('Enter');
    await settle(page);
    let s = await state(page);
    expect(s.sets[0]!.joint.map((j) => j[0])).toEqual([1, 1, 2.5]);
    const badges = await page.locator('.joint-badge').allTextContents();
    expect(badges).toEqual(['C2 G2', 'C2 G2', 'G2']);
    // The residuals are in the badge's tooltip.
    const title = await page.locator('.joint-badge').nth(2).getAttribute('title');
    expect(title).toMatch(/tangent angle .* rad, curvature-vector jump .*\(relative\)/);
    await page.locator('[data-control="all"] input').check();
    await page.locator('[data-control="joint-beta2"] input').fill('3');
    await page.locator('[data-control="joint-beta2"] input').press('Enter');
    await settle(page);
    s = await state(page);
    expect(s.sets[0]!.joint.map((j) => j[1])).toEqual([3, 3, 3]);
    expect(await page.locator('.joint-badge').allTextContents()).toEqual(['C1 G2', 'C1 G2', 'G2']);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('clicking a joint badge selects that joint for editing; the legend tells sets apart by their joint values', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=beta`);
    await page.getByText('Add a set (copy of the active one)').click();
    await settle(page);
    let s = await state(page);
    expect(s.sets.length).toBe(2);
    expect(s.active).toBe(1);
    expect(s.allAtOnce).toBe(true);
    const legendBefore = await page.locator('.set-legend').innerText();
    expect(legendBefore).toBe('A: λ = 0, μ = 0, β1 = 1, β2 = 0\nB: λ = 0, μ = 0, β1 = 1, β2 = 0');
    // Set B's joint 1 gets its own β1 first, so the sliders show something to tell joints apart.
    await page.locator('.joint-badge').nth(1).click();
    await settle(page);
    s = await state(page);
    expect(s.jointSel).toBe(1);
    expect(s.allAtOnce).toBe(false);
    expect(await page.locator('.joint-badge').nth(1).getAttribute('class')).toContain('open');
    expect(await page.locator('[data-control="jointSel"] input').inputValue()).toBe('1');
    await setNumber(page, 'joint-beta1', 2.5);
    // Another badge: the sliders show that joint's values (not the one just edited).
    await page.locator('.joint-badge').nth(2).click();
    await settle(page);
    expect((await state(page)).jointSel).toBe(2);
    expect(await page.locator('[data-control="joint-beta1"] input').inputValue()).toBe('1');
    await page.locator('.joint-badge').nth(1).click();
    await settle(page);
    expect(await page.locator('[data-control="joint-beta1"] input').inputValue()).toBe('2.5');
    await setNumber(page, 'joint-beta2', 3);
    s = await state(page);
    expect(s.sets[1]!.joint).toEqual([[1, 0], [2.5, 3], [1, 0]]);
    expect(s.sets[0]!.joint).toEqual([[1, 0], [1, 0], [1, 0]]);
    expect(s.sets[1]!.segment).toEqual(s.sets[0]!.segment);
    expect(await page.locator('.set-legend').innerText()).toBe('A: λ = 0, μ = 0, β1 = 1, β2 = 0\nB: λ = 0, μ = 0, β1 = (1, 2.5, 1), β2 = (0, 3, 0)');
    // The closed preset: per-joint lists in the legend, and the closing joint reads N−1 → 0.
    await preset(page, 'Beta-spline, closed: β1, β2 and μ = −1');
    expect(await page.locator('.set-legend').innerText()).toBe(
      'A: λ = (0, 1, 0, -1, 0, 0), μ = (0, -1, 0, 0.5, 0, 0), β1 = (1, 1.5, 1, 0.6, 1, 1), β2 = (0, 2, 8, 0, 0, 0)\nB: λ = 0, μ = 0, β1 = 1, β2 = 0',
    );
    // The badges are the label renderer's DOM, written on the next frame: poll.
    await expect.poll(() => page.locator('.joint-badge').count(), { timeout: 5000 }).toBe(6);
    const titles = await page.locator('.joint-badge').evaluateAll((els) => els.map((e) => e.getAttribute('title') ?? ''));
    expect(titles.length).toBe(6);
    expect(titles[0]).toContain('Joint of segments 0 → 1');
    expect(titles[5]).toContain('Joint of segments 5 → 0');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('per-segment sliders beyond the non-negativity range turn amber, for the segment they show', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=beta`);
    await page.locator('[data-control="all"] input').uncheck();
    await page.locator('[data-control="segmentSel"] input').fill('1');
    await page.locator('[data-control="segmentSel"] input').press('Enter');
    const lambda = page.locator('[data-control="segment-lambda"]');
    expect(await lambda.getAttribute('class')).not.toContain('beyond-range');
    await setNumber(page, 'segment-lambda', 2);
    expect((await state(page)).sets[0]!.segment.map((l) => l[0])).toEqual([0, 2, 0, 0]);
    expect(await lambda.getAttribute('class')).toContain('beyond-range');
    expect(await page.locator('[data-control="segment-mu"]').getAttribute('class')).not.toContain('beyond-range');
    expect(await page.locator('.warnings').innerText()).toContain('λ (segment 1) = 2 is outside [-3, 1]');
    // Segment 0 is within range: its sliders are not marked.
    await page.locator('[data-control="segmentSel"] input').fill('0');
    await page.locator('[data-control="segmentSel"] input').press('Enter');
    await settle(page);
    expect(await lambda.getAttribute('class')).not.toContain('beyond-range');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('labels the plots\' x axis t for a single segment, u for a spline and s for arc length', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const xLabels = (svg: string): string[] => [...svg.matchAll(/<text x="[\d.]+" y="\d+">([^<]*)<\/text>\n<polyline/g)].map((m) => m[1]!);
    expect(xLabels(await plotsSvg(page))).toEqual(['t', 't', 't']);
    await page.goto(`${site.url}#v=2&family=gamma`);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    // The basis plot stays over the segment's own t; κ and τ run over the global u.
    expect(xLabels(await plotsSvg(page))).toEqual(['t', 'global parameter u', 'global parameter u']);
    await page.locator('[data-control="plotX"] select').selectOption({ label: 'arc length s' });
    await settle(page);
    expect(xLabels(await plotsSvg(page))).toEqual(['t', 'arc length s', 'arc length s']);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('overlays the parameter sets of figure 2-6 in distinct colours with a legend, and draws the comb', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    await preset(page, 'Fig. 2-6: λ = 0, 1, 3 (μ = 0), planar');
    expect(await page.locator('.set-legend').innerText()).toBe('A: λ = 0, μ = 0\nB: λ = 1, μ = 0\nC: λ = 3, μ = 0');
    expect(await colourPixels(page, '#1d4ed8')).toBeGreaterThan(200);
    expect(await colourPixels(page, '#059669')).toBeGreaterThan(200);
    const combBefore = await colourPixels(page, '#f59e0b');
    await page.locator('[data-control="comb"] input').check();
    await settle(page);
    expect(await colourPixels(page, '#f59e0b')).toBeGreaterThan(combBefore + 1000);
    expect(page.url()).toContain('comb=1');
    // The spatial figure 2-8 too.
    await preset(page, 'Fig. 2-8: λ = 0, 1, 3 (μ = 0), spatial');
    const s = await state(page);
    expect(s.points.some((p) => p[2] !== 0)).toBe(true);
    expect(s.sets.length).toBe(3);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('every preset reproduces from its share link', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    const labels = await page.locator('[data-control="preset"] option').allTextContents();
    for (const label of labels.filter((l) => !l.startsWith('—'))) {
      const before = await page.evaluate(() => location.hash);
      await preset(page, label);
      // The preset's (debounced) link written — polled, the machine may be slow.
      await urlWritten(page, before);
      const link = page.url();
      const points = await onR3(page, (f) => f.getState().sets.map((_, i) => f.script.points(i)));
      const fresh = await openPage(site.browser, link);
      const again = await onR3(fresh.page, (f) => f.getState().sets.map((_, i) => f.script.points(i)));
      expect(again, label).toEqual(points);
      expect(fresh.errors).toEqual([]);
      await fresh.page.context().close();
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('reads a version-1 link, saying (as information, not an error) that it was upgraded', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=1&family=lambda_mu&n=3&p=0.5,-1&pts=-3,0,0;-1,2,0;1,2,0;3,0,0&samples=100`);
    const s = await state(page);
    expect(s.sets[0]!.global).toEqual([0.5, -1]);
    expect(await page.locator('.notice-info').allInnerTexts()).toContainEqual(expect.stringContaining('This link uses schema version 1; it was upgraded to version 2.'));
    expect(await page.locator('.notice-warning, .notice-error').count()).toBe(0);
    expect(page.url()).toContain('v=2');
    expect(page.url()).toContain('g=0.5,-1');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
