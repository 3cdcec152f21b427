/**
 * The uses: embeds (an R³ and an S³ one on one host page, independent, following resizes;
 * Chinese chrome), the Embed dialog of both apps, exports and imports (JSON, CSV, PNG, SVG),
 * compressed long links, keyboard-only use.
 */
import { readFileSync } from 'node:fs';
import type { Download, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { parseSampledCsv } from '../../web/src/export/csv';
import { openPage, settle, waitForText, useSite, onR3, onS3 } from './harness';
import { analyse } from './pixels';


const site = useSite();


const state = (page: Page) => onR3(page, (f) => f.getState());

async function exportFile(page: Page, kind: string): Promise<{ name: string; text: string; bytes: Buffer }> {
  const folder = page.locator('.lil-gui .lil-title', { hasText: 'Export / import' });
  if (!(await page.locator('[data-control="export-json"]').isVisible())) await folder.click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-control="export-${kind}"] button`).click()]);
  const path = await (dl as Download).path();
  const bytes = readFileSync(path!);
  return { name: (dl as Download).suggestedFilename(), text: bytes.toString('utf8'), bytes };
}

describe('embeds', () => {
  it('an R³ and an S³ embed on one host page render, work independently and follow resizes', async () => {
    const context = await site.browser.newContext({ viewport: { width: 1300, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    const a = `${site.url}embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0`;
    const b = `${site.url}embed.html?controls=lambda1,lambda2,lambda3&plots=body#space=s3&v=1&play=0`;
    await page.setContent(`<!doctype html><h1>Host page</h1><iframe id="a" src="${a}" width="600" height="380" style="border:0"></iframe><iframe id="b" src="${b}" width="640" height="400" style="border:0"></iframe>`);
    const fa = page.frameLocator('#a');
    const fb = page.frameLocator('#b');
    for (const f of [fa, fb]) await f.locator('body[data-ready="true"]').waitFor({ timeout: 30_000 });
    for (const id of ['#a', '#b']) await expect.poll(async () => (await analyse(await page.locator(id).screenshot())).curvePixels, { timeout: 30_000 }).toBeGreaterThan(300);
    expect(await fb.locator('body').getAttribute('data-space')).toBe('s3');
    // Only the listed controls are shown; the S³ embed shows its orientation view.
    expect(await fa.locator('[data-control="lambda"]').isVisible()).toBe(true);
    expect(await fa.locator('[data-control="family"]').isVisible()).toBe(false);
    expect(await fb.locator('[data-control="seg-lambda2"]').isVisible()).toBe(true);
    expect(await fb.locator('[data-control="kind"]').isVisible()).toBe(false);
    expect(await fb.locator('[data-control="export-embed"]').isVisible()).toBe(false);
    expect(await fb.locator('.body-viewport').isVisible()).toBe(true);
    const frameB = page.frames().find((f) => f.url().includes('space=s3'))!;
    const frameA = page.frames().find((f) => f.url().includes('lambda_mu'))!;
    const r3Points = () => onR3(frameA, (f) => f.script.points(0));
    const s3Quats = () => onS3(frameB, (f) => f.script.quaternions(0));
    const r3Before = await r3Points();
    const s3Before = await s3Quats();
    // A slider in the R³ embed changes only the R³ figure.
    await fa.locator('[data-control="lambda"] input').fill('-2');
    await fa.locator('[data-control="lambda"] input').press('Enter');
    expect(await onR3(frameA, (f) => f.getState().sets[0]!.global[0])).toBe(-2);
    expect(await r3Points()).not.toEqual(r3Before);
    expect(await s3Quats()).toEqual(s3Before);
    // A slider in the S³ embed changes only the S³ figure.
    const r3After = await r3Points();
    await fb.locator('[data-control="seg-lambda2"] input').fill('2');
    await fb.locator('[data-control="seg-lambda2"] input').press('Enter');
    const s3State = await onS3(frameB, (f) => f.getState());
    expect(s3State.sets[0]!.params.every((l) => l[1] === 2)).toBe(true);
    expect(await s3Quats()).not.toEqual(s3Before);
    expect(await r3Points()).toEqual(r3After);
    // The "open in Shape Splines" links carry the exact state, in a new tab.
    const href = await fa.locator('#open-in-app').getAttribute('href');
    expect(href).toContain('g=-2,0');
    expect(await fa.locator('#open-in-app').getAttribute('target')).toBe('_blank');
    expect(await fa.locator('#open-in-app').innerText()).toBe('Open in Shape Splines ↗');
    const s3Href = new URL((await fb.locator('#open-in-app').getAttribute('href'))!, frameB.url()).href;
    const opened = await openPage(site.browser, s3Href);
    expect(await onS3(opened.page, (f) => f.getState())).toEqual(s3State);
    expect(await onS3(opened.page, (f) => f.script.quaternions(0))).toEqual(await s3Quats());
    expect(opened.errors).toEqual([]);
    await opened.page.context().close();
    // Resize: both canvases follow their iframes.
    const s3Views = () =>
      frameB.evaluate(() => {
        const view = document.querySelector<HTMLCanvasElement>('.s3-viewport canvas')!;
        const body = document.querySelector<HTMLCanvasElement>('.body-viewport canvas')!;
        const side = document.querySelector('.side')!.getBoundingClientRect().width;
        return { views: view.clientWidth + body.clientWidth, side, height: view.clientHeight };
      });
    const small = await s3Views();
    expect(small.views + small.side).toBeGreaterThan(600);
    expect(small.views + small.side).toBeLessThanOrEqual(640);
    await page.evaluate(() => {
      for (const [id, w, h] of [['a', 420, 300], ['b', 900, 520]] as const) {
        const f = document.getElementById(id) as HTMLIFrameElement;
        f.width = String(w);
        f.height = String(h);
      }
    });
    // The figures follow their frames' resizes (a ResizeObserver in each).
    await frameA.waitForFunction(() => document.querySelector<HTMLCanvasElement>('.viewport canvas')!.clientWidth <= 420, null, { timeout: 30_000 });
    await settle(frameA);
    // The R³ embed's canvas beside its controls' column: together they fill the frame.
    const [wa, sideA] = await frameA.evaluate(() => [document.querySelector<HTMLCanvasElement>('.viewport canvas')!.clientWidth, document.querySelector('.side')!.getBoundingClientRect().width]);
    expect(wa + sideA!).toBeLessThanOrEqual(420);
    expect(wa + sideA!).toBeGreaterThan(400);
    expect(wa).toBeGreaterThan(220);
    const large = await s3Views();
    expect(large.views + large.side).toBeGreaterThan(860);
    expect(large.views + large.side).toBeLessThanOrEqual(900);
    expect(large.views).toBeGreaterThan(small.views + 200);
    expect(large.height).toBeGreaterThan(small.height + 100);
    for (const id of ['#a', '#b']) expect((await analyse(await page.locator(id).screenshot())).curvePixels).toBeGreaterThan(200);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('an embed with lang=zh shows Chinese chrome and links to the Chinese app', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}embed.html?lang=zh&controls=lambda#v=2&family=lambda_mu&g=0.5,0`, { width: 640, height: 420 });
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    const link = page.locator('#open-in-app');
    expect(await link.innerText()).toBe('在 Shape Splines 中打开 ↗');
    expect(await link.getAttribute('href')).toMatch(/^\.\/index\.html\?lang=zh#v=2&/);
    expect(await page.locator('.r3-figure canvas').first().getAttribute('aria-label')).toContain('曲线视图');
    expect(await page.locator('.lil-root > .lil-title').innerText()).toBe('参数');
    expect(await page.title()).toBe('Shape Splines 图形');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the Embed dialog: checkboxes, size, language and keyboard change and drive the snippet', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0.5,0`);
    const snippet = () => page.locator('dialog.embed-dialog textarea').inputValue();
    await openEmbed(page);
    // Focus is in the dialog on open.
    expect(await page.evaluate(() => document.activeElement?.closest('dialog.embed-dialog') !== null)).toBe(true);
    expect(await snippet()).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/some\/sub\/path\/embed\.html\?controls=lambda,mu#v=2&amp;family=lambda_mu/);
    expect(await snippet()).toContain('width="640" height="420"');
    // The checkboxes are the figure's own controls.
    const box = (id: string) => page.locator(`dialog.embed-dialog input[name="controls"][value="${id}"]`);
    expect(await box('lambda').isChecked()).toBe(true);
    expect(await box('family').isChecked()).toBe(false);
    expect(await page.locator('dialog.embed-dialog input[name="controls"][value^="export-"]').count()).toBe(0);
    await box('lambda').uncheck();
    expect(await snippet()).toContain('embed.html?controls=mu#');
    await box('family').check();
    expect(await snippet()).toContain('embed.html?controls=family,mu#');
    await page.locator('dialog.embed-dialog input[name="plots"][value="curvature"]').check();
    expect(await snippet()).toContain('?controls=family,mu&amp;plots=curvature#');
    await page.locator('dialog.embed-dialog button[data-bulk="none"]').click();
    expect(await snippet()).toContain('?controls=&amp;plots=curvature#');
    // A bad size is clamped with a message; the language goes into the query.
    await page.locator('dialog.embed-dialog input[name="width"]').fill('5');
    expect(await snippet()).toContain('width="120" height="420"');
    expect(await page.locator('dialog.embed-dialog [role="status"]').innerText()).toContain('from 120 to 4000');
    await page.locator('dialog.embed-dialog select[name="lang"]').selectOption('zh');
    expect(await snippet()).toContain('plots=curvature&amp;lang=zh#');
    // The snippet's src opens an embed with those options.
    const src = (await snippet()).match(/src="([^"]+)"/)![1]!.replace(/&amp;/g, '&');
    const embed = await openPage(site.browser, src);
    expect(await embed.page.locator('#open-in-app').innerText()).toBe('在 Shape Splines 中打开 ↗');
    expect(await embed.page.locator('[data-control="mu"]').isVisible()).toBe(false);
    expect(await embed.page.locator('.plots canvas:visible').count()).toBe(1);
    expect(await embed.page.locator('.lil-root').isVisible()).toBe(false);
    expect(await onR3(embed.page, (f) => f.getState())).toEqual(await state(page));
    expect(embed.errors).toEqual([]);
    await embed.page.context().close();
    // Escape closes it and focus returns to the Embed button.
    await page.keyboard.press('Escape');
    // The dialog's close event (which removes it) is a task after the keypress: poll.
    await expect.poll(() => page.locator('dialog.embed-dialog').count(), { timeout: 5000 }).toBe(0);
    expect(await page.evaluate(() => document.activeElement?.closest('[data-control="export-embed"]') !== null)).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the S³ app has an Embed button whose snippet opens the same S³ state', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#space=s3&v=1&play=0`);
    await openEmbed(page);
    const snippet = await page.locator('dialog.embed-dialog textarea').inputValue();
    expect(snippet).toMatch(/embed\.html\?controls=seg-lambda1,seg-lambda2,seg-lambda3,play,t&amp;plots=body#space=s3&amp;/);
    expect(await page.locator('dialog.embed-dialog input[name="plots"][value="omega"]').isChecked()).toBe(false);
    expect(await page.locator('dialog.embed-dialog input[name="controls"][value="proj"]').count()).toBe(1);
    const src = snippet.match(/src="([^"]+)"/)![1]!.replace(/&amp;/g, '&');
    const embed = await openPage(site.browser, src, { width: 720, height: 460 });
    expect(await embed.page.evaluate(() => document.body.dataset.ready)).toBe('true');
    expect(await onS3(embed.page, (f) => f.getState())).toEqual(await onS3(page, (f) => f.getState()));
    expect(await onS3(embed.page, (f) => f.script.quaternions(1))).toEqual(await onS3(page, (f) => f.script.quaternions(1)));
    expect(await embed.page.locator('[data-control="play"]').isVisible()).toBe(true);
    expect(await embed.page.locator('[data-control="proj"]').isVisible()).toBe(false);
    expect((await analyse(await embed.page.screenshot())).curvePixels).toBeGreaterThan(300);
    expect(errors.concat(embed.errors)).toEqual([]);
    await embed.page.context().close();
    await page.context().close();
  });
});

