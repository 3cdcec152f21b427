/**
 * The S³ exports: the .glb of the scene loads back with three's GLTFLoader; its quaternion
 * track reproduces the spline's quaternions (at every sample, and at the keyframe times
 * through the keyframes themselves), and it carries the projected curve of every set and the
 * control polygon as line geometry; the samples CSV matches the samples.
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { LineSegments, QuaternionKeyframeTrack, QuaternionLinearInterpolant } from 'three';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { useSite, onS3 } from './harness';


const site = useSite();


async function download(page: Page, id: string): Promise<Buffer> {
  if (!(await page.locator(`[data-control="${id}"]`).isVisible())) await page.locator('.lil-gui .lil-title', { hasText: 'Export / import' }).click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-control="${id}"] button`).click()]);
  return readFileSync((await dl.path())!);
}

const parse = (bytes: Buffer): Promise<GLTF> =>
  new Promise((resolve, reject) => new GLTFLoader().parse(Uint8Array.from(bytes).buffer, '', resolve, reject));

describe('S³ exports', () => {
  it('the .glb loads back with GLTFLoader and its track reproduces the spline', async () => {
    const context = await site.browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${site.url}#space=s3&v=1`);
    await page.waitForFunction(() => document.body.dataset.ready === 'true' && window.shapeSplinesFigure?.space === 's3');
    const anim = await onS3(page, (f) => f.script.animation());
    const gltf = await parse(await download(page, 'export-glb'));
    expect(gltf.scene.getObjectByName('ShapeSplinesBody')).toBeTruthy();
    expect(gltf.animations.length).toBe(1);
    const track = gltf.animations[0]!.tracks[0]! as QuaternionKeyframeTrack;
    expect(track.name).toBe('ShapeSplinesBody.quaternion');
    expect(track.times.length).toBe(anim.times.length);
    // Every sample: glTF xyzw against the app's wxyz, to f32 precision.
    for (let k = 0; k < anim.times.length; k++) {
      expect(track.times[k]).toBeCloseTo(anim.times[k]!, 5);
      const [w, x, y, z] = anim.quaternions.slice(4 * k, 4 * k + 4);
      expect(track.values[4 * k]).toBeCloseTo(x!, 6);
      expect(track.values[4 * k + 1]).toBeCloseTo(y!, 6);
      expect(track.values[4 * k + 2]).toBeCloseTo(z!, 6);
      expect(track.values[4 * k + 3]).toBeCloseTo(w!, 6);
    }
    // At the keyframe times the track passes through the keyframes (as orientations: ±q).
    const interp = new QuaternionLinearInterpolant(track.times, track.values, 4, new Float32Array(4));
    expect(anim.keyTimes.length).toBeGreaterThan(2);
    anim.keyTimes.forEach((t, i) => {
      const v = interp.evaluate(Math.min(t, anim.seconds));
      const [w, x, y, z] = anim.keyframes.slice(4 * i, 4 * i + 4);
      const dot = Math.abs(v[0]! * x! + v[1]! * y! + v[2]! * z! + v[3]! * w!);
      expect(dot, `keyframe ${i}`).toBeGreaterThan(1 - 1e-5);
    });
    // The projection view's curves (one per set) and polygon, as plain lines, vertex for vertex.
    const shown = await onS3(page, (f) => {
      const st = f.getState();
      return { sets: st.sets.length, polygonShown: st.display.polygon, lines: st.sets.map((_, k) => f.script.curve(k).line), polygon: f.script.curve(0).polygon };
    });
    expect(shown.sets).toBeGreaterThan(1);
    shown.lines.slice(0, shown.sets).forEach((line, i) => {
      const node = gltf.scene.getObjectByName(`ShapeSplinesCurve${'ABCD'[i]}`);
      expect(node, `curve of set ${'ABCD'[i]}`).toBeInstanceOf(LineSegments);
      const pos = (node as LineSegments).geometry.getAttribute('position');
      expect(pos.count * 3).toBe(line.length);
      expect(line.length).toBeGreaterThan(300);
      for (let j = 0; j < line.length; j += 97) expect(pos.array[j]).toBeCloseTo(line[j]!, 6);
    });
    expect(gltf.scene.getObjectByName('ShapeSplinesCurveD')).toBeUndefined();
    // The control polygon goes with the curves when the view shows it.
    const polygon = gltf.scene.getObjectByName('ShapeSplinesPolygon') as LineSegments | undefined;
    if (shown.polygonShown) expect(polygon!.geometry.getAttribute('position').count * 3).toBe(shown.polygon.length);
    else {
      expect(polygon).toBeUndefined();
      await page.locator('[data-control="poly"] input').check();
      const withPolygon = (await parse(await download(page, 'export-glb'))).scene.getObjectByName('ShapeSplinesPolygon') as LineSegments;
      expect(withPolygon.geometry.getAttribute('position').count * 3).toBe(shown.polygon.length);
      expect(shown.polygon.length).toBeGreaterThan(30);
    }
    // The CSV carries the same samples (set A's rows are the track's quaternions).
    const csv = (await download(page, 'export-csv')).toString('utf8').trim().split('\n');
    const rows = csv.filter((l) => l.startsWith('A,'));
    expect(rows.length).toBe(anim.times.length);
    const k = Math.floor(anim.times.length / 2);
    expect(rows[k]!.split(',').slice(3, 7).map(Number)).toEqual(anim.quaternions.slice(4 * k, 4 * k + 4));
    expect(errors).toEqual([]);
    await context.close();
  });
});
