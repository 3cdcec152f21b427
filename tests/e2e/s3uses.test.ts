/**
 * The S³ app's uses: the JSON state file (export, import by the file picker and by dropping it
 * on the figure; a corrupted or foreign file refused with a message, the state kept), the CSV
 * of every set (q, projected point, ω = q⁻¹q′ checked against finite differences of its own
 * rows), PNG of both views and SVG of the |ω| plot, and keyboard-only editing of a keyframe
 * (N, arrows, PageUp/PageDown: the point stays on S³, the spline still passes through it, the
 * URL follows, the canvas says what is selected).
 */
import { readFileSync } from 'node:fs';
import type { Download, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { S3_CSV_COLUMNS, parseS3Csv } from '../../web/src/export/s3csv';
import { openPage, settle, urlWritten, waitForText, useSite, onS3 } from './harness';
import { analyse } from './pixels';


const site = useSite();


const S3 = '#space=s3&v=1';
const state = (page: Page) => onS3(page, (f) => f.getState());
const messages = (page: Page): Promise<string> => page.locator('.messages').innerText();

async function open(url = S3): Promise<{ page: Page; errors: string[] }> {
  const w = await openPage(site.browser, `${site.url}${url}`, { width: 1280, height: 900 });
  await w.page.waitForFunction(() => window.shapeSplinesFigure?.space === 's3');
  // The player stopped: a playing body changes t (part of the state) every frame.
  await onS3(w.page, (f) => f.script.pause());
  return w;
}

async function preset(page: Page, id: string): Promise<void> {
  const label = await onS3(page, (f, x) => f.script.presets().find((p) => p.id === x)!.label, id);
  await page.locator('[data-control="preset"] select').selectOption({ label });
  await settle(page);
}

async function exportFile(page: Page, kind: string): Promise<{ name: string; text: string; bytes: Buffer }> {
  if (!(await page.locator(`[data-control="export-${kind}"]`).isVisible())) await page.locator('.lil-gui .lil-title', { hasText: 'Export / import' }).click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-control="export-${kind}"] button`).click()]);
  const bytes = readFileSync((await (dl as Download).path())!);
  return { name: (dl as Download).suggestedFilename(), text: bytes.toString('utf8'), bytes };
}

const pick = (page: Page, name: string, text: string) =>
  page.locator('.s3-figure input[type="file"]').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });

describe('S³ state files', () => {
  it('JSON round-trip: export, change, import by the picker and by a drop → the same state', async () => {
    const { page, errors } = await open();
    await preset(page, 'ex1-caption');
    const s0 = await state(page);
    expect(s0.sets.length).toBeGreaterThan(1);
    const json = await exportFile(page, 'json');
    expect(json.name).toBe('shape-splines-s3-state.json');
    expect(JSON.parse(json.text)).toMatchObject({ format: 'shape-splines', space: 's3', state: s0 });

    await preset(page, 'pole');
    expect((await state(page)).kind).toBe('spline');
    const poleHash = await urlWritten(page); // the preset's own (debounced) link written
    await pick(page, 'state.json', json.text);
    await waitForText(page, 'Opened state.json.');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toContain('Opened state.json.');
    // The URL follows (debounced; polled, the machine may be slow): a fresh page on it shows the same state.
    await urlWritten(page, poleHash);
    const again = await open(await page.evaluate(() => location.hash));
    expect(await state(again.page)).toEqual(s0);
    await again.page.context().close();

    // Drop: a DataTransfer carrying the file, dispatched on the projection view's canvas.
    await preset(page, 'cumulative');
    expect((await state(page)).kind).toBe('cumulative');
    const accepted = await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'dropped.json', { type: 'application/json' }));
      const canvas = document.querySelector('.s3-viewport canvas')!;
      const over = canvas.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
      const drop = canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      return { over, drop };
    }, json.text);
    // Both default actions prevented: the browser does not navigate to the file.
    expect(accepted).toEqual({ over: false, drop: false });
    await waitForText(page, 'Opened dropped.json.');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toContain('Opened dropped.json.');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a corrupted or foreign file is refused with a message and the state kept; a bad field falls back alone', async () => {
    const { page, errors } = await open();
    await preset(page, 'ex2-text');
    const s0 = await state(page);
    await pick(page, 'broken.json', '{"format":"shape-splines","space":"s3","state":{"points":[[1,0');
    await waitForText(page, 'broken.json:');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toMatch(/broken\.json: The file is not valid JSON/);
    await pick(page, 'other.json', '{"hello":1}');
    await waitForText(page, 'other.json:');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toContain('other.json: The file is not a Shape Splines state');
    await pick(page, 'r3.json', JSON.stringify({ format: 'shape-splines', version: 2, space: 'r3', state: { family: 'lambda_mu' } }));
    await waitForText(page, 'r3.json:');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toContain('r3.json: The file holds a state of the other tab (R³ curves)');
    // A dropped broken file: refused the same way.
    await page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['not json at all'], 'dropped-broken.json', { type: 'application/json' }));
      document.querySelector('.s3-viewport canvas')!.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    });
    await waitForText(page, 'dropped-broken.json:');
    expect(await state(page)).toEqual(s0);
    expect(await messages(page)).toMatch(/dropped-broken\.json: The file is not valid JSON/);
    // One bad field: it falls back with a notice, the rest of the file is used.
    const doc = { format: 'shape-splines', version: 1, space: 's3', state: { ...s0, samples: 'many', t: 0.25 } };
    await pick(page, 'partial.json', JSON.stringify(doc));
    await waitForText(page, 'Opened partial.json.');
    const s1 = await state(page);
    expect(s1.points).toEqual(s0.points);
    expect(s1.sets).toEqual(s0.sets);
    expect(s1.t).toBe(0.25);
    expect(s1.samples).toBe(256);
    expect(await messages(page)).toMatch(/partial\.json: samples = "many" is not an integer/);
    const nothingNaN = await page.evaluate(() => !document.body.innerText.includes('NaN'));
    expect(nothingNaN).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('S³ exports', () => {
  it('CSV: every set, q, projected point and ω = q⁻¹q′ matching finite differences of the rows', async () => {
    const { page, errors } = await open();
    await preset(page, 'ex1-caption');
    const s = await state(page);
    expect([s.projection, s.rotation.every((a) => a === 0)]).toEqual(['w0', true]);
    const csv = await exportFile(page, 'csv');
    const lines = csv.text.split('\n');
    expect(lines[0]).toMatch(/^# .*omega = q\^-1 dq\/dt .*body-frame angular velocity per unit t, halved/);
    expect(lines[0]).toContain(`projected to R3 by ${s.projection}`);
    expect(lines[1]).toBe(S3_CSV_COLUMNS);
    const sets = parseS3Csv(csv.text);
    expect([...sets.keys()]).toEqual(s.sets.map((_, i) => 'ABCD'[i]));
    const sampled = await onS3(page, (f) => f.getState().sets.map((_, k) => ({ q: f.script.quaternions(k), omega: f.script.curve(k).omega, control: f.script.curve(k).control })));
    let worst = 0;
    [...sets.values()].forEach((rows, i) => {
      expect(rows.length).toBe(s.samples);
      // The quaternion columns are the sampler's f64 samples, exactly.
      expect(rows.flatMap((r) => r.slice(2, 6))).toEqual(sampled[i]!.q);
      rows.forEach((r, k) => {
        const [, , w, x, y, z, px, py, pz, ox, oy, oz, on] = r as number[];
        // The thesis's w = 0 view (drop z, show (w, x, y)), no 4D rotation in this preset.
        expect(Math.hypot(px! - w!, py! - x!, pz! - y!)).toBeLessThan(1e-12);
        expect(on).toBeCloseTo(sampled[i]!.omega[k]!, 4);
        expect(on).toBeCloseTo(Math.hypot(ox!, oy!, oz!), 12);
        if (k < 2 || k > rows.length - 3) return;
        const [a2, a, b, b2] = [rows[k - 2]!, rows[k - 1]!, rows[k + 1]!, rows[k + 2]!];
        const d = [2, 3, 4, 5].map((c) => (4 * ((b[c]! - a[c]!) / (b[1]! - a[1]!)) - (b2[c]! - a2[c]!) / (b2[1]! - a2[1]!)) / 3);
        const fd = [w! * d[1]! - x! * d[0]! - y! * d[3]! + z! * d[2]!, w! * d[2]! + x! * d[3]! - y! * d[0]! - z! * d[1]!, w! * d[3]! - x! * d[2]! + y! * d[1]! - z! * d[0]!];
        worst = Math.max(worst, Math.hypot(fd[0]! - ox!, fd[1]! - oy!, fd[2]! - oz!) / Math.max(1, on!));
      });
    });
    expect(worst).toBeLessThan(1e-5);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('PNG of both views and SVG of the |ω| plot are real files', async () => {
    const { page, errors } = await open();
    await preset(page, 'ex1-caption');
    const s = await state(page);
    const png = await exportFile(page, 'png');
    expect(png.name).toBe('shape-splines-s3-view.png');
    expect(png.bytes.subarray(0, 8).toString('hex')).toBe('89504e470d0a1a0a');
    const view = await analyse(png.bytes);
    expect(view.curvePixels).toBeGreaterThan(300);
    expect(view.distinctColours).toBeGreaterThan(10);
    const body = await exportFile(page, 'png-body');
    expect(body.name).toBe('shape-splines-orientation.png');
    expect(body.bytes.subarray(0, 8).toString('hex')).toBe('89504e470d0a1a0a');
    const bodyStats = await analyse(body.bytes);
    const size = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.body-viewport canvas')!;
      return [c.width, c.height];
    });
    expect([bodyStats.width, bodyStats.height]).toEqual(size);
    expect(bodyStats.distinctColours).toBeGreaterThan(10);
    const svg = await exportFile(page, 'svg');
    expect(svg.name).toBe('shape-splines-omega.svg');
    const parsed = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      return {
        error: doc.querySelector('parsererror') !== null,
        root: doc.documentElement.nodeName,
        lines: [...doc.querySelectorAll('polyline')].map((p) => ({ points: (p.getAttribute('points') ?? '').trim().split(/\s+/).length, stroke: p.getAttribute('stroke') })),
        title: doc.querySelector('text')?.textContent ?? '',
      };
    }, svg.text);
    expect(parsed.error).toBe(false);
    expect(parsed.root).toBe('svg');
    expect(parsed.title).toContain('|ω(t)|');
    // One path per set, each with a point per sample, in the set's colour.
    expect(parsed.lines.length).toBe(s.sets.length);
    expect(parsed.lines.map((l) => l.points)).toEqual(s.sets.map(() => s.samples));
    expect(new Set(parsed.lines.map((l) => l.stroke)).size).toBe(s.sets.length);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('S³ keyboard', () => {
  it('keyboard only: N selects, arrows and PageUp/PageDown turn the keyframe on S³; the spline still passes through it', async () => {
    const { page, errors } = await open();
    const s0 = await state(page);
    expect(s0.kind).toBe('spline');
    const canvas = page.locator('.s3-viewport canvas');
    await canvas.focus();
    await page.keyboard.press('n');
    await page.keyboard.press('n');
    const label = await canvas.getAttribute('aria-label');
    expect(label).toMatch(/^S³ view, q2 selected: the arrow keys/);
    expect(await page.locator('.s3-viewport [role="status"]').innerText()).toMatch(/^q2 selected: q = \(/);
    const before = (await onS3(page, (f) => f.script.screenPosition(2)))!;
    for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowRight');
    const after = (await onS3(page, (f) => f.script.screenPosition(2)))!;
    // To the right on screen, not (much) up or down.
    expect(after.x - before.x).toBeGreaterThan(5);
    expect(Math.abs(after.y - before.y)).toBeLessThan(0.5 * (after.x - before.x));
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('Shift+ArrowLeft');
    const s1 = await state(page);
    const q = s1.points[2]!;
    expect(q).not.toEqual(s0.points[2]);
    expect(Math.hypot(...q)).toBeCloseTo(1, 5);
    // Five steps of 0.02 rad right, one up, one towards the viewer, a tenth back: about 0.12 rad.
    const angle = Math.acos(Math.min(1, Math.abs(q.reduce((a, v, i) => a + v * s0.points[2]![i]!, 0))));
    expect(angle).toBeGreaterThan(0.09);
    expect(angle).toBeLessThan(0.125);
    // The other points are untouched; the spline passes through the moved one at its knot.
    expect(s1.points.filter((_, i) => i !== 2)).toEqual(s0.points.filter((_, i) => i !== 2));
    const through = await onS3(page, (f) => f.getState().sets.map((_, k) => f.script.probe(f.script.curve(k).keyTimes[2]!, k)!));
    for (const p of through) expect(Math.hypot(...p.map((v, i) => v - q[i]! / Math.hypot(...q)))).toBeLessThan(1e-9);
    // The URL follows (debounced; polled, the machine may be slow): its q field holds the moved point.
    const fromUrl = (): Promise<number[]> => page.evaluate(() => new URLSearchParams(location.hash.slice(1)).get('q')!.split(';')[2]!.split(',').map(Number));
    await expect.poll(fromUrl, { timeout: 5000 }).toEqual(q);

    // While a keyframe is edited, N moves to the next keyframe (and the body shows it).
    await page.locator('[data-control="key"] select').selectOption({ index: 2 });
    await settle(page);
    expect((await state(page)).keyframe).toBe(1);
    await canvas.focus();
    await page.keyboard.press('n');
    expect((await state(page)).keyframe).toBe(2);
    expect(await page.locator('.s3-viewport [role="status"]').innerText()).toMatch(/^Keyframe q2 selected/);
    const bodyQ = await onS3(page, (f) => f.script.bodyQuaternion());
    expect(Math.hypot(...bodyQ.map((v, i) => v - q[i]! / Math.hypot(...q)))).toBeLessThan(1e-6);
    await page.keyboard.press('PageDown');
    const s2 = await state(page);
    expect(s2.points[2]).not.toEqual(q);
    expect(Math.hypot(...s2.points[2]!)).toBeCloseTo(1, 5);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
