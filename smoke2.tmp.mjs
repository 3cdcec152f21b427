import { chromium } from 'playwright-core';
const b = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox','--use-angle=swiftshader','--enable-unsafe-swiftshader','--ignore-gpu-blocklist','--disable-background-networking'] });
const p = await b.newPage({ viewport: { width: 1280, height: 900 } });
p.on('console', m => console.log('console', m.type(), m.text()));
p.on('pageerror', e => console.log('pageerror', e.message));
await p.goto(process.argv[2]);
await p.waitForFunction(() => document.body.dataset.ready);
for (const preset of process.argv.slice(4)) {
  await p.locator('[data-control="preset"] select').selectOption({ label: preset });
  await p.waitForTimeout(500);
}
console.log(await p.evaluate(() => location.hash));
console.log(await p.locator('#messages').innerText());
await p.screenshot({ path: process.argv[3] });
await b.close();