/** Opens the panel folder holding the Embed button (if closed) and the dialog. */
async function openEmbed(page: Page): Promise<void> {
  const button = page.locator('[data-control="export-embed"] button');
  if (!(await button.isVisible())) await page.locator('.lil-gui:has(> .lil-children > [data-control="export-embed"]) > .lil-title').click();
  await button.click();
  await page.locator('dialog.embed-dialog').waitFor();
}

describe('exports and imports', () => {
  it('JSON and CSV round-trip; PNG and SVG are real files', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=gamma&comb=1`);
    await page.locator('[data-control="preset"] select').selectOption({ label: 'Gamma-spline: λ of segments 1–2 = 0, 1, 3' });
    await settle(page);
    const s0 = await state(page);
    const json = await exportFile(page, 'json');
    expect(json.name).toBe('shape-splines-state.json');
    const csv = await exportFile(page, 'csv');
    const sets = parseSampledCsv(csv.text);
    const sampled = await onR3(page, (f) => [0, 1, 2].map((k) => f.script.points(k)));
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
    await settle(page);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'state.json', mimeType: 'application/json', buffer: Buffer.from(json.text) });
    await waitForText(page, 'Opened state.json.');
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toContain('Opened state.json.');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a corrupted JSON import is refused with a message and the current state kept', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=beta`);
    const s0 = await state(page);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"format":"shape-splines","state":{"points":[[1,2') });
    await waitForText(page, 'broken.json:');
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toMatch(/broken\.json: The file is not valid JSON/);
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'other.json', mimeType: 'application/json', buffer: Buffer.from('{"hello":1}') });
    await waitForText(page, 'other.json:');
    expect(await state(page)).toEqual(s0);
    expect(await page.locator('.messages').innerText()).toContain('other.json: The file is not a Shape Splines state');
    // A valid file with one bad field: the rest is kept, the field falls back with a notice.
    const doc = { format: 'shape-splines', version: 2, space: 'r3', state: { ...s0, samples: 'many' } };
    await page.locator('.r3-figure input[type="file"]').setInputFiles({ name: 'partial.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(doc)) });
    await waitForText(page, 'Opened partial.json.');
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
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=xu_wang_cubic&pts=${pts}`);
    await page.waitForFunction(() => location.hash.startsWith('#z='), null, { timeout: 5000 });
    const h = await page.evaluate(() => location.hash);
    expect(h).toMatch(/^#z=1\.[A-Za-z0-9_-]+$/);
    expect(h.length).toBeLessThan(pts.length);
    const points = await onR3(page, (f) => f.script.points(0));
    const fresh = await openPage(site.browser, page.url());
    expect(await onR3(fresh.page, (f) => f.script.points(0))).toEqual(points);
    const broken = await openPage(site.browser, `${site.url}#z=1.AAAA`);
    expect(await broken.page.locator('.messages').innerText()).toContain('The compressed link is damaged');
    expect(errors.concat(fresh.errors, broken.errors)).toEqual([]);
    for (const p of [page, fresh.page, broken.page]) await p.context().close();
  });

  it('keyboard only: Tab to a slider and change it; focus the view and move a point with the arrows', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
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
    await settle(page);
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
    await settle(page);
    const moved = await state(page);
    expect(moved.points[0]![1]).toBeCloseTo(before.points[0]![1] + 0.1, 9);
    // N again: point 1 is selected, and the link carries the selection (pt=1) into a fresh page.
    await page.keyboard.press('n');
    await page.waitForFunction(() => location.hash.includes('pt=1'), null, { timeout: 5000 });
    expect((await state(page)).point).toBe(1);
    const again = await openPage(site.browser, page.url());
    expect((await state(again.page)).point).toBe(1);
    expect(await onR3(again.page, (f) => f.script.scene().find((o) => o.name === 'P1')!.scale > f.script.scene().find((o) => o.name === 'P0')!.scale)).toBe(true);
    expect(again.errors).toEqual([]);
    await again.page.context().close();
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
