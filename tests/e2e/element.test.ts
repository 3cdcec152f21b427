/**
 * `<shape-splines-figure>` (web/src/element) and the Figure contract under it
 * (web/src/figure/contract.ts), in host pages loading the built module with one
 * `<script type="module">`: a host whose CSP allows scripts only from itself (and wasm) and no
 * inline styles, with hostile CSS, where the element still draws and its state property,
 * attribute and change event work; ten elements and two messaging iframes on one page,
 * independent of each other and under the WebGL context cap; and 100 mount / destroy cycles
 * that leave no GPU resource, no context warning and no wasm memory growth.
 */
import type { ConsoleMessage, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import { ROOT, openPage, settle, useSite } from './harness';
import { analyse, pixelStats } from './pixels';

const R3 = 'v=2&family=lambda_mu&deg=3&g=1,0';
const R3B = 'v=2&family=lambda_mu&deg=3&g=3,0';
const S3 = 'space=s3&v=1&kind=bezier&play=0';
const CSP = "script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

const HOSTILE_CSS = `* { display: block !important; color: red !important; font-size: 31px !important; line-height: 3 !important; padding: 7px !important; }
canvas, img { display: none !important; }
div { border: 5px dotted lime !important; }
shape-splines-figure { width: 900px; height: 520px; }
head, script, style, link, title, meta { display: none !important; }`;

const page = (body: string, head = ''): string => `<!doctype html><html lang="en"><head><meta charset="utf-8">${head}<link rel="icon" href="data:,"><title>Host</title>
<script type="module" src="shape-splines-figure.js"></script></head><body data-ready="host">${body}</body></html>`;

const TEN = Array.from({ length: 10 }, (_, i) => {
  const state = i >= 8 ? S3 : `v=2&family=lambda_mu&deg=3&g=${i / 4},0`;
  return `<shape-splines-figure id="e${i}" controls="${i >= 8 ? 'lambda1' : 'lambda'}" state="${state}"${i === 9 ? ' lang="zh"' : ''}></shape-splines-figure>`;
});
const TEN_CSS = 'shape-splines-figure { height: 360px; margin: 12px 0; } iframe { display: block; border: 0; margin: 12px 0; }';
const IFRAME = (id: string, g: string): string =>
  `<iframe id="${id}" src="embed.html?controls=lambda#v=2&family=lambda_mu&g=${g}" width="640" height="360" title="figure ${id}" sandbox="allow-scripts allow-popups"></iframe>`;

const site = useSite({
    'host-csp.html': page(
      `<p id="host-text">The host's own text.</p><shape-splines-figure id="fig" controls="lambda,mu" plots="basis" state="${R3}"></shape-splines-figure>`,
      `<meta http-equiv="Content-Security-Policy" content="${CSP}"><link rel="stylesheet" href="hostile.css">`,
    ),
    'hostile.css': HOSTILE_CSS,
    'host-ten.html': page(
      [...TEN.slice(0, 4), IFRAME('f0', '1,0'), ...TEN.slice(4, 8), IFRAME('f1', '2,0'), ...TEN.slice(8)].join('\n'),
      `<link rel="stylesheet" href="ten.css"><script>
  window.__msgs = [];
  addEventListener('message', (e) => {
    for (const f of document.querySelectorAll('iframe')) if (e.source === f.contentWindow) window.__msgs.push({ from: f.id, data: e.data });
  });
</script>`,
    ),
    'ten.css': TEN_CSS,
    'host-cycles.html': page('<div id="slot"></div>', '<link rel="stylesheet" href="cycles.css">'),
    'cycles.css': 'shape-splines-figure { width: 640px; height: 400px; }',
});

type El = HTMLElement & {
  state: string;
  figure?: { suspended: boolean; getState(): unknown };
  ready: Promise<void>;
  lastRelease: { geometries: number; textures: number };
};

/** Console warnings about the WebGL context cap. */
function contextWarnings(p: Page): string[] {
  const out: string[] = [];
  p.on('console', (m: ConsoleMessage) => {
    if (/too many active webgl contexts|context lost/i.test(m.text())) out.push(m.text());
  });
  return out;
}

/** Waits until element `sel` has a live (mounted, not suspended) figure. */
async function live(p: Page, sel: string): Promise<void> {
  await p.waitForFunction((s) => {
    const el = document.querySelector(s) as El | null;
    return !!el?.figure && !el.figure.suspended;
  }, sel, { timeout: 60_000 });
  await settle(p);
}

/** 'ok' when the element's curve view shows a drawn curve (retried while it draws); the S³
 * default scene's curve is short, so there it only has to be drawn at all. */
async function drawn(p: Page, sel: string, minCurve = 200): Promise<string> {
  let verdict = '';
  // A condition poll, bounded in time, not in frames: on a busy machine ten figures mounting
  // one after another may take many frames before this one has drawn its curve.
  const end = Date.now() + 30_000;
  while (Date.now() < end) {
    const s = await analyse(await p.locator(`${sel} .viewport`).first().screenshot());
    verdict = pixelStats({ ...s, curvePixels: s.curvePixels >= minCurve ? Math.max(200, s.curvePixels) : s.curvePixels });
    if (verdict === 'ok') break;
    await settle(p);
  }
  if (verdict !== 'ok') await p.locator(sel).screenshot({ path: join(ROOT, 'test-results', `element-${sel.slice(1)}.png`) });
  return verdict;
}

const stateOf = (p: Page, sel: string): Promise<string> => p.evaluate((s) => (document.querySelector(s) as El).state, sel);

describe('<shape-splines-figure>', () => {
  it('draws in a host with a strict CSP and hostile CSS; its state property, attribute and change event work', async () => {
    const { page: p, errors } = await openPage(site.browser, `${site.url}host-csp.html`);
    const warnings = contextWarnings(p);
    await live(p, '#fig');
    expect(await drawn(p, '#fig')).toBe('ok');
    // The host's CSS still applies to the host, and nothing of the element's reached it.
    expect(await p.locator('#host-text').evaluate((e) => getComputedStyle(e).color)).toBe('rgb(255, 0, 0)');
    expect(await p.evaluate(() => [...document.querySelectorAll('link[rel="stylesheet"], style')].map((l) => l.getAttribute('href') ?? 'style'))).toEqual(['hostile.css']);
    // Inside, the host's rules do not apply: the figure's own colours and display.
    const inside = await p.evaluate(() => {
      const root = document.getElementById('fig')!.shadowRoot!;
      const canvas = root.querySelector('canvas')!;
      const label = root.querySelector('.lil-gui .lil-title')!;
      return { canvas: getComputedStyle(canvas).display, color: getComputedStyle(label).color };
    });
    expect(inside.canvas).toBe('block');
    expect(inside.color).not.toBe('rgb(255, 0, 0)');

    // The state property reads and writes the share-link hash.
    expect(await stateOf(p, '#fig')).toMatch(/family=lambda_mu/);
    expect(await stateOf(p, '#fig')).toMatch(/g=1,0/);
    await p.evaluate((h) => ((document.getElementById('fig') as El).state = h), R3B);
    expect(await stateOf(p, '#fig')).toMatch(/g=3,0/);
    // The attribute too.
    await p.evaluate(() => document.getElementById('fig')!.setAttribute('state', 'v=2&family=lambda_mu&deg=3&g=-1,0.5'));
    expect(await stateOf(p, '#fig')).toMatch(/g=-1,0\.5/);
    // A user's edit is a change event carrying the new state (out of the shadow root).
    await p.evaluate(() => {
      const w = window as unknown as { changes: { state: string; final: boolean }[] };
      w.changes = [];
      document.addEventListener('change', (e) => {
        if ((e.target as Element).id === 'fig') w.changes.push((e as CustomEvent<{ state: string; final: boolean }>).detail);
      });
    });
    const input = p.locator('#fig [data-control="lambda"] input');
    await input.fill('-2');
    await input.press('Enter');
    await p.waitForFunction(() => (window as unknown as { changes: { state: string }[] }).changes.some((c) => /g=-2,0\.5/.test(c.state)));
    expect(await stateOf(p, '#fig')).toMatch(/g=-2,0\.5/);
    expect(await drawn(p, '#fig')).toBe('ok');
    expect(errors).toEqual([]);
    expect(warnings).toEqual([]);
    await p.context().close();
  }, 120_000);

  it('ten elements and two embed iframes on one page: each works, suspended off-screen, independent of the others', async () => {
    const { page: p, errors } = await openPage(site.browser, `${site.url}host-ten.html`, { width: 1000, height: 800 });
    const warnings = contextWarnings(p);
    const ids = Array.from({ length: 10 }, (_, i) => `#e${i}`);
    const states: string[] = [];
    for (const id of ids) {
      await p.locator(id).scrollIntoViewIfNeeded();
      await live(p, id);
      expect(await drawn(p, id, id === '#e8' || id === '#e9' ? 20 : 200), id).toBe('ok');
      states.push(await stateOf(p, id));
    }
    // Far off-screen, the first ones are suspended (a still image in their place).
    expect(await p.evaluate(() => (document.getElementById('e0') as El).figure!.suspended)).toBe(true);
    expect(await p.evaluate(() => document.getElementById('e0')!.shadowRoot!.querySelectorAll('.figure-still img').length)).toBeGreaterThan(0);
    expect(await p.evaluate(() => document.getElementById('e0')!.shadowRoot!.querySelectorAll('canvas').length)).toBe(0);
    // A suspended element keeps its state, and takes a new one.
    expect(await stateOf(p, '#e0')).toBe(states[0]);
    await p.evaluate((h) => ((document.getElementById('e0') as El).state = h), R3B);
    expect(await stateOf(p, '#e0')).toMatch(/g=3,0/);
    // Back on screen it resumes, with that state, and draws — in its own language, though the
    // last element mounted (e9, lang="zh") is in Chinese.
    const panelTitle = (id: string): Promise<string> => p.evaluate((i) => document.querySelector(i)!.shadowRoot!.querySelector('.lil-gui.lil-root > .lil-title')!.textContent ?? '', id);
    expect(await panelTitle('#e9')).toMatch(/[\u4e00-\u9fff]/);
    await p.locator('#e0').scrollIntoViewIfNeeded();
    await live(p, '#e0');
    expect(await stateOf(p, '#e0')).toMatch(/g=3,0/);
    expect(await drawn(p, '#e0')).toBe('ok');
    expect(await panelTitle('#e0')).not.toMatch(/[\u4e00-\u9fff]/);
    // A user's edit in one element changes no other.
    await p.locator('#e1').scrollIntoViewIfNeeded();
    await live(p, '#e1');
    const input = p.locator('#e1 [data-control="lambda"] input');
    await input.fill('-1.5');
    await input.press('Enter');
    await p.waitForFunction(() => /g=-1\.5,0/.test((document.getElementById('e1') as El).state));
    for (const [i, id] of ids.entries()) if (i > 1) expect(await stateOf(p, id), id).toBe(states[i]);
    // The iframes: a state sent to one changes neither the other nor the elements.
    type Msg = { from: string; data: { event?: string; id?: string; state?: string } };
    const msgs = (): Promise<Msg[]> => p.evaluate(() => (window as unknown as { __msgs: Msg[] }).__msgs);
    let asked = 0;
    /** The state an iframe reports in reply to getState (asked once it has said it is ready). */
    const frameState = async (id: string): Promise<string> => {
      const ask = `get-${++asked}`;
      await p.evaluate(
        ([fid, q]) => (document.getElementById(fid) as HTMLIFrameElement).contentWindow!.postMessage({ protocol: 'shape-splines', version: 1, command: 'getState', id: q }, '*'),
        [id, ask] as const,
      );
      let state: string | undefined;
      await expect.poll(async () => (state = (await msgs()).find((m) => m.from === id && m.data.event === 'state' && m.data.id === ask)?.data.state), { timeout: 30_000 }).toBeDefined();
      return state!;
    };
    await p.locator('#f1').scrollIntoViewIfNeeded();
    await expect.poll(async () => (await msgs()).filter((m) => m.data.event === 'ready').length, { timeout: 60_000 }).toBe(2);
    const f0 = await frameState('f0');
    const f1 = await frameState('f1');
    expect(f0).toMatch(/g=1,0/);
    expect(f1).toMatch(/g=2,0/);
    await p.evaluate(() =>
      (document.getElementById('f0') as HTMLIFrameElement).contentWindow!.postMessage({ protocol: 'shape-splines', version: 1, command: 'setState', state: 'v=2&family=lambda_mu&g=0.5,0', id: 'set' }, '*'),
    );
    await expect.poll(() => frameState('f0'), { timeout: 30_000 }).toMatch(/g=0\.5,0/);
    expect(await frameState('f1')).toBe(f1);
    for (const [i, id] of ids.entries()) if (i > 1) expect(await stateOf(p, id), id).toBe(states[i]);
    expect(errors).toEqual([]);
    expect(warnings).toEqual([]);
    await p.context().close();
  }, 240_000);

  it('100 mount / destroy cycles: GPU memory back to zero, no context warning, wasm memory not growing after the first ten', async () => {
    const { page: p, errors } = await openPage(site.browser, `${site.url}host-cycles.html`);
    const warnings = contextWarnings(p);
    await p.waitForFunction(() => customElements.get('shape-splines-figure') !== undefined);
    const result = await p.evaluate(
      async ([r3, s3]) => {
        const mod = customElements.get('shape-splines-figure') as unknown as { wasmMemoryBytes(): number };
        const slot = document.getElementById('slot')!;
        const out: { released: { geometries: number; textures: number }[]; bytes: number[]; canvases: number } = { released: [], bytes: [], canvases: 0 };
        for (let i = 0; i < 100; i++) {
          const el = document.createElement('shape-splines-figure') as El;
          el.setAttribute('state', i % 2 === 0 ? r3 : s3);
          el.setAttribute('controls', 'full');
          el.setAttribute('plots', i % 2 === 0 ? 'basis,curvature,torsion' : 'body,omega');
          slot.append(el);
          await el.ready;
          el.remove();
          out.released.push(el.lastRelease);
          out.bytes.push(mod.wasmMemoryBytes());
        }
        out.canvases = document.querySelectorAll('canvas').length;
        return out;
      },
      [R3, S3] as const,
    );
    expect(result.released.length).toBe(100);
    expect(result.released.map((r, i) => `${i}:${r.geometries},${r.textures}`).filter((r) => !r.endsWith(':0,0'))).toEqual([]);
    expect(result.bytes[99]).toBe(result.bytes[9]);
    expect(result.canvases).toBe(0);
    console.log(`wasm memory after cycles 1, 10, 100: ${result.bytes[0]}, ${result.bytes[9]}, ${result.bytes[99]} bytes`);
    expect(errors).toEqual([]);
    expect(warnings).toEqual([]);
    await p.context().close();
  }, 300_000);
});
