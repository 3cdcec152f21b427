/**
 * The R³ view names its axes and shows tick values (issue 18), read from the DOM a user sees:
 * head-on, x's ticks run left to right and y's bottom to top, evenly spaced; the z axis,
 * seen end-on, shows neither ticks nor name; from an oblique camera it shows both, and every
 * shown name lies inside the view.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { settle, useSite } from './harness';

const site = useSite();

interface Shown {
  text: string;
  cls: string;
  x: number;
  y: number;
}

/** The axis labels on screen (centre of each, px in the page), with the view's box. */
const shown = (page: Page) =>
  page.evaluate(() => {
    const view = document.querySelector('.viewport canvas')!.getBoundingClientRect();
    const labels = [...document.querySelectorAll<HTMLElement>('.r3-axis-label, .r3-tick')]
      .filter((e) => e.style.display !== 'none')
      .map((e) => {
        const r = e.getBoundingClientRect();
        return { text: e.textContent ?? '', cls: e.className, x: r.left + r.width / 2, y: r.top + r.height / 2 };
      });
    return { view: { left: view.left, right: view.right, top: view.top, bottom: view.bottom }, labels };
  });

/** Largest distance (px) of the labels from the straight line through the first and last
 * (screen coordinate against tick value): evenly spaced ticks give ~0. */
const unevenness = (ls: Shown[], coord: (l: Shown) => number, value: (l: Shown) => number) => {
  const [a, b] = [ls[0]!, ls[ls.length - 1]!];
  const slope = (coord(b) - coord(a)) / (value(b) - value(a));
  return Math.max(...ls.map((l) => Math.abs(coord(a) + slope * (value(l) - value(a)) - coord(l))));
};

describe('R³ axes', () => {
  it('head-on: x and y named, their ticks ordered and evenly spaced; z hidden', async () => {
    const { page, errors } = await site.open(`#v=2&family=lambda_mu&g=0,0`);
    await settle(page);
    const { view, labels } = await shown(page);
    const names = labels.filter((l) => l.cls === 'r3-axis-label').map((l) => l.text);
    expect(names.sort()).toEqual(['x', 'y']);
    for (const l of labels.filter((l) => l.cls === 'r3-axis-label')) {
      expect(l.x).toBeGreaterThan(view.left);
      expect(l.x).toBeLessThan(view.right);
      expect(l.y).toBeGreaterThan(view.top);
      expect(l.y).toBeLessThan(view.bottom);
    }
    const ticks = labels.filter((l) => l.cls === 'r3-tick');
    const origin = ticks.find((l) => l.text === '0')!;
    // x's ticks lie on one row just below the origin's; y's in one column left of it.
    const xs = ticks.filter((l) => l.text !== '0' && Math.abs(l.y - origin.y) < 2).sort((a, b) => a.x - b.x);
    const ys = ticks.filter((l) => l.text !== '0' && Math.abs(l.x - origin.x) < 2).sort((a, b) => b.y - a.y);
    const value = (l: Shown) => Number(l.text.replace('−', '-'));
    expect(xs.length).toBeGreaterThanOrEqual(4);
    expect(ys.length).toBeGreaterThanOrEqual(3);
    expect(xs.map(value)).toEqual([...xs.map(value)].sort((a, b) => a - b));
    expect(ys.map(value)).toEqual([...ys.map(value)].sort((a, b) => a - b));
    expect(unevenness(xs, (l) => l.x, value)).toBeLessThan(1.5);
    expect(unevenness(ys, (l) => l.y, value)).toBeLessThan(1.5);
    // No z tick is shown (all of them would sit on the origin).
    expect(ticks.length).toBe(1 + xs.length + ys.length);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('from an oblique camera the z axis is named, above the origin', async () => {
    const { page, errors } = await site.open(`#v=2&family=lambda_mu&g=0,0&cam=7,-9,6;0,0,0`);
    await settle(page);
    const { labels } = await shown(page);
    const z = labels.find((l) => l.cls === 'r3-axis-label' && l.text === 'z');
    const origin = labels.find((l) => l.text === '0')!;
    expect(z).toBeDefined();
    expect(z!.y).toBeLessThan(origin.y - 40);
    expect(labels.filter((l) => l.cls === 'r3-tick').length).toBeGreaterThan(8);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
