/** Entry of the teaching page (teach.html). */
import './style.css';
import 'katex/dist/katex.min.css';
// The formulas' own styles (build/teachMath.ts: KaTeX's style attributes as classes).
import 'virtual:teach-math.css';
import './teach.css';
// The S³ figure's styles (a stylesheet of the page, not of the lazily loaded figure module).
import './s3.css';
import { mountTeach } from './pages/teach';
import { lang, loadTables, t } from './i18n';
import { loadMath } from './teach/mathTable';
import { catchUncaught } from './ui/pageErrors';
import { langNotice, loadLinkTables, noticeText } from './state/notice';

// The page's language tables and its formulas, typeset at build time (Chinese: chunks of
// their own), before anything is rendered.
await loadTables();
await loadMath(lang());

const messages = catchUncaught();
const badLang = langNotice(location.hash);
if (badLang) void loadLinkTables().then(() => messages.show(noticeText(badLang), 'warning'));
const root = document.getElementById('teach')!;
try {
  // Each figure is exposed to scripts on its <figure> element, as `figure` (teach/figures.ts).
  mountTeach(root);
  document.body.dataset.ready = 'true';
} catch (e) {
  const box = document.createElement('div');
  box.className = 'fatal';
  box.setAttribute('role', 'alert');
  box.textContent = t('teach.fatal', { msg: e instanceof Error ? e.message : String(e) });
  root.prepend(box);
  document.body.dataset.ready = 'error';
  throw e;
}
