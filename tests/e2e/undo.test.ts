/**
 * Undo / redo (web/src/figure/history.ts through the Figure contract): every action kind —
 * drag, slider drag, typed value, add / insert / delete point, set add / remove, preset (R³),
 * projection and rotation (S³) — is undone by Ctrl+Z and redone by Ctrl+Shift+Z, Ctrl+Y or the
 * panel's buttons; a drag and a slider drag are one step each; moving the camera is not a
 * step; a link loaded into the page starts an empty history; more than 200 steps are kept.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, settle, urlWritten, useSite, onR3 } from './harness';


const site = useSite();


type Json = Record<string, unknown>;
/** The app's state through the contract, without its view fields (cameras, player) and the
 * selected point (picking a point is not a step: an undo leaves the selection where it is). */
const edited = (page: Page): Promise<Json> =>
  page.evaluate(() => {
    const s = window.shapeSplinesFigure!.getState() as unknown as Record<string, unknown>;
    for (const k of ['camera', 'bodyCamera', 't', 'play', 'point', 'keyframe']) delete s[k];
    return s;
  });
const history = (page: Page): Promise<[boolean, boolean]> =>
  page.evaluate(() => {
    const f = window.shapeSplinesFigure!;
    return [f.canUndo, f.canRedo];
  });

async function key(page: Page, combo: string): Promise<void> {
  await page.keyboard.press(combo);
  await settle(page);
}

/** Checks that the last action made one step from `before` to `after`: undo, redo (three ways), undo again. */
async function undoRedo(page: Page, before: Json, label: string): Promise<void> {
  const after = await edited(page);
  expect(after, `${label}: the action changed nothing`).not.toEqual(before);
  expect(await history(page), label).toEqual([true, false]);
  await key(page, 'Control+z');
  expect(await edited(page), `${label}: undo`).toEqual(before);
  await key(page, 'Control+Shift+z');
  expect(await edited(page), `${label}: redo (Ctrl+Shift+Z)`).toEqual(after);
  await key(page, 'Control+z');
  await key(page, 'Control+y');
  expect(await edited(page), `${label}: redo (Ctrl+Y)`).toEqual(after);
  await page.locator('[data-control="undo"] button').click();
  await settle(page);
  expect(await edited(page), `${label}: undo (button)`).toEqual(before);
  await page.locator('[data-control="redo"] button').click();
  await settle(page);
  expect(await edited(page), `${label}: redo (button)`).toEqual(after);
}

/** The focused figure's canvas (its keys: A, Insert, Delete, N, arrows). */
async function focusCanvas(page: Page): Promise<void> {
  await page.locator('.viewport canvas').first().focus();
}

/** Takes the focus out of a field (a field's Ctrl+Z is its own). */
const blur = (page: Page): Promise<void> => page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

async function setNumber(page: Page, control: string, value: number): Promise<void> {
  const input = page.locator(`[data-control="${control}"] input`);
  await input.fill(String(value));
  await input.press('Enter');
  await settle(page);
  // Ctrl+Z in a text field is the field's own: leave it.
  await blur(page);
}

