/**
 * The uses: embeds (two on one host page, independent, following resizes), the embed
 * snippet, exports and imports (JSON, CSV, PNG, SVG), compressed long links, keyboard-only use.
 */
import { readFileSync } from 'node:fs';
import type { Browser, Download, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseSampledCsv } from '../../web/src/export/csv';
import { launch, openPage, serveDist, type Served } from './harness';
import { analyse } from './pixels';

let served: Served;
let browser: Browser;

beforeAll(async () => {
  served = await serveDist();
  browser = await launch();
});

afterAll(async () => {
  await browser?.close();
  served?.server.close();
});

const state = (page: Page) => page.evaluate(() => window.shapeSplines!.state());

async function exportFile(page: Page, kind: string): Promise<{ name: string; text: string; bytes: Buffer }> {
  const folder = page.locator('.lil-gui .lil-title', { hasText: 'Export / import' });
  if (!(await page.locator('[data-control="export-json"]').isVisible())) await folder.click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-control="export-${kind}"] button`).click()]);
  const path = await (dl as Download).path();
  const bytes = readFileSync(path!);
  return { name: (dl as Download).suggestedFilename(), text: bytes.toString('utf8'), bytes };
}

describe('embeds', () => {
  it('two embeds on one host page work independently and follow resizes', async () => {
    const context = await browser.newContext({ viewport: { width: 1300, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    const a = `${served.url}embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0`;
    const b = `${served.url}embed.html?controls=lambda2&plots=basis#v=2&family=gen_bernstein&n=3&g=0,3,0`;
    await page.setContent(`<!doctype html><h1>Host page</h1><iframe id="a" src="${a}" width="600" height="380" style="border:0"></iframe><iframe id="b" src="${b}" width="600" height="380" style="border:0"></iframe>`);
    const fa = page.frameLocator('#a');
    const fb = page.frameLocator('#b');
    for (const f of [fa, fb]) await f.locator('body[data-ready="true"]').waitFor({ timeout: 30_000 });
    for (const id of ['#a', '#b']) expect((await analyse(await page.locator(id).screenshot())).curvePixels).toBeGreaterThan(300);
    // Only the listed sliders are shown.
    expect(await fa.locator('[data-control="lambda"]').isVisible()).toBe(true);
    expect(await fa.locator('[data-control="family"]').isVisible()).toBe(false);
    expect(await fb.locator('[data-control="lambda2"]').isVisible()).toBe(true);
    expect(await fb.locator('[data-control="lambda1"]').isVisible()).toBe(false);
    const frameB = page.frames().find((f) => f.url().includes('gen_bernstein'))!;
    const frameA = page.frames().find((f) => f.url().includes('lambda_mu'))!;
    const before = await frameB.evaluate(() => Array.from(window.shapeSplinesEmbed!.samplers[0]!.points));
    await fa.locator('[data-control="lambda"] input').fill('-2');
    await fa.locator('[data-control="lambda"] input').press('Enter');
    expect(await frameA.evaluate(() => window.shapeSplinesEmbed!.state().sets[0]!.global[0])).toBe(-2);
    expect(await frameB.evaluate(() => Array.from(window.shapeSplinesEmbed!.samplers[0]!.points))).toEqual(before);
    // The "open in Shape Splines" link carries the exact state, in a new tab.
    const href = await fa.locator('#open-in-app').getAttribute('href');
    expect(href).toContain('g=-2,0');
    expect(await fa.locator('#open-in-app').getAttribute('target')).toBe('_blank');
    // Resize: the canvas follows the iframe.
    await page.evaluate(() => {
      const f = document.getElementById('a') as HTMLIFrameElement;
      f.width = '420';
      f.height = '300';
    });
    await page.waitForTimeout(400);
    const w = await frameA.evaluate(() => window.shapeSplinesEmbed!.view.renderer.domElement.clientWidth);
    expect(w).toBeLessThanOrEqual(420);
    expect(w).toBeGreaterThan(300);
    expect((await analyse(await page.locator('#a').screenshot())).curvePixels).toBeGreaterThan(200);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('the Embed dialog gives an iframe snippet for the current state', async () => {
    const { page, errors } = await openPage(browser, `${served.url}#v=2&family=lambda_mu&g=0.5,0`);
    await exportFileless(page);
    const snippet = await page.locator('dialog.embed-dialog textarea').inputValue();
    expect(snippet).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/some\/sub\/path\/embed\.html\?controls=lambda,mu#v=2&amp;family=lambda_mu/);
    expect(snippet).toContain('width="640" height="420"');
    await page.locator('dialog.embed-dialog input[name="controls"]').fill('mu');
    expect(await page.locator('dialog.embed-dialog textarea').inputValue()).toContain('embed.html?controls=mu#');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

async function exportFileless(page: Page): Promise<void> {
  const folder = page.locator('.lil-gui .lil-title', { hasText: 'Export / import' });
  await folder.click();
  await page.locator('[data-control="export-embed"] button').click();
  await page.locator('dialog.embed-dialog').waitFor();
}

describe('exports and imports', () => {
  it('JSON and CSV round-trip; PNG and SVG are real files', async () => {
    const { page, errors } = await openPage(browser, `${served.url}#v=2&family=gamma&comb=1`);
    await page.locator('[data-control="preset"] select').selectOption({ label: 'Gamma-spline: λ of segments 1–2 = 0, 1, 3' });
    await page.waitForTimeout(300);
    const s0 = await state(page);
    const json = await exportFile(page, 'json');
    expect(json.name).toBe('shape-splines-state.json');
    const csv = await exportFile(page, 'csv');
    const sets = parseSampledCsv(csv.text);
    const sampled = await page.evaluate(() => window.shapeSplines!.samplers.slice(0, 3).map((s) => Array.from(s.points)));
    expect([...sets.keys()]).toEqual(['A', 'B', 'C']);
    expect(sets.get('A')).toEqual(sampled[0]);
    expect(sets.get('C')).toEqual(sampled[2]);
    const png = await exportFile(page, 'png');
    expect(png.bytes.subarray(1, 4).toString()).toBe('PNG');
    expect((await analyse(png.bytes)).curvePixels).toBeGreaterThan(300);
    const svg = await exportFile(page, 'svg');
    expect(svg.text).toContain('<svg');
    expect((svg.text.match(/<polyline/g) ?? []).length).toBeGreaterThanOrEqual(5 + 3 + 3);
    // Change the state, then import the saved JSON: the saved state comes back exactly.
    await page.locator('[data-control="preset"] select').selectOption({ label: 'Fig. 2-6: λ = 0, 1, 3 (μ = 0), planar' });
    await page.waitForTimeout(200);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'state.json', mimeType: 'application/json', buffer: Buffer.from(json.text) });
    await page.waitForTimeout(300);
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toContain('Opened state.json.');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a corrupted JSON import is refused with a message and the current state kept', async () => {
    const { page, errors } = await openPage(browser, `${served.url}#v=2&family=beta`);
    const s0 = await state(page);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"format":"shape-splines","state":{"points":[[1,2') });
    await page.waitForTimeout(200);
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toMatch(/broken\.json: The file is not valid JSON/);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'other.json', mimeType: 'application/json', buffer: Buffer.from('{"hello":1}') });
    await page.waitForTimeout(200);
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toContain('other.json: The file is not a Shape Splines state');
    // A valid file with one bad field: the rest is kept, the field falls back with a notice.
    const doc = { format: 'shape-splines', version: 2, space: 'r3', state: { ...s0, samples: 'many' } };
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'partial.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(doc)) });
    await page.waitForTimeout(200);
    const s1 = await state(page);
    expect(s1.points).toEqual(s0.points);
    expect(s1.samples).toBe(256);
    expect(await page.locator('.messages').innerText()).toContain('partial.json: samples = "many" is not an integer');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('links and keyboard', () => {
  it('a long state is compressed into a versioned payload and restores exactly', async () => {
    const pts = Array.from({ length: 120 }, (_, i) => `${(i * 0.37).toFixed(3)},${Math.sin(i).toFixed(4)},${Math.cos(i * 0.7).toFixed(4)}`).join(';');
    const { page, errors } = await openPage(browser, `${served.url}#v=2&family=xu_wang_cubic&pts=${pts}`);
    await page.waitForTimeout(400);
    const h = await page.evaluate(() => location.hash);
    expect(h).toMatch(/^#z=1\.[A-Za-z0-9_-]+$/);
    expect(h.length).toBeLessThan(pts.length);
    const points = await page.evaluate(() => Array.from(window.shapeSplines!.samplers[0]!.points));
    const fresh = await openPage(browser, page.url());
    expect(await fresh.page.evaluate(() => Array.from(window.shapeSplines!.samplers[0]!.points))).toEqual(points);
    const broken = await openPage(browser, `${served.url}#z=1.AAAA`);
    expect(await broken.page.locator('.messages').innerText()).toContain('The compressed link is damaged');
    expect(errors.concat(fresh.errors, broken.errors)).toEqual([]);
    for (const p of [page, fresh.page, broken.page]) await p.context().close();
  });

  it('keyboard only: Tab to a slider and change it; focus the view and move a point with the arrows', async () => {
    const { page, errors } = await openPage(browser, served.url);
    const before = await state(page);
    // Tab until the λ field has focus (visible focus ring), then nudge it with the arrow keys.
    let found = false;
    for (let k = 0; k < 40 && !found; k++) {
      await page.keyboard.press('Tab');
      found = await page.evaluate(() => document.activeElement?.closest('[data-control="lambda"]') !== null);
    }
    expect(found).toBe(true);
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Enter');
    await page.waitForTimeout(150);
    const afterSlider = await state(page);
    expect(afterSlider.sets[0]!.global[0]).toBeGreaterThan(before.sets[0]!.global[0]!);
    // Shift+Tab back to the canvas (it is in the tab order), select the next point with N, nudge it.
    let onCanvas = false;
    for (let k = 0; k < 40 && !onCanvas; k++) {
      await page.keyboard.press('Shift+Tab');
      onCanvas = await page.evaluate(() => document.activeElement?.tagName === 'CANVAS');
    }
    expect(onCanvas).toBe(true);
    await page.keyboard.press('n');
    await page.keyboard.press('ArrowUp');
    await page.waitForTimeout(100);
    const moved = await state(page);
    expect(moved.points[0]![1]).toBeCloseTo(before.points[0]![1] + 0.1, 9);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
