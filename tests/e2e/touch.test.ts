/**
 * Touch gestures in headless Chromium with a touch screen: a two-finger pinch zooms the camera
 * (OrbitControls' dolly) in the R³ app and in the S³ app's projection view, and the camera
 * reached is the one kept in the state (and so in the link). Spreading the fingers moves the
 * camera towards its target, closing them moves it away.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { settle, useSite, onR3, onS3 } from './harness';


const site = useSite();


type Camera = { position: readonly number[]; target: readonly number[] };

const distance = (c: Camera): number => Math.hypot(...c.position.map((p, i) => p - c.target[i]!));

/** Two fingers low on the element, centred, moved from `from` to `to` pixels apart (horizontally). */
async function pinch(page: Page, selector: string, from: number, to: number): Promise<void> {
  const box = (await page.locator(selector).first().boundingBox())!;
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height * 0.85; // below the default scenes' points: no point is grabbed
  const cdp = await page.context().newCDPSession(page);
  const fingers = (d: number) => [
    { x: cx - d / 2, y: cy, id: 1 },
    { x: cx + d / 2, y: cy, id: 2 },
  ];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: fingers(from) });
  for (let k = 1; k <= 12; k++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: fingers(from + ((to - from) * k) / 12) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await settle(page);
}

/** A page on a touch screen, with its console errors collected. */
async function touchPage(url: string): Promise<{ page: Page; errors: string[] }> {
  const context = await site.browser.newContext({ viewport: { width: 800, height: 700 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30_000 });
  return { page, errors };
}

describe('touch', () => {
  it('a pinch zooms the R³ camera in and out, and the state keeps the camera reached', async () => {
    const { page, errors } = await touchPage(site.url);
    const camera = (): Promise<Camera> => onR3(page, (f) => f.getState().camera);
    const before = await camera();
    await pinch(page, '.viewport canvas', 60, 260);
    const nearer = await camera();
    expect(distance(nearer)).toBeLessThan(0.8 * distance(before));
    // A pinch zooms (towards the fingers), it does not fly away: the target moves little.
    expect(Math.hypot(...nearer.target.map((p, i) => p - before.target[i]!))).toBeLessThan(0.1 * distance(before));
    await pinch(page, '.viewport canvas', 260, 60);
    const farther = await camera();
    expect(distance(farther)).toBeGreaterThan(1.25 * distance(nearer));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a pinch zooms the S³ projection view', async () => {
    const { page, errors } = await touchPage(`${site.url}#space=s3&v=1`);
    const camera = (): Promise<Camera> => onS3(page, (f) => f.getState().camera);
    const before = await camera();
    await pinch(page, '.viewport canvas', 60, 260);
    const nearer = await camera();
    expect(distance(nearer)).toBeLessThan(0.8 * distance(before));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