describe('undo / redo', () => {
  it('R³: drag, slider drag, typed value, points, sets and preset are each one step; the camera is not; a loaded link clears the history', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    expect(await history(page)).toEqual([false, false]);
    // A drag of P1 with the mouse: one step however many moves.
    let before = await edited(page);
    const box = (await page.locator('.viewport canvas').first().boundingBox())!;
    const at = (await onR3(page, (f) => f.script.screenPosition(1)))!;
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await page.mouse.down();
    await page.mouse.move(box.x + at.x + 40, box.y + at.y - 60, { steps: 8 });
    await page.mouse.up();
    await settle(page);
    await undoRedo(page, before, 'drag');

    // Orbiting the camera (a drag on empty canvas) is not a step.
    const steps = await page.evaluate(() => window.shapeSplinesFigure!.steps.undo);
    await page.mouse.move(box.x + 30, box.y + box.height - 30);
    await page.mouse.down();
    await page.mouse.move(box.x + 130, box.y + box.height - 60, { steps: 5 });
    await page.mouse.up();
    await settle(page);
    expect(await page.evaluate(() => window.shapeSplinesFigure!.steps.undo)).toBe(steps);

    // A slider dragged with the mouse: one step.
    before = await edited(page);
    const slider = (await page.locator('[data-control="lambda"] .lil-slider').boundingBox())!;
    const y = slider.y + slider.height / 2;
    await page.mouse.move(slider.x + (slider.width * 7) / 12, y);
    await page.mouse.down();
    await page.mouse.move(slider.x + slider.width * 0.65, y, { steps: 4 });
    await page.mouse.move(slider.x + slider.width * 0.72, y, { steps: 4 });
    await page.mouse.up();
    await settle(page);
    await blur(page);
    await undoRedo(page, before, 'slider drag');

    // A typed value.
    before = await edited(page);
    await setNumber(page, 'mu', 1.5);
    await undoRedo(page, before, 'typed value');

    // A preset.
    before = await edited(page);
    await page.locator('[data-control="preset"] select').selectOption({ label: 'Gamma-spline: λ of segments 1–2 = 0, 1, 3' });
    await settle(page);
    await blur(page);
    await undoRedo(page, before, 'preset');

    // Points of a spline: add (A), insert and delete (with a selected point).
    for (const [label, keys] of [
      ['add point', ['a']],
      ['insert point', ['n', 'Insert']],
      ['delete point', ['n', 'Delete']],
    ] as const) {
      await focusCanvas(page);
      for (const k of keys.slice(0, -1)) await key(page, k); // selecting is not a step…
      before = await edited(page);
      await key(page, keys[keys.length - 1]!);
      await undoRedo(page, before, label);
    }

    // Sets: add and remove.
    before = await edited(page);
    await page.locator('.lil-gui button', { hasText: 'Add a set (copy of the active one)' }).click();
    await settle(page);
    await undoRedo(page, before, 'add set');
    before = await edited(page);
    await page.locator('.lil-gui button', { hasText: 'Remove the active set' }).click();
    await settle(page);
    await undoRedo(page, before, 'remove set');

    // A link loaded into the page starts an empty history (and the URL follows the undo before).
    await key(page, 'Control+z');
    await urlWritten(page);
    expect((await history(page))[0]).toBe(true);
    await page.evaluate(() => (location.hash = '#v=2&family=beta'));
    await page.waitForFunction(() => (window.shapeSplinesFigure!.getState() as { family: string }).family === 'beta');
    expect(await history(page)).toEqual([false, false]);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 180_000);

  it('S³: projection and rotation are steps; the URL follows an undo', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#space=s3&v=1&kind=spline&play=0`);
    let before = await edited(page);
    await page.locator('[data-control="proj"] select').selectOption({ label: 'Stereographic from +1' });
    await settle(page);
    await blur(page);
    await undoRedo(page, before, 'projection');
    before = await edited(page);
    await setNumber(page, 'rot-wz', 40);
    await undoRedo(page, before, 'rotation');
    const h = await urlWritten(page);
    expect(h).toContain('rot=');
    await key(page, 'Control+z');
    expect(await urlWritten(page, h)).not.toContain('rot=0,0,40');
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('keeps more than 200 steps (keyboard nudges of a point)', async () => {
    const { page, errors } = await openPage(site.browser, site.url);
    await focusCanvas(page);
    await key(page, 'n');
    const start = await edited(page);
    for (let i = 0; i < 210; i++) await page.keyboard.press(i % 2 ? 'ArrowRight' : 'ArrowUp');
    await settle(page);
    const moved = await edited(page);
    expect(moved).not.toEqual(start);
    const left = await page.evaluate(() => {
      const f = window.shapeSplinesFigure!;
      let n = 0;
      while (f.canUndo) {
        f.undo();
        n++;
      }
      return n;
    });
    expect(left).toBe(210);
    await settle(page);
    expect(await edited(page)).toEqual(start);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);
});
