/**
 * (g) Lighthouse 12.2.3 (pinned: 13 needs Node 22) on the built site served compressed by
 * `vite preview` (gzip added by the plugin below: vite's preview server sends files as they
 * are), Debian's chromium headless: the app and the teaching page, mobile and desktop, the
 * median of LH_RUNS runs (5 by default) of each category score and of the total blocking time,
 * against issue 18's targets, printed as met / not met (a measurement, not a test).
 */
import { execFile } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { extname, join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { preview } from 'vite';
import { ROOT, table, verdict } from './common.mjs';

const DIST = join(ROOT, 'dist');
const COMPRESSIBLE = new Set(['.html', '.js', '.css', '.wasm', '.svg', '.json']);
const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.json': 'application/json' };

/** gzip for the preview server: the compressible files of dist/, compressed once. */
function gzipPreview() {
  const cache = new Map();
  return {
    name: 'bench-gzip-preview',
    configurePreviewServer(server) {
      server.middlewares.use((req, res, next) => {
        const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
        const file = join(DIST, path.endsWith('/') ? `${path}index.html` : path);
        const ext = extname(file);
        if (!file.startsWith(DIST) || !COMPRESSIBLE.has(ext) || !/\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) return next();
        try {
          if (!statSync(file).isFile()) return next();
        } catch {
          return next();
        }
        let body = cache.get(file);
        if (!body) cache.set(file, (body = gzipSync(readFileSync(file), { level: 9 })));
        res.writeHead(200, { 'content-type': TYPES[ext], 'content-encoding': 'gzip', vary: 'accept-encoding', 'cache-control': 'max-age=31536000' });
        res.end(body);
      });
    },
  };
}

const CHROME_FLAGS = '--headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --ignore-gpu-blocklist --disable-quic --no-first-run --disable-background-networking --disable-component-update --disable-sync';

/** One Lighthouse run: the four category scores (0–100) and the total blocking time (ms). */
function lighthouse(url, formFactor) {
  const args = [url, '--output=json', '--quiet', `--chrome-flags=${CHROME_FLAGS}`, '--only-categories=performance,accessibility,best-practices,seo'];
  if (formFactor === 'desktop') args.push('--preset=desktop');
  return new Promise((resolve, reject) => {
    execFile(join(ROOT, 'node_modules/.bin/lighthouse'), args, { env: { ...process.env, CHROME_PATH: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium' }, maxBuffer: 256 * 2 ** 20 }, (err, stdout) => {
      if (err) return reject(err);
      const lhr = JSON.parse(stdout);
      const score = (c) => Math.round((lhr.categories[c]?.score ?? 0) * 100);
      resolve({ performance: score('performance'), accessibility: score('accessibility'), bestPractices: score('best-practices'), seo: score('seo'), tbt: lhr.audits['total-blocking-time']?.numericValue ?? NaN });
    });
  });
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

export async function runLighthouse() {
  const runs = Number(process.env.LH_RUNS ?? 5);
  const server = await preview({ plugins: [gzipPreview()], preview: { port: 0, host: '127.0.0.1', strictPort: false }, logLevel: 'silent' });
  const base = server.resolvedUrls?.local[0] ?? `http://127.0.0.1:${server.httpServer.address().port}/`;
  // [page, path, form factor, performance target, tbt target (ms) or null]
  const cases = [
    ['app', '', 'mobile', 70, 600],
    ['app', '', 'desktop', 90, null],
    ['teaching page', 'teach.html', 'mobile', 90, null],
    ['teaching page', 'teach.html', 'desktop', null, null],
  ];
  const rows = [];
  try {
    for (const [page, path, form, perfTarget, tbtTarget] of cases) {
      const results = [];
      for (let i = 0; i < runs; i++) results.push(await lighthouse(`${base}${path}`, form));
      const m = (k) => median(results.map((r) => r[k]));
      const others = ['accessibility', 'bestPractices', 'seo'].map(m);
      const checks = [];
      if (perfTarget !== null) checks.push(m('performance') >= perfTarget);
      if (tbtTarget !== null) checks.push(m('tbt') <= tbtTarget);
      checks.push(others.every((s) => s === 100));
      rows.push([
        page,
        form,
        `${m('performance')}${perfTarget !== null ? ` (≥ ${perfTarget})` : ''}`,
        `${Math.round(m('tbt'))} ms${tbtTarget !== null ? ` (≤ ${tbtTarget})` : ''}`,
        ...others.map(String),
        verdict(checks.every(Boolean)),
      ]);
    }
  } finally {
    await new Promise((r) => server.httpServer.close(r));
  }
  table(`(g) Lighthouse 12.2.3, median of ${runs} runs (vite preview, gzip; accessibility, best practices and SEO: target 100)`, ['page', 'form', 'performance', 'total blocking time', 'accessibility', 'best practices', 'SEO', 'targets'], rows);
}
