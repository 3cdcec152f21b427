/**
 * In headless Chromium (WebGL2 through SwiftShader), on the built site (dist/):
 * (c) the full update of the default scene for one parameter change — every curve, comb and
 *     plot's data — median and p95 over 500 updates (and, separately, with a render);
 * (d) payload sizes (raw and gzip) and the time to the first rendered frame.
 */
import { createServer } from 'node:http';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { extname, join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { ROOT, fmt, table, verdict } from './common.mjs';

const DIST = join(ROOT, 'dist');
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml' };

export function serve() {
  const server = createServer((req, res) => {
    const path = new URL(req.url, 'http://x').pathname;
    const file = join(DIST, path === '/' ? 'index.html' : path);
    if (!file.startsWith(DIST)) return res.writeHead(403).end();
    try {
      res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch {
      res.writeHead(404).end();
    }
  });
  return new Promise((r) => server.listen(0, '127.0.0.1', () => r(server)));
}

const pct = (xs, p) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(p * xs.length))];

export async function runBrowser() {
  // (d) payload.
  const assets = readdirSync(join(DIST, 'assets'));
  const rows = [];
  const wasmGz = {};
  let mainGz = 0;
  const index = readFileSync(join(DIST, 'index.html'), 'utf8');
  for (const f of assets.filter((a) => /\.(wasm|js|css)$/.test(a)).sort()) {
    const bytes = readFileSync(join(DIST, 'assets', f));
    const gz = gzipSync(bytes, { level: 9 }).length;
    rows.push([f, fmt(statSync(join(DIST, 'assets', f)).size / 1024, 4), fmt(gz / 1024, 4)]);
    const half = f.match(/^shape_splines_(r3|s3)_bg.*\.wasm$/)?.[1];
    if (half) wasmGz[half] = gz;
  }
  // The main entry: the script index.html loads plus the chunks it imports statically.
  const entry = index.match(/src="\.\/assets\/([^"]+\.js)"/)?.[1];
  const seen = new Set();
  const walk = (f) => {
    if (!f || seen.has(f)) return;
    seen.add(f);
    const code = readFileSync(join(DIST, 'assets', f), 'utf8');
    mainGz += gzipSync(code, { level: 9 }).length;
    for (const m of code.matchAll(/from\s*"\.\/([^"]+\.js)"|import\s*"\.\/([^"]+\.js)"/g)) walk(m[1] ?? m[2]);
  };
  walk(entry);
  table('(d) payload (KiB)', ['asset', 'raw', 'gzip'], rows);
  // Each app loads one half of the core (the teaching page both, each with its first figure).
  for (const [half, app] of [['r3', 'R³ app'], ['s3', 'S³ app']]) {
    const gz = wasmGz[half] ?? Infinity;
    console.log(`  wasm of the ${app} (${half}) ${fmt(gz / 1024, 4)} KiB gzip (target ≤ 60): ${verdict(gz <= 60 * 1024)}`);
  }
  console.log(`  main JS entry with its static imports ${fmt(mainGz / 1024, 4)} KiB gzip (target ≤ 200): ${verdict(mainGz <= 200 * 1024)}`);

  const server = await serve();
  const url = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
  });
  try {
    const firsts = [];
    for (let k = 0; k < 5; k++) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      await page.goto(url);
      await page.waitForFunction(() => performance.getEntriesByName('shape-splines:first-frame').length > 0, null, { timeout: 30_000 });
      firsts.push(await page.evaluate(() => performance.getEntriesByName('shape-splines:first-frame')[0].startTime));
      await page.close();
    }
    const first = pct(firsts, 0.5);
    console.log(`  time to the first rendered frame (median of 5 loads): ${fmt(first)} ms (target ≤ 1500): ${verdict(first <= 1500)}`);

    // (c) updates: the default scene, then the figure-2-6 overlay (three curves, comb on).
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    const scenes = [
      ['R³ default scene (1 curve)', null],
      ['fig. 2-6 overlay, comb on (3 curves)', 'Fig. 2-6: λ = 0, 1, 3 (μ = 0), planar'],
      ['Beta-spline, closed (2 sets, comb, nets)', 'Beta-spline, closed: β1, β2 and μ = −1'],
    ];
    const out = [];
    for (const [name, preset] of scenes) {
      if (preset) {
        await page.locator('[data-control="preset"] select').selectOption({ label: preset });
        // The preset applies on the select's change; two drawn frames later it is on screen.
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      }
      const res = await page.evaluate(() => {
        // The app's figure through its scripting handle (web/src/figure/scripting.ts).
        const f = window.shapeSplinesFigure.script;
        const s = window.shapeSplinesFigure.getState();
        const scope = s.sets[0].global.length ? 'global' : 'segment';
        const times = [];
        const withRender = [];
        for (let i = 0; i < 500; i++) {
          const t0 = performance.now();
          f.setParam(scope, 0, 0.5 * Math.sin(i / 10));
          times.push(performance.now() - t0);
        }
        for (let i = 0; i < 100; i++) {
          const t0 = performance.now();
          f.setParam(scope, 0, 0.5 * Math.cos(i / 10));
          f.render();
          withRender.push(performance.now() - t0);
        }
        return { times, withRender };
      });
      out.push([name, fmt(pct(res.times, 0.5)), fmt(pct(res.times, 0.95)), fmt(pct(res.withRender, 0.5)), verdict(pct(res.times, 0.5) <= 1 && pct(res.times, 0.95) <= 3)]);
    }
    // The S³ app's default scene: λ1 of the default set through the figure's setParam (every
    // curve, polygon, net, quaternion buffer, |ω| plot and body recomputed).
    const s3 = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await s3.goto(`${url}#space=s3&v=1&play=0`);
    await s3.waitForFunction(() => document.body.dataset.ready === 'true' && window.shapeSplinesFigure?.space === 's3', null, { timeout: 30_000 });
    const r3s = await s3.evaluate(() => {
      const f = window.shapeSplinesFigure.script;
      const times = [];
      const withRender = [];
      for (let i = 0; i < 500; i++) {
        const t0 = performance.now();
        f.setParam(0, 0.5 * Math.sin(i / 10));
        times.push(performance.now() - t0);
      }
      for (let i = 0; i < 100; i++) {
        const t0 = performance.now();
        f.setParam(0, 0.5 * Math.cos(i / 10));
        f.render();
        withRender.push(performance.now() - t0);
      }
      return { times, withRender };
    });
    out.splice(1, 0, ['S³ default scene (G¹ spline, 2 sets, body, |ω| plot)', fmt(pct(r3s.times, 0.5)), fmt(pct(r3s.times, 0.95)), fmt(pct(r3s.withRender, 0.5)), verdict(pct(r3s.times, 0.5) <= 1 && pct(r3s.times, 0.95) <= 3)]);
    await s3.close();
    table('(c) full update for one parameter change, headless Chromium (ms)', ['scene', 'median', 'p95', 'median incl. SwiftShader render', 'target median ≤ 1, p95 ≤ 3'], out);
  } finally {
    await browser.close();
    server.close();
  }
}
