/**
 * The S³ half in headless Chromium (WebGL2 through SwiftShader), served from `dist/` under a
 * sub-path: the page loads without console errors; projected curves are drawn; the thesis's
 * Examples 1 and 2 show their four parameter sets in four colours; dragging keeps points on
 * S³; projections switch; a curve through the pole is split with no NaN and no overlong
 * segment; the rigid body turns when scrubbing and playing, and rotating a keyframe with the
 * gizmo changes the spline; a share link reproduces the sampled quaternions (for every preset,
 * the orientation view's camera included); reduced motion
 * is honoured; the 360 px phone layout renders.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { frames, openPage, settle, urlWritten, useSite, SHOTS, onS3, exposedSpace, waitForSpace } from './harness';


const site = useSite();


/** Set colours A–D (web/src/ui/palette.ts). */
const SET_COLORS = ['#d62828', '#1d4ed8', '#059669', '#7c3aed'];

const s3url = (rest = ''): string => `${site.url}#space=s3&v=1${rest}`;
const state = (page: Page) => onS3(page, (f) => f.getState());
const quats = (page: Page, set?: number): Promise<number[]> => onS3(page, (f, s) => f.script.quaternions(s), set);
const bodyQ = (page: Page): Promise<number[]> => onS3(page, (f) => f.script.bodyQuaternion());
const hash = (page: Page): Promise<string> => page.evaluate(() => location.hash);
const norm = (q: readonly number[]): number => Math.hypot(...q);
/** Distance between two orientations (q ≡ −q). */
const rotDist = (a: readonly number[], b: readonly number[]): number => Math.min(norm(a.map((x, i) => x - b[i]!)), norm(a.map((x, i) => x + b[i]!)));

/** Pixels within a tolerance of an sRGB colour in a PNG. */
function colourPixels(png: Buffer, hex: string, tol = 40): number {
  const img = PNG.sync.read(png);
  const r0 = parseInt(hex.slice(1, 3), 16);
  const g0 = parseInt(hex.slice(3, 5), 16);
  const b0 = parseInt(hex.slice(5, 7), 16);
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    if (Math.abs(img.data[i]! - r0) < tol && Math.abs(img.data[i + 1]! - g0) < tol && Math.abs(img.data[i + 2]! - b0) < tol) n++;
  }
  return n;
}

function distinctColours(png: Buffer): number {
  const img = PNG.sync.read(png);
  const set = new Set<number>();
  for (let i = 0; i < img.data.length; i += 4) set.add(((img.data[i]! >> 4) << 8) | ((img.data[i + 1]! >> 4) << 4) | (img.data[i + 2]! >> 4));
  return set.size;
}

const shot = (page: Page, selector = '.s3-viewport'): Promise<Buffer> => page.locator(selector).screenshot();

async function preset(page: Page, id: string): Promise<void> {
  const label = await onS3(page, (f, x) => f.script.presets().find((p) => p.id === x)!.label, id);
  await page.locator('[data-control="preset"] select').selectOption({ label });
  await settle(page);
}

async function setNumber(page: Page, key: string, value: number): Promise<void> {
  const input = page.locator(`[data-control="${key}"] input`);
  await input.fill(String(value));
  await input.press('Enter');
  await settle(page);
}

/** Waits for the debounced URL write and returns the hash. */
async function settledHash(page: Page, previous: string): Promise<string> {
  await urlWritten(page, previous);
  return hash(page);
}

/** Drags S³ handle i by (dx, dy) CSS pixels with the mouse. */
async function dragHandle(page: Page, i: number, dx: number, dy: number): Promise<void> {
  const box = (await page.locator('.s3-viewport canvas').first().boundingBox())!;
  const at = (await onS3(page, (f, k) => f.script.screenPosition(k), i))!;
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.mouse.down();
  await page.mouse.move(box.x + at.x + dx, box.y + at.y + dy, { steps: 10 });
  await page.mouse.up();
  await settle(page);
}

/** Every line buffer of every parameter set's curve, and what reached the GPU: finite, short segments, inside the clip ball. */
function checkLines(page: Page) {
  return onS3(page, (fig) => {
    const problems: string[] = [];
    let longest = 0;
    let farthest = 0;
    const check = (name: string, a: ArrayLike<number>, chord: number, clip: number): void => {
      for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) return void problems.push(`${name}: non-finite at ${i}`);
      for (let i = 0; i + 5 < a.length; i += 6) {
        const len = Math.hypot(a[i + 3]! - a[i]!, a[i + 4]! - a[i + 1]!, a[i + 5]! - a[i + 2]!);
        longest = Math.max(longest, len);
        farthest = Math.max(farthest, Math.hypot(a[i]!, a[i + 1]!, a[i + 2]!), Math.hypot(a[i + 3]!, a[i + 4]!, a[i + 5]!));
        if (len > chord + 1e-6) problems.push(`${name}: segment ${i / 6} is ${len} long`);
      }
      for (let i = 0; i + 2 < a.length; i += 3) if (Math.hypot(a[i]!, a[i + 1]!, a[i + 2]!) > clip + 1e-3) problems.push(`${name}: point ${i / 3} beyond the clip`);
    };
    const curves = fig.getState().sets.map((_, k) => fig.script.curve(k));
    curves.forEach((s, k) => {
      check(`line ${k}`, s.line, s.maxChord, s.clipRadius);
      check(`polygon ${k}`, s.polygon, s.maxChord, s.clipRadius);
      if (!s.control.every(Number.isFinite)) problems.push(`control ${k}: non-finite`);
    });
    const first = curves[0]!;
    check('grid', fig.script.grid(), first.maxChord, first.clipRadius);
    // The GPU side: the instance buffers of the drawn lines.
    // Hidden lines are not uploaded; they may still refer to a view that wasm memory growth
    // detached (it is replaced when they are shown again).
    for (const o of fig.script.scene()) if (o.visible && !o.finite) problems.push(`GPU buffer of ${o.name || o.role}: non-finite`);
    return { problems, longest, farthest, runs: first.runs, clip: first.clipRadius, chord: first.maxChord };
  });
}

