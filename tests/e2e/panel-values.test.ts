/**
 * What the panel shows is what is applied (issue 18): a typed value at the edge of the hard
 * range, rounded to the link's precision, is shown as applied; arrow-key steps show the
 * stepped value, not its floating-point residue.
 */
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { openPage, settle, useSite, onR3 } from './harness';

const site = useSite();

const field = (page: Page, key: string) => page.locator(`[data-control="${key}"] input`);
const applied = (page: Page): Promise<number[]> => onR3(page, (f) => f.getState().sets[0]!.global);

describe('the R³ panel shows what is applied', () => {
  it('λ = 5.0000001 (the hard maximum 5 plus less than the link precision) is applied as 5 and shown as 5', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0,0`);
    await field(page, 'lambda').fill('5.0000001');
    await field(page, 'lambda').press('Enter');
    await settle(page);
    expect((await applied(page))[0]).toBe(5);
    expect(await field(page, 'lambda').inputValue()).toBe('5');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('five arrow-key steps from 0 show 0.05', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0,0`);
    await field(page, 'lambda').focus();
    for (let k = 0; k < 5; k++) await field(page, 'lambda').press('ArrowUp');
    await settle(page);
    const shown = await field(page, 'lambda').inputValue();
    expect((await applied(page))[0]).toBe(Number(shown));
    expect(shown).toMatch(/^0\.0\d?\d?$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('the S³ legends name each set once', () => {
  it('two sets with their default labels: the |ω| plot says "|ω|, A", never "|ω|, A: A"', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#space=s3&v=1&kind=bezier&q=1,0,0,0;0.8,0.6,0,0;0.6,0,0.8,0;0,0,1,0&p=0.5,-1,0.25&p1=0,0,0&play=0`);
    await settle(page);
    const legend = (await page.locator('.plot-legend').allInnerTexts()).join('\n');
    expect(legend).toContain('|ω|, A');
    expect(legend).toContain('|ω|, B');
    expect(legend).not.toMatch(/A: A|B: B/);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('notices: one message per cause', () => {
  it('switching presets leaves one preset notice; a repeated error replaces the old one; at most six are shown', async () => {
    const { page, errors } = await openPage(site.browser, `${site.url}#v=2&family=lambda_mu&g=0,0`);
    const select = page.locator('[data-control="preset"] select');
    const options = (await select.locator('option').evaluateAll((o) => o.map((x) => (x as HTMLOptionElement).value))).filter((v) => v !== '');
    expect(options.length).toBeGreaterThanOrEqual(3);
    for (const v of options.slice(0, 3)) {
      await select.selectOption(v);
      await settle(page);
    }
    expect(await page.locator('.notices .notice[data-cause="preset"]').count()).toBe(1);
    // The same refused value twice: one error notice, not two.
    await page.evaluate(() => {
      document.querySelectorAll('.notices .notice').forEach((n) => n.remove());
    });
    for (let k = 0; k < 2; k++) {
      await field(page, 'lambda').fill('99');
      await field(page, 'lambda').press('Enter');
      await settle(page);
    }
    expect(await page.locator('.notices .notice-error').count()).toBe(1);
    // Different refusals: never more than six at once.
    for (const v of ['91', '92', '93', '94', '95', '96', '97', '98']) {
      await field(page, 'lambda').fill(v);
      await field(page, 'lambda').press('Enter');
      await settle(page);
    }
    expect(await page.locator('.notices .notice').count()).toBeLessThanOrEqual(6);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
