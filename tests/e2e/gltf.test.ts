/**
 * The S³ exports: the .glb of the rigid body loads back with three's GLTFLoader, and its
 * quaternion track reproduces the spline's quaternions (at every sample, and at the
 * keyframe times through the keyframes themselves); the quaternion CSV matches the samples.
 */
import { readFileSync } from 'node:fs';
import type { Browser, Page } from 'playwright-core';
import { QuaternionKeyframeTrack, QuaternionLinearInterpolant } from 'three';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launch, serveDist, type Served } from './harness';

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

async function download(page: Page, id: string): Promise<Buffer> {
  if (!(await page.locator(`[data-control="${id}"]`).isVisible())) await page.locator('.lil-gui .lil-title', { hasText: /^Export$/ }).click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.locator(`[data-control="${id}"] button`).click()]);
  return readFileSync((await dl.path())!);
}

const parse = (bytes: Buffer): Promise<GLTF> =>
  new Promise((resolve, reject) => new GLTFLoader().parse(Uint8Array.from(bytes).buffer, '', resolve, reject));

describe('S³ exports', () => {
  it('the .glb loads back with GLTFLoader and its track reproduces the spline', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${served.url}#space=s3&v=1`);
    await page.waitForFunction(() => document.body.dataset.ready === 'true' && !!window.shapeSplinesS3);
    const anim = await page.evaluate(() => window.shapeSplinesS3!.animation());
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
    // The CSV carries the same samples.
    const csv = (await download(page, 'export-csv')).toString('utf8').trim().split('\n');
    expect(csv[0]).toBe('time_s,w,x,y,z,omega');
    expect(csv.length - 1).toBe(anim.times.length);
    const row = csv[1 + Math.floor(anim.times.length / 2)]!.split(',').map(Number);
    const k = Math.floor(anim.times.length / 2);
    expect(row.slice(1, 5)).toEqual(anim.quaternions.slice(4 * k, 4 * k + 4));
    expect(errors).toEqual([]);
    await context.close();
  });
});