describe('S³ app', () => {
  it('loads with no console errors and draws the projected curves; Example 3 loads, is drawn and is G¹ at every joint', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    expect(await page.evaluate(() => document.body.dataset.ready)).toBe('true');
    expect(await page.locator('[data-space-tab="s3"]').getAttribute('aria-current')).toBe('page');
    // The default scene: orientation keyframes, two parameter sets, stereographic from −1.
    let s = await state(page);
    expect([s.kind, s.points.length, s.sets.length, s.projection]).toEqual(['spline', 6, 2, 'stereo-neg']);
    await settle(page);
    let png = await shot(page);
    for (let i = 0; i < 2; i++) expect(colourPixels(png, SET_COLORS[i]!), `set ${i}`).toBeGreaterThan(300);
    expect(distinctColours(await shot(page, '.body-viewport'))).toBeGreaterThan(20);
    await page.screenshot({ path: join(SHOTS, 's3-app.png') });
    // Example 3 (Figure 2): six data points, three sets.
    await preset(page, 'ex3');
    s = await state(page);
    expect([s.kind, s.points.length, s.sets.length, s.projection]).toEqual(['spline', 6, 3, 'w0']);
    png = await shot(page);
    for (let i = 0; i < 3; i++) expect(colourPixels(png, SET_COLORS[i]!), `Example 3 set ${i}`).toBeGreaterThan(300);
    // Unit samples, with fourth component 0 (the thesis's data), G¹ residuals shown and ≤ 1e-9.
    for (let set = 0; set < 3; set++) {
      const q = await quats(page, set);
      for (let k = 0; k < q.length; k += 4) {
        expect(Math.abs(norm(q.slice(k, k + 4)) - 1)).toBeLessThan(1e-12);
        expect(q[k + 3]).toBe(0);
      }
    }
    const analysis = await page.locator('.s3-analysis').innerText();
    expect(analysis).toMatch(/G¹ residual per joint \(rad\): /);
    const g1 = await onS3(page, (f) => f.script.curve(2).g1);
    expect(g1.length).toBe(4);
    for (const r of g1) expect(r >= 0 && r <= 1e-9).toBe(true);
    await page.screenshot({ path: join(SHOTS, 's3-example3.png') });
    expect(errors).toEqual([]);
    expect(site.served.requests.every((p) => p.startsWith('/some/sub/path/'))).toBe(true);
    await page.context().close();
  });

  it('Examples 1 and 2 show four curves in four colours (both readings of set B), on the unit sphere of the w = 0 view', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    for (const id of ['ex1-text', 'ex1-caption', 'ex2-text', 'ex2-caption']) {
      await preset(page, id);
      const s = await state(page);
      expect(s.kind).toBe('bezier');
      expect(s.projection).toBe('w0');
      expect(s.sets.map((x) => x.label)).toEqual(['A', id.endsWith('text') ? 'B (text)' : 'B (caption)', 'C', 'D']);
      const png = await shot(page);
      for (let i = 0; i < 4; i++) expect(colourPixels(png, SET_COLORS[i]!), `${id} set ${i}`).toBeGreaterThan(150);
      // Exact in this view: every drawn point of every set lies on the unit sphere.
      const off = await onS3(page, (f) =>
        Math.max(
          ...f.getState().sets.map((_, k) => f.script.curve(k)).map((sm) => {
            let worst = 0;
            const l = sm.line;
            for (let k = 0; k + 2 < l.length; k += 3) worst = Math.max(worst, Math.abs(Math.hypot(l[k]!, l[k + 1]!, l[k + 2]!) - 1));
            return worst;
          }),
        ),
      );
      expect(off).toBeLessThan(1e-6);
      if (id === 'ex1-caption') await page.locator('.s3-viewport').screenshot({ path: join(SHOTS, 's3-example1-caption.png') });
    }
    expect(await page.locator('.warnings').innerText()).toContain('Set D: λ1 = 1.8 is outside [-3, 1]');
    expect(await page.locator('.set-legend').innerText()).toContain('B (caption): λ = (1, -2, -1)');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('dragging a control point keeps it on S³ (w = 0 view: on its sphere; stereographic: anywhere) and is kept in the URL', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    await preset(page, 'ex1-text');
    const before = await state(page);
    const q0 = await quats(page);
    let h0 = await hash(page);
    await dragHandle(page, 1, 40, -50);
    let h1 = await settledHash(page, h0);
    let s = await state(page);
    const p = s.points[1]!;
    expect(p).not.toEqual(before.points[1]);
    expect(Math.abs(norm(p) - 1)).toBeLessThan(3e-6);
    // The hidden component stays 0: the thesis's points stay thesis points.
    expect(Math.abs(p[3])).toBeLessThan(1e-6);
    expect(await quats(page)).not.toEqual(q0);
    expect(await onS3(page, (f) => f.getState().sets.every((_, k) => f.script.curve(k).normError < 1e-12))).toBe(true);
    expect(h1).toContain(`q=${before.points[0]!.join(',')};${p.join(',')};`);
    // Stereographic: any place in R³ is the image of a point of S³.
    await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from −1 (identity at the origin)' });
    await settle(page);
    h0 = await hash(page);
    await dragHandle(page, 2, -60, 30);
    h1 = await settledHash(page, h0);
    s = await state(page);
    expect(s.points[2]).not.toEqual(before.points[2]);
    expect(Math.abs(norm(s.points[2]!) - 1)).toBeLessThan(3e-6);
    expect(Math.abs(s.points[2]![3])).toBeGreaterThan(1e-3);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('dragging a point by touch moves it and keeps it on S³', async () => {
    const context = await site.browser.newContext({ viewport: { width: 800, height: 700 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    await page.goto(s3url('&play=0'));
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    const box = (await page.locator('.s3-viewport canvas').first().boundingBox())!;
    const at = (await onS3(page, (f) => f.script.screenPosition(3)))!;
    const before = (await state(page)).points[3]!;
    const cdp = await context.newCDPSession(page);
    const x0 = box.x + at.x;
    const y0 = box.y + at.y;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
    for (let k = 1; k <= 8; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + 5 * k, y: y0 - 6 * k }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await settle(page);
    const after = (await state(page)).points[3]!;
    expect(rotDist(after, before)).toBeGreaterThan(1e-3);
    expect(Math.abs(norm(after) - 1)).toBeLessThan(3e-6);
    await context.close();
  });

  it('switching projection changes the view, the axes and the grid; the 4D rotation turns the hidden dimension into view', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    await preset(page, 'ex2-text');
    const line = (): Promise<number[]> => onS3(page, (f) => f.script.curve(0).line.slice(0, 60));
    const grid = (): Promise<number> => onS3(page, (f) => f.script.grid().length);
    const axes = (): Promise<string[]> => page.locator('.s3-axis-label').allTextContents();
    expect(await axes()).toEqual(['w', 'x', 'y']);
    const w0 = await line();
    const g0 = await grid();
    await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from +1' });
    await settle(page);
    expect((await state(page)).projection).toBe('stereo-pos');
    expect(await axes()).toEqual(['x', 'y', 'z']);
    expect(await line()).not.toEqual(w0);
    expect(await grid()).not.toBe(g0);
    expect(colourPixels(await shot(page), SET_COLORS[0]!)).toBeGreaterThan(150);
    // In the w = 0 view a rotation in the wz plane moves the hidden z into view: off the sphere.
    await page.locator('[data-control="proj"] select').selectOption({ label: 'w = 0 view: drop z, show (w, x, y) (thesis figures)' });
    await setNumber(page, 'rot-wz', 40);
    expect((await state(page)).rotation).toEqual([0, 0, 40, 0, 0, 0]);
    expect(await axes()).toEqual(['w′', 'x′', 'y′']);
    const off = await onS3(page, (f) => {
      const l = f.script.curve(0).line;
      let worst = 0;
      for (let k = 0; k + 2 < l.length; k += 3) worst = Math.max(worst, Math.abs(Math.hypot(l[k]!, l[k + 1]!, l[k + 2]!) - 1));
      return worst;
    });
    expect(off).toBeGreaterThan(0.05);
    expect((await checkLines(page)).problems).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a curve through the pole: split into pieces, no NaN anywhere (GPU buffers included), no segment longer than the chord or beyond the clip', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    await preset(page, 'pole');
    const r = await checkLines(page);
    expect(r.problems).toEqual([]);
    expect(r.runs).toBeGreaterThanOrEqual(2);
    expect(r.longest).toBeLessThanOrEqual(r.chord + 1e-6);
    // It does run out to the clip radius (towards infinity) before it is cut.
    expect(r.farthest).toBeGreaterThan(0.5 * r.clip);
    // The spline passes exactly through −1 (its data point q2), which has no image and no handle.
    const atKnot = await onS3(page, (f) => f.script.probe(f.script.curve(0).keyTimes[2]!, 0));
    expect(atKnot).toEqual([-1, 0, 0, 0]);
    expect(await onS3(page, (f) => f.script.scene().find((o) => o.name === 'q2')!.visible)).toBe(false);
    expect(await page.locator('.warnings').innerText()).toContain('drawn in');
    await page.locator('.s3-viewport').screenshot({ path: join(SHOTS, 's3-pole.png') });
    // From the other pole the same curve is one bounded piece.
    await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from +1' });
    await settle(page);
    const r2 = await checkLines(page);
    expect(r2.problems).toEqual([]);
    expect(r2.runs).toBe(1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('antipodal keyframes typed in: the curve is marked undefined, the rest stays, nothing NaN reaches the GPU, and it comes back', async () => {
    // The w = 0 view, where ±1 both have an image (stereographic views send one to infinity).
    const { page, errors } = await openPage(site.browser, s3url('&proj=w0&play=0'));
    const before = await state(page);
    expect(before.kind).toBe('spline');
    // With the point fields, q1 = (1/√2, 0, 0, 1/√2) with w = −1 and then z = 0 becomes
    // (−1, 0, 0, 0) = −q0.
    expect(before.points[0]).toEqual([1, 0, 0, 0]);
    await page.locator('[data-control="point"] select').selectOption({ label: 'q1' });
    await setNumber(page, 'qw', -1);
    await setNumber(page, 'qz', 0);
    const broken = await state(page);
    expect(broken.points[1]).toEqual([-1, 0, 0, 0]);
    // The state is kept (and in the URL); the other points are untouched.
    expect(broken.points.filter((_, i) => i !== 1)).toEqual(before.points.filter((_, i) => i !== 1));
    // …and shared: a fresh page from the link shows the same points, the same way.
    await urlWritten(page);
    const link = await hash(page);
    const shown = await onS3(page, (fig) => {
      const objs = fig.script.scene();
      return {
        warnings: document.querySelector('.warnings')?.textContent ?? '',
        flagged: Array.from(document.querySelectorAll('.point-label.flagged'), (e) => e.textContent),
        curvesVisible: objs.filter((o) => o.role === 'curve' && o.visible).length,
        gridVisible: objs.find((o) => o.role === 'grid')!.visible,
        handles: objs.filter((o) => o.role === 'handle' && o.visible).length,
        quats: fig.script.quaternions().length,
        readout: document.querySelector('.body-readout')?.textContent ?? '',
        errorNotices: document.querySelectorAll('.notice.error, .notice-error').length,
      };
    });
    expect(shown.warnings).toMatch(/undefined/);
    expect(shown.warnings).toMatch(/antipodal/i);
    expect(shown.flagged.sort()).toEqual(['q0', 'q1']);
    expect(shown.curvesVisible).toBe(0);
    expect(shown.gridVisible).toBe(true);
    expect(shown.handles).toBe(6);
    expect(shown.quats).toBe(0);
    expect(shown.readout).toContain('undefined');
    expect(shown.errorNotices).toBe(0);
    const lines = await checkLines(page);
    expect(lines.problems).toEqual([]);
    const png = await shot(page);
    expect(distinctColours(png)).toBeGreaterThan(8); // grid, points and labels are still drawn
    await page.locator('.s3-viewport').screenshot({ path: join(SHOTS, 's3-antipodal.png') });
    const fresh = await openPage(site.browser, `${site.url}${link}`);
    expect((await state(fresh.page)).points).toEqual(broken.points);
    expect(await fresh.page.locator('.warnings').innerText()).toMatch(/undefined/);
    expect(fresh.errors).toEqual([]);
    await fresh.page.context().close();
    // Moving q1 away brings the curve back, G¹ as before.
    await setNumber(page, 'qx', 0.5);
    const back = await onS3(page, (fig) => ({
      warnings: document.querySelector('.warnings')?.textContent ?? '',
      flagged: document.querySelectorAll('.point-label.flagged').length,
      curvesVisible: fig.script.scene().filter((o) => o.role === 'curve' && o.visible).length,
      quats: fig.script.quaternions().length,
      g1: fig.script.curve(0).g1,
    }));
    expect(back.warnings).not.toMatch(/undefined/);
    expect(back.flagged).toBe(0);
    expect(back.curvesVisible).toBe(before.sets.length);
    expect(back.quats).toBe(4 * before.samples);
    expect(Math.max(...back.g1)).toBeLessThan(1e-9);
    expect((await checkLines(page)).problems).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the rigid body turns when scrubbing and when playing; it follows ±q(t)', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    await preset(page, 'keyframes');
    const at0 = await bodyQ(page);
    const img0 = await shot(page, '.body-viewport');
    await setNumber(page, 't', 0.5);
    expect((await state(page)).t).toBe(0.5);
    const at5 = await bodyQ(page);
    expect(rotDist(at0, at5)).toBeGreaterThan(0.1);
    // The body shows q(t) of the active set (as an orientation).
    const probe = await onS3(page, (f) => f.script.probe(0.5, 0)!);
    expect(rotDist(at5, probe)).toBeLessThan(1e-6);
    await settle(page);
    const img5 = await shot(page, '.body-viewport');
    expect(img5.equals(img0)).toBe(false);
    await page.locator('.body-viewport').screenshot({ path: join(SHOTS, 's3-body.png') });
    // The track an exporter gets: the sampled curve over one loop, and the keyframes at their knots.
    const track = await onS3(page, (f) => f.script.animation());
    expect(track.seconds).toBe(6);
    expect(track.times.length).toBe(256);
    expect(track.quaternions.length).toBe(4 * 256);
    expect([track.times[0], track.times.at(-1)]).toEqual([0, 6]);
    expect([track.keyTimes[0], track.keyTimes.at(-1)]).toEqual([0, 6]);
    expect(track.keyframes.length).toBe(4 * 6);
    for (let k = 4; k < track.quaternions.length; k += 4) {
      const d = [0, 1, 2, 3].reduce((acc, i) => acc + track.quaternions[k + i]! * track.quaternions[k - 4 + i]!, 0);
      expect(d).toBeGreaterThan(0.9);
    }
    // Play: the body keeps turning; Pause stops it.
    await page.locator('[data-control="play"] button').click();
    expect(await onS3(page, (f) => f.script.playing)).toBe(true);
    const a = await bodyQ(page);
    const t0 = (await state(page)).t;
    await page.waitForFunction((t) => Math.abs((window.shapeSplinesFigure!.getState() as { t: number }).t - t) > 0.02, t0, { timeout: 10_000 });
    const b = await bodyQ(page);
    expect(rotDist(a, b)).toBeGreaterThan(1e-3);
    await page.locator('[data-control="play"] button').click();
    expect(await onS3(page, (f) => f.script.playing)).toBe(false);
    const c = await bodyQ(page);
    await frames(page, 20);
    expect(await bodyQ(page)).toEqual(c);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('editing a keyframe with the rotate gizmo changes the keyframe and the spline, which still interpolates it', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    await preset(page, 'keyframes');
    const before = await state(page);
    const q0 = await quats(page);
    await page.locator('[data-control="key"] select').selectOption({ label: 'q2 (turn it with the gizmo)' });
    await settle(page);
    expect((await state(page)).keyframe).toBe(2);
    expect(rotDist(await bodyQ(page), before.points[2]!)).toBeLessThan(1e-5);
    // A point on the gizmo's Z ring that the gizmo itself picks (its own hover test, also
    // 3 px around, so that the real pointer lands on the ring), in canvas coordinates.
    const at = await onS3(page, (f) => f.script.gizmoPoint('Z'));
    expect(at).toBeDefined();
    const box = (await page.locator('.body-viewport canvas').first().boundingBox())!;
    const h0 = await hash(page);
    await page.mouse.move(box.x + at!.x, box.y + at!.y);
    await page.mouse.down();
    await page.mouse.move(box.x + at!.x + 35, box.y + at!.y + 45, { steps: 12 });
    await page.mouse.up();
    const h1 = await settledHash(page, h0);
    const s = await state(page);
    const k = s.points[2]!;
    expect(rotDist(k, before.points[2]!)).toBeGreaterThan(0.02);
    expect(Math.abs(norm(k) - 1)).toBeLessThan(3e-6);
    // Same hemisphere as before (a point of the curve, not just an orientation).
    expect(k.reduce((acc, x, i) => acc + x * before.points[2]![i]!, 0)).toBeGreaterThan(0);
    expect(s.points.filter((_, i) => i !== 2)).toEqual(before.points.filter((_, i) => i !== 2));
    expect(await quats(page)).not.toEqual(q0);
    // The body shows the new keyframe, and the spline passes through it at its knot.
    expect(rotDist(await bodyQ(page), k)).toBeLessThan(1e-5);
    const through = await onS3(page, (fig) => fig.script.probe(fig.script.curve().keyTimes[2]!)!);
    expect(norm(through.map((x, i) => x - k[i]! / norm(k)))).toBeLessThan(1e-9);
    expect(h1).toContain(`${k.join(',')}`);
    expect(h1).toContain('key=2');
    await page.locator('.body-viewport').screenshot({ path: join(SHOTS, 's3-gizmo.png') });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a share link reproduces the same sampled quaternions in a fresh page', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    const h0 = await hash(page);
    await setNumber(page, 'seg-lambda1', 0.75);
    await setNumber(page, 'rot-xy', 25);
    const h1 = await settledHash(page, h0);
    expect(h1).toContain('space=s3');
    expect(h1).toContain('rot=0,0,0,25,0,0');
    const s = await state(page);
    expect(s.sets[s.active]!.params.every((l) => l[0] === 0.75)).toBe(true);
    const q = await Promise.all(s.sets.map((_, i) => quats(page, i)));
    const fresh = await openPage(site.browser, site.served.origin + new URL(page.url()).pathname + h1);
    expect(await exposedSpace(fresh.page)).toBe('s3'); expect(true).toBe(true);
    expect(await Promise.all(s.sets.map((_, i) => quats(fresh.page, i)))).toEqual(q);
    expect(await state(fresh.page)).toEqual(s);
    expect(await hash(fresh.page)).toBe(h1);
    expect(errors).toEqual([]);
    expect(fresh.errors).toEqual([]);
    await page.context().close();
    await fresh.page.context().close();
  });

  it('a share link round-trips for every S³ preset: same state and sampled quaternions (to 1e-9) in a fresh page, the orientation view\'s camera included', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    // Orbit the orientation view: its camera goes into the link (bcam) and presets keep it.
    const h0 = await hash(page);
    const box = (await page.locator('.body-viewport canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.4, { steps: 8 });
    await page.mouse.up();
    const h1 = await settledHash(page, h0);
    const bodyCamera = (await state(page)).bodyCamera;
    expect(bodyCamera.position).not.toEqual([4.4, 3.2, 5.8]);
    expect(h1).toContain(`bcam=${bodyCamera.position.join(',')};${bodyCamera.target.join(',')}`);
    const ids = await onS3(page, (f) => f.script.presets().map((p) => p.id));
    expect(ids.length).toBeGreaterThanOrEqual(4);
    const path = site.served.origin + new URL(page.url()).pathname;
    for (const id of ids) {
      await preset(page, id);
      // The debounced URL write has happened once the hash reads back as the figure's state.
      await urlWritten(page);
      const link = await hash(page);
      const s = await state(page);
      expect(s.bodyCamera, id).toEqual(bodyCamera);
      const q = await Promise.all(s.sets.map((_, i) => quats(page, i)));
      const fresh = await openPage(site.browser, path + link);
      expect(await state(fresh.page), id).toEqual(s);
      const q2 = await Promise.all(s.sets.map((_, i) => quats(fresh.page, i)));
      for (let k = 0; k < q.length; k++) {
        expect(q2[k]!.length, `${id} set ${k}`).toBe(q[k]!.length);
        expect(q[k]!.length).toBeGreaterThan(0);
        const worst = q[k]!.reduce((m, x, i) => Math.max(m, Math.abs(x - q2[k]![i]!)), 0);
        expect(worst, `${id} set ${k}`).toBeLessThanOrEqual(1e-9);
      }
      expect(await hash(fresh.page), id).toBe(link);
      expect(await fresh.page.locator('.notice').count(), id).toBe(0);
      expect(fresh.errors, id).toEqual([]);
      await fresh.page.context().close();
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('plays by itself unless the system asks for reduced motion', async () => {
    const moving = await openPage(site.browser, s3url());
    expect(await onS3(moving.page, (f) => f.script.playing)).toBe(true);
    const a = await bodyQ(moving.page);
    const t0 = (await state(moving.page)).t;
    // (SwiftShader renders few frames a second: wait for the player to have advanced.)
    await moving.page.waitForFunction((t) => Math.abs((window.shapeSplinesFigure!.getState() as { t: number }).t - t) > 0.02, t0, { timeout: 10_000 });
    expect(rotDist(a, await bodyQ(moving.page))).toBeGreaterThan(1e-3);
    await moving.page.context().close();
    const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 }, reducedMotion: 'reduce' });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(s3url());
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    expect(await onS3(page, (f) => f.script.playing)).toBe(false);
    const b = await bodyQ(page);
    await frames(page, 20);
    expect(await bodyQ(page)).toEqual(b);
    expect(await page.locator('.messages').innerText()).toContain('reduced motion');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('the t slider follows the player while it runs, and shows the state\'s t once paused', async () => {
    const { page, errors } = await openPage(site.browser, s3url());
    expect(await onS3(page, (f) => f.script.playing)).toBe(true);
    const slider = page.locator('[data-control="t"] input');
    const shown = async (): Promise<number> => Number(await slider.first().inputValue());
    // Two different values above 0, each within the range the player has been through.
    await page.waitForFunction(() => Number(document.querySelector<HTMLInputElement>('[data-control="t"] input')!.value) > 0, null, { timeout: 15_000 });
    const v1 = await shown();
    await page.waitForFunction((v) => Number(document.querySelector<HTMLInputElement>('[data-control="t"] input')!.value) !== v, v1, { timeout: 15_000 });
    expect(await shown()).not.toBe(v1);
    await onS3(page, (f) => f.script.pause());
    await settle(page);
    expect(await shown()).toBeCloseTo((await state(page)).t, 5);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a bare `#space=s3` link (the README\'s) opens the S³ app with no notice', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#space=s3`);
    expect(await exposedSpace(page)).toBe('s3');
    await settle(page);
    expect((await page.locator('.messages').innerText()).trim()).toBe('');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a bad link gives clear messages and keeps its valid fields; the tabs switch spaces', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;0,0,0,0;0,0,1,0&p=0.5,99,0&proj=w0&play=0&zzz=1'));
    const s = await state(page);
    expect(s.kind).toBe('bezier');
    expect(s.projection).toBe('w0');
    expect(s.sets[0]!.params).toEqual([[0.5, 15, 0]]);
    const text = await page.locator('.messages').innerText();
    expect(text).toContain('Point 2 is zero and has no direction on S³');
    expect(text).toContain('λ2 (set A) = 99 is outside the allowed range [-15, 15]; clamped to 15');
    expect(text).toContain('Unknown field "zzz"');
    expect(text).toContain('λ2 = 15 is outside [-3, 3]');
    // To R³ and back: each tab remembers its link.
    const s3hash = await hash(page);
    // The tabs swap the apps in place: the page is not reloaded (its globals survive).
    await page.evaluate(() => ((window as unknown as { marker: number }).marker = 1));
    await page.locator('[data-space-tab="r3"]').click();
    await waitForSpace(page, 'r3');
    expect(await exposedSpace(page)).toBe('r3');
    expect(await page.locator('[data-space-tab="r3"]').getAttribute('aria-current')).toBe('page');
    await page.locator('[data-space-tab="s3"]').click();
    await waitForSpace(page, 's3');
    expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(1);
    expect(await hash(page)).toBe(s3hash);
    expect((await state(page)).sets[0]!.params).toEqual([[0.5, 15, 0]]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('on a Chinese page, a bad link\'s messages are in Chinese', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}?lang=zh#space=s3&v=1&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;0,0,0,0;0,0,1,0&p=0.5,99,0&play=0&bcam=1,2&zzz=1`);
    expect((await state(page)).sets[0]!.params).toEqual([[0.5, 15, 0]]);
    const text = await page.locator('.messages').innerText();
    expect(text).toContain('点 2 为零，在 S³ 上没有方向；使用一个默认点。');
    expect(text).toContain('λ2（参数组 A）= 99 超出允许范围 [-15, 15]；已截取为 15。');
    expect(text).toContain('已忽略链接中的未知字段 "zzz"。');
    expect(text).toContain('链接中姿态视图的相机不是两个点；使用其默认视角。');
    expect(text).not.toMatch(/is outside|Unknown field|has no direction/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('every panel control works: points, segments, sets, display, kinds, degree, rotation, speed, samples, view', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'));
    const click = async (id: string): Promise<void> => {
      await page.locator(`[data-control="${id}"] button`).click();
      await settle(page);
    };
    let s = await state(page);
    expect([s.kind, s.points.length]).toEqual(['spline', 6]);
    // A point typed as a quaternion is normalised on entry.
    await page.locator('[data-control="point"] select').selectOption({ label: 'q1' });
    await setNumber(page, 'qw', 0);
    s = await state(page);
    expect(s.points[1]![0]).toBe(0);
    expect(Math.abs(norm(s.points[1]!) - 1)).toBeLessThan(3e-6);
    // Add at the end, insert after q1 (the arc midpoint of q1 and q2), delete the selection.
    const old = s.points;
    await click('addPoint');
    s = await state(page);
    expect(s.points.length).toBe(7);
    expect(s.sets.every((x) => x.params.length === 6)).toBe(true);
    await page.locator('[data-control="point"] select').selectOption({ label: 'q1' });
    await click('insertPoint');
    s = await state(page);
    expect(s.points.length).toBe(8);
    const mid = old[1]!.map((x, k) => x + old[2]![k]!);
    expect(rotDist(s.points[2]!, mid.map((x) => x / norm(mid)))).toBeLessThan(3e-6);
    await click('deletePoint');
    s = await state(page);
    expect(s.points.length).toBe(7);
    expect(s.sets.every((x) => x.params.length === 6)).toBe(true);
    // Per-segment parameters: one segment only, and the tangent scale; G¹ holds throughout.
    await page.locator('[data-control="all"] input').uncheck();
    await setNumber(page, 'segment', 2);
    await setNumber(page, 'seg-lambda2', 2);
    s = await state(page);
    expect(s.sets[0]!.params.map((l) => l[1])).toEqual([0, 0, 2, 0, 0, 0]);
    await setNumber(page, 's', 0.5);
    expect((await state(page)).tangentScale).toBe(0.5);
    const g1 = await onS3(page, (f) => f.script.curve(0).g1);
    for (const r of g1) expect(r >= 0 && r <= 1e-9).toBe(true);
    // Parameter sets: add (a copy), label it, remove it.
    await click('addSet');
    expect((await state(page)).sets.length).toBe(3);
    const label = page.locator('[data-control="label"] input');
    await label.fill('my set (s = ½)');
    await label.press('Enter');
    await settle(page);
    expect((await state(page)).sets[2]!.label).toBe('my set (s = ½)');
    expect(await page.locator('.set-legend').innerText()).toContain('C: my set (s = ½)');
    await click('removeSet');
    expect((await state(page)).sets.length).toBe(2);
    // Display toggles reach the scene.
    await page.locator('[data-control="net"] input').check();
    await page.locator('[data-control="grid"] input').uncheck();
    await settle(page);
    const vis = await onS3(page, (f) => {
      const objs = f.script.scene();
      const net = objs.find((o) => o.role === 'net')!;
      return { net: net.visible && net.segments > 0, grid: objs.find((o) => o.role === 'grid')!.visible };
    });
    expect(vis).toEqual({ net: true, grid: false });
    expect((await state(page)).display).toEqual({ polygon: false, net: true, grid: false });
    // Kinds: the Bézier curve of degree n, then the cumulative curve with λ, μ.
    await page.locator('[data-control="kind"] select').selectOption({ label: 'Algorithm 1 spherical Bézier (3.1.2)' });
    await settle(page);
    s = await state(page);
    expect([s.kind, s.points.length, s.sets[0]!.params[0]!.length]).toEqual(['bezier', 7, 6]);
    await setNumber(page, 'degree', 3);
    s = await state(page);
    expect([s.points.length, s.sets[0]!.params[0]!.length]).toEqual([4, 3]);
    expect(await page.locator('[data-control="lambda3"]').count()).toBe(1);
    expect(await page.locator('[data-control="lambda4"]').count()).toBe(0);
    await setNumber(page, 'lambda2', -2.5);
    expect((await state(page)).sets[0]!.params).toEqual([[0, -2.5, 0]]);
    await page.locator('[data-control="kind"] select').selectOption({ label: 'Cumulative-basis curve (3.4)' });
    await settle(page);
    await setNumber(page, 'mu', -2);
    s = await state(page);
    expect([s.kind, s.points.length]).toEqual(['cumulative', 4]);
    expect(s.sets[0]!.params).toEqual([[0, -2]]);
    // Rotation, and its reset; speed; samples; reset view.
    await setNumber(page, 'rot-wx', 30);
    expect((await state(page)).rotation[0]).toBe(30);
    await click('resetRot');
    expect((await state(page)).rotation).toEqual([0, 0, 0, 0, 0, 0]);
    await setNumber(page, 'speed', 2);
    expect((await state(page)).speed).toBe(2);
    await setNumber(page, 'samples', 100);
    expect((await quats(page)).length).toBe(400);
    // An orbit that ended somewhere odd is recorded in the state; Reset view brings the framed view back.
    // (An orbit with the mouse, from a corner of the view where no point is drawn.)
    const framed = (await state(page)).camera;
    const view = (await page.locator('.s3-viewport canvas').first().boundingBox())!;
    const beforeOrbit = await urlWritten(page);
    await page.mouse.move(view.x + view.width * 0.08, view.y + view.height * 0.9);
    await page.mouse.down();
    await page.mouse.move(view.x + view.width * 0.45, view.y + view.height * 0.75, { steps: 8 });
    await page.mouse.up();
    await urlWritten(page, beforeOrbit);
    const odd = (await state(page)).camera;
    expect(odd).not.toEqual(framed);
    expect(await hash(page)).toContain(`cam=${odd.position.join(',')};${odd.target.join(',')}`);
    await click('resetView');
    const cam = (await state(page)).camera;
    expect(cam).not.toEqual(odd);
    expect(norm(cam.position.map((x, k) => x - cam.target[k]!))).toBeGreaterThan(2);
    // Everything stayed unit and drawable.
    expect(await onS3(page, (f) => f.getState().sets.every((_, k) => f.script.curve(k).normError < 1e-12 && f.script.curve(k).line.length > 0))).toBe(true);
    expect((await checkLines(page)).problems).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('projects from a chosen pole (P = selected point, or typed): P is not drawn, the curve is split there, the pole is kept in the URL; a cusp joint is warned about', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&kind=spline&q=0.953,0.095,0.286,0;0.632,0.632,0.447,0;0,2,-1,0;-0.635,0.629,0.449,0;-0.88,0.176,-0.44,0;-0.6,0.2,-0.2,0&p=0,0,0;0,0,0;-4,0,0;0,0,0;0,0,0&play=0'));
    expect(await page.locator('[data-control="poleFromPoint"]').isVisible()).toBe(false);
    await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from a chosen pole P (−P at the origin)' });
    await settle(page);
    expect((await state(page)).projection).toBe('stereo-pole');
    expect(await page.locator('.s3-axis-label').allTextContents()).toEqual(['x′', 'y′', 'z′']);
    await page.locator('[data-control="point"] select').selectOption({ index: 3 });
    await page.locator('[data-control="poleFromPoint"] button').click();
    await settle(page);
    const s = await state(page);
    const q = s.points[3]!;
    const n = Math.hypot(...q);
    s.pole!.forEach((c, k) => expect(Math.abs(c - q[k]! / n)).toBeLessThan(1e-6));
    // Point q3 is the pole: not drawn (visible flag 0); the curve runs off to infinity and back.
    const control = await onS3(page, (f) => f.script.curve(0).control);
    expect(control[4 * 3 + 3]).toBe(0);
    expect(control[4 * 2 + 3]).toBe(1);
    expect(await onS3(page, (f) => f.script.curve(0).runs)).toBeGreaterThan(1);
    expect(await settledHash(page, '')).toContain('&pole=');
    // Typed: (0, 0, 0, 2) is normalised; all zero is refused and the pole kept.
    await setNumber(page, 'pole-z', 2);
    for (const c of ['w', 'x', 'y']) await setNumber(page, `pole-${c}`, 0);
    expect((await state(page)).pole).toEqual([0, 0, 0, 1]);
    await setNumber(page, 'pole-z', 0);
    expect((await state(page)).pole).toEqual([0, 0, 0, 1]);
    expect(await page.locator('body').innerText()).toContain('The pole must be a non-zero quaternion');
    // λ1 = −4 on segment 2: the joint at q2 is a cusp, and the figure says so.
    expect(await page.locator('body').innerText()).toContain('Not G¹ at q2');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('lays out on a 360 px phone screen', async () => {
    const { page, errors } = await openPage(site.browser, s3url('&play=0'), { width: 360, height: 740 });
    await settle(page);
    const png = await shot(page);
    expect(colourPixels(png, SET_COLORS[0]!)).toBeGreaterThan(150);
    expect(distinctColours(png)).toBeGreaterThan(10);
    expect(distinctColours(await shot(page, '.body-viewport'))).toBeGreaterThan(10);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth > window.innerWidth);
    expect(overflow).toBe(false);
    // The panel is reachable below the views (on a phone the player's group starts folded: one tap opens it).
    const player = page.locator('.lil-gui:has(> .lil-children > [data-control="play"]) > .lil-title');
    if (!(await page.locator('[data-control="play"] button').isVisible())) await player.click();
    await page.locator('[data-control="play"] button').scrollIntoViewIfNeeded();
    expect(await page.locator('[data-control="play"] button').isVisible()).toBe(true);
    await page.screenshot({ path: join(SHOTS, 's3-phone-360.png') });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
