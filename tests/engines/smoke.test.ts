/**
 * The cross-engine smoke (issue 18): every page and use — the R³ app (render, drag, slider,
 * link round trip), the S³ app (render, slider), the teaching page (a figure mounts and
 * draws) and the embed (render) — in Firefox ESR and in WebKitGTK, against the built site.
 * The full suite (tests/e2e) stays on Chromium. Run by scripts/test.sh under Xvfb
 * (`vitest run --project engines`); the engines are installed by scripts/setup.sh --test.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, serveDist, type Served } from '../e2e/harness';
import { analyse, pixelStats } from '../e2e/pixels';
import { firefox, until, webkit, type Engine } from './drivers';

const SHOTS = join(ROOT, 'test-results/engines');
let served: Served;
beforeAll(async () => {
  served = await serveDist();
});
afterAll(() => {
  served?.server.close();
});

const ready = `() => document.body.dataset.ready === 'true'`;
/** The screen position (viewport px) of the R³ app's control point `i`, from its scripting handle (web/src/figure/scripting.ts). */
const pointOnScreen = `(i) => {
  const at = window.shapeSplinesFigure.script.screenPosition(i);
  const r = document.querySelector('.viewport canvas').getBoundingClientRect();
  return { x: r.left + at.x, y: r.top + at.y };
}`;

/**
 * Polls until the page has drawn a curve (the pixel check of the Chromium suites); the last
 * screenshot is kept in test-results/engines/ to be looked at.
 */
async function untilDrawn(e: Engine, what: string): Promise<void> {
  const end = Date.now() + 60_000;
  for (;;) {
    const png = await e.screenshot();
    const last = pixelStats(await analyse(png));
    if (last === 'ok') {
      mkdirSync(SHOTS, { recursive: true });
      writeFileSync(join(SHOTS, `${e.name}-${what}.png`), png);
      return;
    }
    if (Date.now() > end) throw new Error(`${e.name}: nothing drawn: ${last}`);
    await e.run('() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(true))))');
  }
}

const engines: [string, () => Promise<Engine>][] = [
  ['Firefox ESR (WebDriver BiDi)', firefox],
  ['WebKitGTK (WebKitWebDriver)', webkit],
];

describe.each(engines)('%s', (_name, start) => {
  let e: Engine;
  beforeAll(async () => {
    e = await start();
  }, 120_000);
  afterAll(async () => {
    await e?.close();
  });

  it('the R³ app renders; a drag and a typed value change the curve and the link; the link restores it', async () => {
    await e.goto(`${served.url}#v=2&family=lambda_mu&n=3&pts=-3,-1,0;-2,2,0;2,2.4,0;3,-1,0&g=0,0`);
    await until(e, ready);
    await untilDrawn(e, 'r3');
    const h0 = await e.run<string>('() => location.hash');
    const at = await e.run<{ x: number; y: number }>(pointOnScreen, 1);
    await e.drag(at.x, at.y, 40, -60);
    const h1 = await until<string>(e, `(h0) => document.documentElement.dataset.urlPending === undefined && location.hash !== h0 && location.hash`, h0);
    expect(h1).not.toContain('pts=-3,-1,0;-2,2,0;');
    await e.typeInto('[data-control="lambda"] input', '0.5');
    const h2 = await until<string>(e, `() => document.documentElement.dataset.urlPending === undefined && /[&#]g=0\\.5,/.test(location.hash) && location.hash`);
    const moved = await e.run<number[][]>('() => window.shapeSplinesFigure.getState().points');
    // The link round trip: a fresh load of the written link shows the same state.
    await e.goto(`${served.url}?fresh=1${h2}`);
    await until(e, ready);
    await untilDrawn(e, 'r3-link');
    expect(await e.run<number[][]>('() => window.shapeSplinesFigure.getState().points')).toEqual(moved);
    expect(await e.run<string>(`() => document.querySelector('[data-control="lambda"] input').value`)).toBe('0.5');
  });

  it('the S³ app renders and a shape parameter changes its link', async () => {
    await e.goto(`${served.url}#space=s3&v=1&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;0.6,0,0.8,0;0,0,1,0&p=0.5,-1,0.25&play=0`);
    await until(e, ready);
    await untilDrawn(e, 's3');
    const h0 = await e.run<string>('() => location.hash');
    await e.typeInto('[data-control="lambda1"] input', '0.25');
    const h1 = await until<string>(e, `(h0) => document.documentElement.dataset.urlPending === undefined && location.hash !== h0 && location.hash`, h0);
    expect(h1).toContain('0.25');
  });

  it('the teaching page typesets and its first figure mounts and draws', async () => {
    await e.goto(`${served.url}teach.html`);
    await until(e, ready);
    expect(await e.run<number>(`() => document.querySelectorAll('.katex').length`)).toBeGreaterThan(10);
    await e.run(`() => { document.querySelector('.figure-host')?.scrollIntoView({ block: 'center' }); return true; }`);
    await until(e, `() => document.querySelectorAll('canvas').length > 0`);
    await untilDrawn(e, 'teach');
  });

  it('the embed renders its figure', async () => {
    await e.goto(`${served.url}embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0`);
    await until(e, ready);
    await untilDrawn(e, 'embed');
  });
});
