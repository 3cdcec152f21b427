/**
 * End-to-end harness: serves the built site (`dist/`) from a static server under a sub-path
 * (proving the relative base) and drives Debian's chromium with playwright-core. WebGL2 runs
 * through SwiftShader.
 *
 * A test file calls `useSite()` once: it serves `dist/` and launches Chromium before the
 * file's tests and closes both after them. The tests reach a figure only through what the page
 * exposes to scripts — the Figure contract and its scripting handle (web/src/figure/scripting.ts:
 * `window.shapeSplinesFigure` on the app and the embed, `.figure` on a teaching figure's
 * element), with `onR3`, `onS3`, `onTeach` below — and through the DOM a user sees. Every wait
 * is on a condition or an event of the page (`settle`, `frames`, `urlWritten`, `waitFor…`).
 */
import { createServer, type Server } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { existsSync, mkdirSync } from 'node:fs';
import { extname, join, normalize, resolve } from 'node:path';
import { chromium, type Browser, type ConsoleMessage, type Frame, type Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import type { PublicR3Figure, PublicS3Figure } from '../../web/src/figure/exposeFigure';

export const ROOT = resolve(import.meta.dirname, '../..');
/** The built site (`vite build`); SS_DIST overrides it (a second build beside the first). */
export const DIST = process.env.SS_DIST ? resolve(process.env.SS_DIST) : join(ROOT, 'dist');
/** The sub-path the site is served under. */
export const BASE_PATH = '/some/sub/path/';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
};

export interface Served {
  server: Server;
  origin: string;
  url: string;
  /** Paths requested from the server (to check that nothing else is fetched). */
  requests: string[];
}

/** Serves `dist/` under BASE_PATH; `pages` adds files of the same origin (a host page for
 * embeds, its stylesheet: path below BASE_PATH → content, typed by its extension, HTML by
 * default). */
export async function serveDist(pages: Record<string, string> = {}): Promise<Served> {
  if (!existsSync(join(DIST, 'index.html'))) throw new Error('dist/ is missing: run `vite build` first');
  const requests: string[] = [];
  const server = createServer((req, res) => {
    void (async () => {
      const url = new URL(req.url ?? '/', 'http://x');
      requests.push(url.pathname);
      if (!url.pathname.startsWith(BASE_PATH)) {
        res.writeHead(404).end();
        return;
      }
      const name = url.pathname.slice(BASE_PATH.length);
      const extra = pages[name];
      if (extra !== undefined) {
        res.writeHead(200, { 'content-type': TYPES[extname(name)] ?? TYPES['.html']! }).end(extra);
        return;
      }
      let rel = normalize(decodeURIComponent(url.pathname.slice(BASE_PATH.length)));
      if (rel === '.' || rel === '' || rel.endsWith('/')) rel = join(rel, 'index.html');
      const file = join(DIST, rel);
      if (!file.startsWith(DIST)) {
        res.writeHead(403).end();
        return;
      }
      try {
        const s = await stat(file);
        if (!s.isFile()) throw new Error('not a file');
        // Access-Control-Allow-Origin as GitHub Pages sends it: an isolated embed (sandbox
        // without allow-same-origin) loads the site's files as cross-origin requests.
        res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'access-control-allow-origin': '*' });
        res.end(await readFile(file));
      } catch {
        res.writeHead(404).end();
      }
    })();
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  const origin = `http://127.0.0.1:${port}`;
  return { server, origin, url: `${origin}${BASE_PATH}`, requests };
}

export async function launch(): Promise<Browser> {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu-sandbox',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--ignore-gpu-blocklist',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
}

export interface Watched {
  page: Page;
  errors: string[];
}

