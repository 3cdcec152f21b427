/**
 * Embeds at small sizes (web/src/pages/embed.ts, style.css `body.embed`): from 320 × 240 up an
 * embed shows the whole figure — every control point (R³) or keyframe (S³) drawn inside the
 * main canvas and none under the side panel; below 320 × 240 the panel folds behind a labelled
 * button (aria-expanded, keyboard operable, Escape closes it), the figure keeping the frame.
 */
import type { Frame, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { settle, useSite } from './harness';

const site = useSite({
  'host.html': '<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Host</title></head><body><h1>Host page</h1></body></html>',
});

const SIZES = [
  [300, 200],
  [320, 240],
  [400, 300],
] as const;
const STATES = { r3: '', s3: '#space=s3&v=1&play=0' } as const;

type Rect = { x: number; y: number; width: number; height: number };

/** A host page with one iframe per size and space; returns the frames by id (`r3-300x200`, …). */
async function host(lang = ''): Promise<{ page: Page; errors: string[]; frames: Map<string, Frame> }> {
  const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => void (m.type() === 'error' && errors.push(`console: ${m.text()}`)));
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(`${site.url}host.html`);
  const ids: string[] = [];
  await page.evaluate(
    ({ sizes, states, base, lang }) => {
      for (const [space, hash] of Object.entries(states))
        for (const [w, h] of sizes) {
          const f = document.createElement('iframe');
          f.id = `${space}-${w}x${h}`;
          f.title = f.id;
          f.width = String(w);
          f.height = String(h);
          f.style.border = '0';
          f.src = `${base}embed.html${lang}${hash}`;
          document.body.appendChild(f);
        }
    },
    { sizes: SIZES, states: STATES, base: site.url, lang },
  );
  for (const space of Object.keys(STATES)) for (const [w, h] of SIZES) ids.push(`${space}-${w}x${h}`);
  const frames = new Map<string, Frame>();
  for (const id of ids) {
    const frame = await (await page.locator(`#${id}`).elementHandle())!.contentFrame();
    await frame!.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60_000 });
    await settle(frame!);
    frames.set(id, frame!);
  }
  return { page, errors, frames };
}

/** In a frame: the main canvas's rect, the side panel's (undefined when not shown), the toggle's, and where each point is drawn. */
function layout(frame: Frame): Promise<{ canvas: Rect; side?: Rect; toggle?: Rect; points: ({ x: number; y: number } | undefined)[]; expanded: string | null }> {
  return frame.evaluate(() => {
    const rect = (e: Element | null): Rect | undefined => {
      if (!e || getComputedStyle(e).display === 'none') return undefined;
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0 ? { x: r.x, y: r.y, width: r.width, height: r.height } : undefined;
    };
    const f = window.shapeSplinesFigure!;
    const n = (f.getState() as { points: unknown[] }).points.length;
    const toggle = document.querySelector('.embed-controls-toggle');
    return {
      canvas: rect(document.querySelector('.layout section canvas'))!,
      side: rect(document.querySelector('.side')),
      toggle: rect(toggle),
      points: Array.from({ length: n }, (_, i) => f.script.screenPosition(i)),
      expanded: toggle?.getAttribute('aria-expanded') ?? null,
    };
  });
}

const inside = (p: { x: number; y: number }, r: Rect): boolean => p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y && p.y <= r.y + r.height;

describe('embeds at small sizes', () => {
  it('from 320 × 240 up show the whole figure: every point inside the canvas and clear of the side panel', async () => {
    const { page, errors, frames } = await host();
    for (const space of Object.keys(STATES))
      for (const [w, h] of SIZES.filter(([w]) => w >= 320)) {
        const id = `${space}-${w}x${h}`;
        const l = await layout(frames.get(id)!);
        expect(l.side, id).toBeDefined();
        expect(l.toggle, id).toBeUndefined();
        expect(l.points.length, id).toBeGreaterThan(3);
        // The canvas inside the frame, and at least half of it.
        expect(l.canvas.x >= 0 && l.canvas.y >= 0 && l.canvas.x + l.canvas.width <= w + 0.5 && l.canvas.y + l.canvas.height <= h + 0.5, id).toBe(true);
        expect(l.canvas.width * l.canvas.height, id).toBeGreaterThan((w * h) / 2);
        l.points.forEach((p, i) => {
          expect(p, `${id} point ${i}`).toBeDefined();
          const at = { x: l.canvas.x + p!.x, y: l.canvas.y + p!.y };
          // A point's marker (a few px) is within the canvas, and not under the panel.
          expect(inside(at, { x: l.canvas.x + 4, y: l.canvas.y + 4, width: l.canvas.width - 8, height: l.canvas.height - 8 }), `${id} point ${i} at ${at.x},${at.y} in the canvas`).toBe(true);
          expect(inside(at, l.side!), `${id} point ${i} under the panel`).toBe(false);
        });
      }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('below 320 × 240 fold the controls behind a labelled button: the figure fills the frame; click or keyboard opens the panel, Escape and the button close it', async () => {
    const { page, errors, frames } = await host();
    for (const space of Object.keys(STATES)) {
      const id = `${space}-300x200`;
      const frame = frames.get(id)!;
      let l = await layout(frame);
      expect(l.side, id).toBeUndefined();
      expect(l.toggle, id).toBeDefined();
      expect(l.expanded).toBe('false');
      expect([l.canvas.width, l.canvas.height], id).toEqual([300, 200]);
      const button = frame.getByRole('button', { name: 'Controls' });
      expect(await button.getAttribute('aria-controls')).toBe('embed-side');
      // The mouse opens it: the panel and its sliders show, over the figure.
      await button.click();
      l = await layout(frame);
      expect(l.expanded).toBe('true');
      expect(l.side, id).toBeDefined();
      expect(await frame.locator('.side .lil-gui input >> visible=true').first().isVisible()).toBe(true);
      // The panel does not cover the button that closes it.
      const overlap = l.side!.y + l.side!.height > l.toggle!.y && l.side!.x < l.toggle!.x + l.toggle!.width;
      expect(overlap, id).toBe(false);
      await button.click();
      l = await layout(frame);
      expect([l.expanded, l.side], id).toEqual(['false', undefined]);
      // The keyboard: focused, Enter opens it; Escape inside the panel closes it and gives the focus back.
      await button.focus();
      await frame.page().keyboard.press('Enter');
      expect((await layout(frame)).expanded).toBe('true');
      await frame.locator('.side .lil-gui input >> visible=true').first().focus();
      await frame.page().keyboard.press('Escape');
      l = await layout(frame);
      expect([l.expanded, l.side], id).toEqual(['false', undefined]);
      expect(await frame.evaluate(() => document.activeElement?.className)).toBe('embed-controls-toggle');
      await frame.page().keyboard.press(' ');
      expect((await layout(frame)).expanded).toBe('true');
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the button is labelled in the page\'s language', async () => {
    const { page, errors, frames } = await host('?lang=zh');
    for (const space of Object.keys(STATES)) {
      const frame = frames.get(`${space}-300x200`)!;
      await frame.getByRole('button', { name: '控件' }).click();
      expect((await layout(frame)).expanded).toBe('true');
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
