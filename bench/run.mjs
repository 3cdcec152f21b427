/**
 * `npm run bench`: every benchmark in one process, side by side, with ratios and the issue's
 * targets marked met / not met. Nothing here is a test: no assertion fails the run.
 */
import os from 'node:os';
import { loadWasm } from './common.mjs';
import { runR3 } from './r3.mjs';
import { runS3 } from './s3.mjs';
import { runGeneral } from './general.mjs';
import { runScale } from './scale.mjs';

console.log(`Shape Splines benchmark — ${new Date().toISOString()}`);
console.log(`machine: ${os.cpus()[0]?.model ?? 'unknown CPU'} × ${os.cpus().length}, ${Math.round(os.totalmem() / 2 ** 30)} GiB, Node ${process.version}, ${os.platform()} ${os.release()}`);
// BENCH=general,s3,r3,scale,browser,lighthouse (any subset) runs only those parts; all by default.
const only = new Set((process.env.BENCH ?? 'general,s3,r3,scale,browser,lighthouse').split(','));
// The S³ sampling benchmarks run on the library module (web/pkg/lib): the fast uniform sampler
// is not in the viewer's S³ module (its size is capped; the viewer does not sample that way).
const lib = await loadWasm('lib');
if (only.has('general')) await runGeneral(lib);
if (only.has('s3')) runS3(lib);
if (only.has('r3')) runR3(await loadWasm('r3'));
if (only.has('scale')) runScale(await loadWasm('r3'));
if (only.has('browser')) {
  const { runBrowser } = await import('./browser.mjs');
  await runBrowser();
}
if (only.has('lighthouse')) {
  const { runLighthouse } = await import('./lighthouse.mjs');
  await runLighthouse();
}