/** A new page that records console errors, page errors and requests to other origins. */
export async function openPage(browser: Browser, url: string, viewport = { width: 1280, height: 800 }): Promise<Watched> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  // Content-Security-Policy violations are errors too (they are also logged to the console).
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`);
    });
  });
  const origin = new URL(url).origin;
  page.on('request', (r) => {
    const u = new URL(r.url());
    if (u.protocol.startsWith('http') && u.origin !== origin) errors.push(`external request: ${r.url()}`);
  });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready !== undefined, null, { timeout: 30_000 });
  // The teaching page typesets its formulas in the background (web/src/teach/lazyMath.ts).
  await page.waitForFunction(() => document.body.dataset.math !== 'pending', null, { timeout: 30_000 });
  return { page, errors };
}

/**
 * Waits until the page has drawn what the last action asked of it: two animation frames of the
 * page's own clock. A drawing is coalesced to the next frame (web/src/ui/frameTask.ts), and
 * rAF callbacks run in the order they were requested, so everything scheduled before this call
 * has run when the first frame ends, and what that scheduled when the second does. A
 * condition on the page's frames, not a delay: it is as long as two frames, however busy the
 * machine (a running player keeps scheduling new frames; they are not waited for).
 */
export async function settle(page: Page | import('playwright-core').Frame): Promise<void> {
  await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

/** Waits `n` animation frames of the page's own clock (for "nothing changes while paused"). */
export async function frames(page: Page, n: number): Promise<void> {
  await page.evaluate((count) => new Promise<void>((r) => {
    let left = count;
    const tick = (): void => void (--left <= 0 ? r() : requestAnimationFrame(tick));
    requestAnimationFrame(tick);
  }), n);
}

/** Waits until no URL write is due (`<html data-url-pending>` unset, see pages/urlSync.ts) and,
 * with `previous`, until the hash differs from it; returns the hash. */
export async function urlWritten(page: Page, previous?: string, timeout = 30_000): Promise<string> {
  await page.waitForFunction((prev) => document.documentElement.dataset.urlPending !== '1' && (prev === null || location.hash !== prev), previous ?? null, { timeout });
  return page.evaluate(() => location.hash);
}

/** Waits until the element `selector` (default: the figure's messages) shows text matching `re`. */
export async function waitForText(page: Page | import('playwright-core').Frame, re: RegExp | string, selector = '.messages', timeout = 30_000): Promise<void> {
  const source = typeof re === 'string' ? re.replace(/[.*+?^${}()|[\]\\]/g, '\\$&') : re.source;
  await page.waitForFunction(([sel, src]) => [...document.querySelectorAll(sel)].some((e) => new RegExp(src).test(e.textContent ?? '')), [selector, source] as const, { timeout });
}

/** Where the tests save their screenshots (the README's among them). */
export const SHOTS = join(ROOT, 'test-results');

/** What `useSite` gives a test file: the server and the browser (set once its `beforeAll` has run). */
export interface Site {
  readonly served: Served;
  readonly browser: Browser;
  /** `served.url` (the site's root under BASE_PATH). */
  readonly url: string;
  /** Opens `path` (below the site's root, or a full URL) in a new context, as `openPage`. */
  open(path?: string, viewport?: { width: number; height: number }): Promise<Watched>;
}

/**
 * The per-file setup: serves `dist/` (with `pages`, as `serveDist`) and launches Chromium in
 * `beforeAll`, closes both in `afterAll`; creates the screenshot folder.
 */
export function useSite(pages: Record<string, string> = {}): Site {
  let served: Served | undefined;
  let browser: Browser | undefined;
  beforeAll(async () => {
    mkdirSync(SHOTS, { recursive: true });
    served = await serveDist(pages);
    browser = await launch();
  });
  afterAll(async () => {
    await browser?.close();
    served?.server.close();
  });
  const need = <T>(x: T | undefined): T => {
    if (x === undefined) throw new Error('useSite: used before its beforeAll ran');
    return x;
  };
  return {
    get served() {
      return need(served);
    },
    get browser() {
      return need(browser);
    },
    get url() {
      return need(served).url;
    },
    open(path = '', viewport) {
      return openPage(need(browser), /^https?:/.test(path) ? path : `${need(served).url}${path}`, viewport);
    },
  };
}

type Target = Page | Frame;
type Run<F, T, A> = (f: F, arg: A) => T | Promise<T>;

/**
 * Runs `fn(figure, arg)` in the page, on the figure the page exposes (`where`: an expression
 * of the page), after checking its space. `fn` is sent as its source text, as playwright sends
 * any page function: it may use only its arguments and the page's globals; `arg` is JSON.
 */
function inFigure<T>(target: Target, where: string, space: 'r3' | 's3' | undefined, fn: { toString(): string }, arg: unknown): Promise<T> {
  const a = arg === undefined ? 'undefined' : JSON.stringify(arg);
  const check = space ? `if (!f || f.space !== '${space}') throw new Error('no ${space} figure at ${where.replace(/'/g, '')}');` : `if (!f) throw new Error('no figure');`;
  return target.evaluate(`(() => { const f = ${where}; ${check} return (${fn.toString()})(f, ${a}); })()`) as Promise<T>;
}

const APP = 'window.shapeSplinesFigure';
const teachAt = (id: string): string => `document.getElementById(${JSON.stringify(id)})?.figure`;

/** Runs `fn` on the R³ figure of the page (the app or the embed: `window.shapeSplinesFigure`). */
export function onR3<T, A = undefined>(target: Target, fn: Run<PublicR3Figure, T, A>, arg?: A): Promise<T> {
  return inFigure<T>(target, APP, 'r3', fn, arg);
}

/** Runs `fn` on the S³ figure of the page (the app or the embed). */
export function onS3<T, A = undefined>(target: Target, fn: Run<PublicS3Figure, T, A>, arg?: A): Promise<T> {
  return inFigure<T>(target, APP, 's3', fn, arg);
}

/** Runs `fn` on the teaching page's figure `id` (the `figure` of its `<figure>` element). */
export function onTeach<T, A = undefined>(target: Target, id: string, fn: Run<PublicR3Figure | PublicS3Figure, T, A>, arg?: A): Promise<T> {
  return inFigure<T>(target, teachAt(id), undefined, fn, arg);
}

/** The space of the figure the page exposes, or undefined when it exposes none. */
export function exposedSpace(target: Target): Promise<'r3' | 's3' | undefined> {
  return target.evaluate(() => window.shapeSplinesFigure?.space);
}

/**
 * Waits until the views of the page's figure (or the teaching figure `teachId`) have rendered
 * a frame after this call: the next frame of the figure's own render counter. Something must
 * have asked for a render (an update, a resize); `settle` waits for the page's frames instead.
 */
export async function rendered(target: Target, teachId?: string, timeout = 30_000): Promise<void> {
  const where = teachId ? teachAt(teachId) : APP;
  const n0 = await inFigure<number>(target, where, undefined, (f: PublicR3Figure) => f.script.frames, undefined);
  await target.waitForFunction(`(${where}?.script.frames ?? 0) > ${n0}`, undefined, { timeout });
}

/**
 * Waits until the app page shows the figure of `space`, mounted and exposed (`<body
 * data-ready="true">`): after a space tab, a link into the other space, or back / forward,
 * which swap the apps in place (web/src/main.ts).
 */
export async function waitForSpace(page: Page, space: 'r3' | 's3', timeout = 30_000): Promise<void> {
  await page.waitForFunction((s) => window.shapeSplinesFigure?.space === s && document.body.dataset.ready === 'true', space, { timeout });
}
