/**
 * Accessibility, checked by axe-core (4.14.1, every rule of its default run, violations of
 * any impact): every page in both languages and both spaces — the R³ and S³ apps, the
 * teaching page with every figure mounted, both embeds (a small one with its controls folded and
 * opened) — the app after a tab swap, and the Embed dialog open.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ROOT, settle, useSite } from './harness';

const AXE = readFileSync(join(ROOT, 'node_modules/axe-core/axe.min.js'), 'utf8');

const site = useSite();

interface Violation {
  id: string;
  impact: string;
  nodes: { target: string[]; failureSummary?: string }[];
}

/** A page of a context that lets axe's script in (the site's CSP allows no injected script). */
async function open(path: string, viewport = { width: 1280, height: 800 }): Promise<Page> {
  const context = await site.browser.newContext({ bypassCSP: true, viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(`${site.url}${path}`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60_000 });
  // The teaching page's formulas, all of them typeset (web/src/teach/lazyMath.ts), are audited too.
  await page.waitForFunction(() => document.body.dataset.math !== 'pending', null, { timeout: 60_000 });
  await settle(page);
  return page;
}

/** axe's violations on the page as it is, one line per rule and node (so that a failure says what and where). */
async function violations(page: Page): Promise<string[]> {
  await page.evaluate(AXE);
  const found = await page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(ctx: Document, o: object): Promise<{ violations: unknown[] }> } }).axe;
    return (await axe.run(document, { resultTypes: ['violations'] })).violations;
  });
  return (found as Violation[]).flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${n.target.join(' ')} — ${(n.failureSummary ?? '').split('\n').slice(1).join(' ').trim()}`));
}

describe('axe-core: no violations', () => {
  const pages: [string, string][] = [
    ['the R³ app', ''],
    ['the R³ app in Chinese', '?lang=zh'],
    ['the S³ app', '#space=s3&v=1'],
    ['the S³ app in Chinese', '?lang=zh#space=s3&v=1'],
    ['the R³ embed', 'embed.html?controls=lambda,mu#v=2&family=lambda_mu&g=1,0'],
    ['the S³ embed', 'embed.html?controls=lambda1&plots=body#space=s3&v=1&play=0'],
    ['the R³ embed in Chinese', 'embed.html?lang=zh#v=2&family=lambda_mu&g=1,0'],
  ];
  for (const [name, path] of pages) {
    it(name, async () => {
      const page = await open(path);
      expect(await violations(page)).toEqual([]);
      await page.context().close();
    });
  }

  it('a 300 × 200 embed, its controls folded behind their button and opened', async () => {
    const page = await open('embed.html#space=s3&v=1&play=0', { width: 300, height: 200 });
    expect(await violations(page)).toEqual([]);
    await page.getByRole('button', { name: 'Controls' }).click();
    await settle(page);
    expect(await violations(page)).toEqual([]);
    await page.context().close();
  });

  it('the app once its tabs swapped it to S³ in place', async () => {
    const page = await open('');
    await page.locator('[data-space-tab="s3"]').click();
    await page.waitForFunction(() => window.shapeSplinesFigure?.space === 's3' && document.body.dataset.ready === 'true', null, { timeout: 60_000 });
    await settle(page);
    expect(await violations(page)).toEqual([]);
    await page.context().close();
  });

  for (const lang of ['en', 'zh'] as const) {
    it(`the teaching page (${lang}) with every figure mounted`, async () => {
      const page = await open(`teach.html${lang === 'zh' ? '?lang=zh' : ''}`);
      const ids = await page.locator('.teach-figure').evaluateAll((f) => f.map((x) => x.id));
      expect(ids.length).toBeGreaterThan(5);
      for (const id of ids) {
        await page.locator(`#${id}`).scrollIntoViewIfNeeded();
        await page.waitForFunction((i) => ['ready', 'error'].includes(document.getElementById(i)!.dataset.state!), id, { timeout: 60_000 });
      }
      await settle(page);
      expect(await violations(page)).toEqual([]);
      await page.context().close();
    }, 240_000);
  }

  for (const space of ['r3', 's3'] as const) {
    it(`the Embed dialog of the ${space === 'r3' ? 'R³' : 'S³'} app`, async () => {
      const page = await open(space === 'r3' ? '' : '#space=s3&v=1');
      const button = page.locator('[data-control="export-embed"] button');
      if (!(await button.isVisible())) await page.locator('.lil-gui:has(> .lil-children > [data-control="export-embed"]) > .lil-title').click();
      await button.click();
      await page.locator('dialog.embed-dialog').waitFor();
      await settle(page);
      expect(await violations(page)).toEqual([]);
      await page.context().close();
    });
  }
});
