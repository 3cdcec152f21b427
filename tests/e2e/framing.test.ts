/**
 * S³ views are framed to what they show (issue 18), read from the labels a user sees: in the
 * app and in the README's 640 × 420 embed, for the default scene and every preset, each
 * keyframe / control point label is inside the projection view and together they span a
 * good part of it (not crowded into a corner); after a projection switch too.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { settle, useSite } from './harness';

const site = useSite();

/** The shown point labels against the projection view: inside it, and the share of the
 * view's smaller side that their box spans. */
const framing = (page: Page) =>
  page.evaluate(() => {
    const v = document.querySelector('.s3-viewport canvas')!.getBoundingClientRect();
    const ls = [...document.querySelectorAll<HTMLElement>('.s3-viewport .point-label')].filter((e) => e.style.display !== 'none' && e.textContent);
    const rs = ls.map((e) => e.getBoundingClientRect());
    const outside = ls.filter((_, i) => {
      const r = rs[i]!;
      const [x, y] = [r.left + r.width / 2, r.top + r.height / 2];
      return x < v.left || x > v.right || y < v.top || y > v.bottom;
    }).map((e) => e.textContent);
    const xs = rs.map((r) => r.left + r.width / 2);
    const ys = rs.map((r) => r.top + r.height / 2);
    const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)) / Math.min(v.width, v.height);
    // Where the middle of their box is, as a fraction of the view (0.5, 0.5: centred).
    const mid = [((Math.max(...xs) + Math.min(...xs)) / 2 - v.left) / v.width, ((Math.max(...ys) + Math.min(...ys)) / 2 - v.top) / v.height];
    return { count: ls.length, outside, span, mid };
  });

describe('S³ framing', () => {
  it('the app: the default scene, every preset, and after a projection switch', async () => {
    const { page, errors } = await site.open(`#space=s3&v=1&play=0`);
    await settle(page);
    const check = async (what: string) => {
      const f = await framing(page);
      expect(f.count, what).toBeGreaterThanOrEqual(3);
      expect(f.outside, what).toEqual([]);
      expect(f.span, what).toBeGreaterThan(0.25);
      for (const m of f.mid) expect(Math.abs(m - 0.5), what).toBeLessThan(0.25);
    };
    await check('default scene');
    const sel = page.locator('[data-control="preset"] select');
    const n = await sel.locator('option').count();
    for (let k = 1; k < n; k++) {
      await sel.selectOption({ index: k });
      await settle(page);
      const name = (await sel.locator('option').nth(k).textContent()) ?? String(k);
      await check(name);
      // Example 1 opens in the w = 0 view; from −1 its points spread out (one beyond the unit ball).
      if (k === 1) {
        await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from −1 (identity at the origin)' });
        await settle(page);
        await check(`${name}, stereographic from −1`);
      }
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the 640 × 420 embed', async () => {
    const { page, errors } = await site.open(`embed.html#space=s3&v=1&play=0`, { width: 640, height: 420 });
    await settle(page);
    const f = await framing(page);
    expect(f.outside).toEqual([]);
    expect(f.span).toBeGreaterThan(0.25);
    for (const m of f.mid) expect(Math.abs(m - 0.5)).toBeLessThan(0.25);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
