/**
 * The embed's postMessage protocol (web/src/pages/embedMessages.ts), in a host page that holds
 * an isolated embed (sandbox without allow-same-origin): ready with the content height, every
 * state change (user and parent), getState and setState (with the notices of a bad state), a
 * new height when the frame is resized, and what is ignored — messages from another window and
 * malformed ones, which get no reply and change nothing.
 */
import type { Frame, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, useSite, onR3, onS3 } from './harness';

const SANDBOX = 'allow-scripts allow-popups allow-popups-to-escape-sandbox';
const HOST = (src: string): string => `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Host</title>
<script>
  window.__msgs = [];
  addEventListener('message', (e) => { if (e.source === document.getElementById('f').contentWindow) window.__msgs.push(e.data); });
</script></head><body data-ready="host"><iframe id="f" src="${src}" width="640" height="420" style="border:0" title="figure" sandbox="${SANDBOX}"></iframe></body></html>`;


const site = useSite({
    'host-r3.html': HOST('embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0'),
    'host-s3.html': HOST('embed.html?controls=lambda1#space=s3&v=1&kind=bezier&play=0'),
  });


type Msg = Record<string, unknown> & { event?: string; id?: unknown; state?: string; notices?: string[]; source?: string; height?: number };
const msgs = (page: Page): Promise<Msg[]> => page.evaluate(() => (window as unknown as { __msgs: Msg[] }).__msgs);
/** Waits for a message from the embed that `match` accepts, at index ≥ `from`; returns it. */
async function waitFor(page: Page, match: (m: Msg) => boolean, from = 0): Promise<Msg> {
  let found: Msg | undefined;
  await expect
    .poll(async () => {
      found = (await msgs(page)).slice(from).find(match);
      return found !== undefined;
    }, { timeout: 30_000 })
    .toBe(true);
  return found!;
}
const send = (page: Page, body: unknown): Promise<void> => page.evaluate((b) => document.querySelector('iframe')!.contentWindow!.postMessage(b, '*'), body);
const cmd = (command: string, extra: Record<string, unknown> = {}) => ({ protocol: 'shape-splines', version: 1, command, ...extra });
const embedFrame = (page: Page): Frame => page.frames().find((f) => f.url().includes('embed.html'))!;

describe('the embed messaging protocol', () => {
  it('R³: ready with height, getState, setState (notices), user changes, resize, and what is ignored', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}host-r3.html`);
    const ready = await waitFor(page, (m) => m.event === 'ready');
    expect(ready).toMatchObject({ protocol: 'shape-splines', version: 1, space: 'r3' });
    expect(ready.state).toMatch(/family=lambda_mu/);
    expect(ready.state).toMatch(/g=1,0/);
    expect(ready.height).toBeGreaterThanOrEqual(400);

    // getState answers with the id.
    let n = (await msgs(page)).length;
    await send(page, cmd('getState', { id: 7 }));
    const reply = await waitFor(page, (m) => m.event === 'state' && m.id === 7, n);
    expect(reply.state).toBe(ready.state);

    // setState applies a link, announces the change as the parent's, replies with no notices.
    n = (await msgs(page)).length;
    await send(page, cmd('setState', { id: 'a', state: 'v=2&family=lambda_mu&g=0.5,-1' }));
    const applied = await waitFor(page, (m) => m.event === 'state' && m.id === 'a', n);
    expect(applied.notices).toEqual([]);
    expect(applied.state).toMatch(/g=0.5,-1/);
    expect((await msgs(page)).slice(n).find((m) => m.event === 'change')).toMatchObject({ source: 'parent', final: true });
    const frame = embedFrame(page);
    expect(await onR3(frame, (f) => f.getState().sets[0]!.global)).toEqual([0.5, -1]);

    // A state with a bad field: the valid fields are applied, the notices come back (and are shown).
    n = (await msgs(page)).length;
    await send(page, cmd('setState', { id: 'b', state: 'v=2&family=lambda_mu&g=9,0.25' }));
    const bad = await waitFor(page, (m) => m.event === 'state' && m.id === 'b', n);
    expect(bad.notices!.join(' ')).toMatch(/λ = 9 is outside the allowed range \[-7, 5\]/);
    expect(await onR3(frame, (f) => f.getState().sets[0]!.global)).toEqual([5, 0.25]);
    expect(await frame.locator('.messages').innerText()).toMatch(/λ = 9 is outside/);

    // A user's change in the figure (a typed μ) is announced as the user's.
    n = (await msgs(page)).length;
    const mu = frame.locator('[data-control="mu"] input');
    await mu.fill('-1.5');
    await mu.press('Enter');
    const change = await waitFor(page, (m) => m.event === 'change' && m.source === 'user', n);
    expect(change.state).toMatch(/g=5,-1.5/);

    // Resizing the frame announces the new content height.
    n = (await msgs(page)).length;
    await page.evaluate(() => document.querySelector('iframe')!.setAttribute('height', '520'));
    expect((await waitFor(page, (m) => m.event === 'height', n)).height).toBe(520);

    // Malformed messages and commands from another window get no reply and change nothing.
    n = (await msgs(page)).length;
    for (const junk of ['setState', 42, null, [cmd('getState')], { protocol: 'other', version: 1, command: 'getState' }, cmd('getState', { version: 2 }), { ...cmd('setState'), state: 5 }, cmd('eval', { code: 'document.body.remove()' }), cmd('setState', { state: 'v=2&g=0,0', id: { evil: 1 } })]) {
      await send(page, junk);
    }
    await page.evaluate(() => {
      const other = document.createElement('iframe');
      other.srcdoc = `<script>parent.frames[0].postMessage({ protocol: 'shape-splines', version: 1, command: 'setState', state: 'v=2&family=lambda_mu&g=-2,0', id: 'x' }, '*'); parent.__otherPosted = true;</script>`;
      document.body.append(other);
    });
    await page.waitForFunction(() => (window as unknown as { __otherPosted?: boolean }).__otherPosted === true);
    // Messages are handled in order: the reply to this getState comes after all of the above.
    await send(page, cmd('getState', { id: 'last' }));
    const last = await waitFor(page, (m) => m.event === 'state' && m.id === 'last', n);
    expect(last.state).toMatch(/g=5,-1.5/);
    expect((await msgs(page)).slice(n).filter((m) => m.event !== 'height')).toEqual([last]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('S³: ready, setState of an S³ link, and a user change', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}host-s3.html`);
    const ready = await waitFor(page, (m) => m.event === 'ready');
    expect(ready.space).toBe('s3');
    expect(ready.state).toMatch(/space=s3/);
    let n = (await msgs(page)).length;
    await send(page, cmd('setState', { id: 1, state: 'space=s3&v=1&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;0.6,0,0.8,0;0,0,1,0&p=1,3,1&play=0' }));
    const applied = await waitFor(page, (m) => m.event === 'state' && m.id === 1, n);
    expect(applied.notices).toEqual([]);
    expect(applied.state).toMatch(/p=1,3,1/);
    const frame = embedFrame(page);
    expect(await onS3(frame, (f) => f.getState().sets[0]!.params)).toEqual([[1, 3, 1]]);
    n = (await msgs(page)).length;
    await onS3(frame, (f) => f.script.setParam(0, 0.5));
    const change = await waitFor(page, (m) => m.event === 'change' && m.source === 'user', n);
    expect(change.state).toMatch(/p=0.5,3,1/);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
