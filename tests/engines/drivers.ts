/**
 * The two other engines of the cross-engine smoke (issue 18): Firefox ESR driven by
 * puppeteer-core over WebDriver BiDi — headed, under the Xvfb display that scripts/test.sh
 * starts, because headless Firefox has no WebGL on these machines — and WebKitGTK's
 * MiniBrowser driven by selenium-webdriver through WebKitWebDriver. Both behind one small
 * interface, so that one smoke suite (./smoke.test.ts) runs in each. Every wait is a poll of a
 * condition in the page, never a delay.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import puppeteer, { type Browser as PBrowser, type Page as PPage } from 'puppeteer-core';
import { Builder, Origin, type WebDriver } from 'selenium-webdriver';

export const FIREFOX = process.env.FIREFOX_PATH ?? '/usr/bin/firefox-esr';
export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER_PATH ?? '/usr/bin/WebKitWebDriver';
/** MiniBrowser of webkit2gtk (the 4.1 API first, then 4.0). */
export const MINIBROWSER = ['/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser', '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.0/MiniBrowser'].find((p) => existsSync(p)) ?? '';

export interface Engine {
  readonly name: string;
  goto(url: string): Promise<void>;
  /** Runs `fn` in the page with `arg` (JSON) and returns its JSON result; `fn` may return a promise. */
  run<T>(fn: string, arg?: unknown): Promise<T>;
  /** A PNG of the viewport. */
  screenshot(): Promise<Buffer>;
  /** A mouse drag from (x, y) by (dx, dy) in viewport pixels, in `steps` moves. */
  drag(x: number, y: number, dx: number, dy: number, steps?: number): Promise<void>;
  /** Clicks the element matching `selector`, selects its text and types `text` then Enter. */
  typeInto(selector: string, text: string): Promise<void>;
  close(): Promise<void>;
}

/** Polls `fn` in the page until it returns a truthy value (or the timeout passes). */
export async function until<T>(e: Engine, fn: string, arg?: unknown, timeout = 60_000): Promise<T> {
  const end = Date.now() + timeout;
  let last: unknown;
  for (;;) {
    try {
      last = await e.run<T>(fn, arg);
      if (last) return last as T;
    } catch (err) {
      last = err;
    }
    if (Date.now() > end) throw new Error(`${e.name}: condition not met within ${timeout} ms: ${fn} (last: ${String(last)})`);
    // The next poll after the page has drawn a frame (a condition of the page, not a delay).
    await e.run('() => new Promise((r) => requestAnimationFrame(() => r(true)))').catch(() => undefined);
  }
}

export async function firefox(): Promise<Engine> {
  const browser: PBrowser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: false,
    protocol: 'webDriverBiDi',
    defaultViewport: { width: 1280, height: 800 },
    extraPrefsFirefox: { 'webgl.force-enabled': true, 'browser.shell.checkDefaultBrowser': false },
  });
  const page: PPage = await browser.newPage();
  return {
    name: 'firefox',
    async goto(url) {
      await page.goto(url);
    },
    async run<T>(fn: string, arg?: unknown) {
      return (await page.evaluate(`(${fn})(${JSON.stringify(arg ?? null)})`)) as T;
    },
    async screenshot() {
      return Buffer.from(await page.screenshot({ type: 'png' }));
    },
    async drag(x, y, dx, dy, steps = 8) {
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let k = 1; k <= steps; k++) await page.mouse.move(x + (dx * k) / steps, y + (dy * k) / steps);
      await page.mouse.up();
    },
    async typeInto(selector, text) {
      await page.click(selector, { count: 3 });
      await page.keyboard.type(text);
      await page.keyboard.press('Enter');
    },
    async close() {
      await browser.close();
    },
  };
}

async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      const port = typeof a === 'object' && a ? a.port : 0;
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

/** Polls the driver's `/status` until it answers (it starts listening some time after spawn). */
async function driverListening(port: number, server: ChildProcess, timeout = 30_000): Promise<void> {
  const end = Date.now() + timeout;
  for (;;) {
    if (server.exitCode !== null) throw new Error(`WebKitWebDriver exited with ${server.exitCode}`);
    const ok = await fetch(`http://127.0.0.1:${port}/status`).then((r) => r.ok, () => false);
    if (ok) return;
    if (Date.now() > end) throw new Error(`WebKitWebDriver did not answer on port ${port} within ${timeout} ms`);
    // The next poll when the event loop has run once more: a condition, not a timed delay.
    await new Promise<void>((r) => setImmediate(r));
  }
}

export async function webkit(): Promise<Engine> {
  const port = await freePort();
  const server: ChildProcess = spawn(WEBKIT_DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  await driverListening(port, server);
  const driver: WebDriver = await new Builder()
    .usingServer(`http://127.0.0.1:${port}`)
    .withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation', '--geometry=1280x800'] },
    })
    .build();
  await driver.manage().window().setRect({ width: 1280, height: 800 }).catch(() => undefined);
  return {
    name: 'webkit',
    async goto(url) {
      await driver.get(url);
    },
    async run<T>(fn: string, arg?: unknown) {
      // executeAsyncScript: the last argument is the callback; a thrown error or rejection is passed back as { error }.
      const out = (await driver.executeAsyncScript(
        `const done = arguments[arguments.length - 1];
         Promise.resolve().then(() => (${fn})(arguments[0])).then((v) => done({ v }), (e) => done({ error: String(e && e.message || e) }));`,
        arg ?? null,
      )) as { v?: T; error?: string };
      if (out.error !== undefined) throw new Error(out.error);
      return out.v as T;
    },
    async screenshot() {
      return Buffer.from(await driver.takeScreenshot(), 'base64');
    },
    async drag(x, y, dx, dy, steps = 8) {
      let a = driver.actions({ async: true }).move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT }).press();
      for (let k = 1; k <= steps; k++) a = a.move({ x: Math.round(x + (dx * k) / steps), y: Math.round(y + (dy * k) / steps), origin: Origin.VIEWPORT });
      await a.release().perform();
    },
    async typeInto(selector, text) {
      const el = await driver.findElement({ css: selector });
      await el.click();
      await driver.executeScript('arguments[0].select()', el);
      await el.sendKeys(text, '\uE007');
    },
    async close() {
      await driver.quit().catch(() => undefined);
      server.kill();
    },
  };
}
