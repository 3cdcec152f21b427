/** Entry of the embed page (R³ or S³ figure, chosen by the state in the hash). */
// The S³ figure's styles (a stylesheet of the page, not of the lazily loaded figure module).
import './s3.css';
import { mountEmbed } from './pages/embed';
import { loadTables, t } from './i18n';
import { catchUncaught } from './ui/pageErrors';

// The page's language tables (Chinese is a chunk of its own) before anything is rendered.
await loadTables();

catchUncaught();
const root = document.getElementById('app')!;
// The figure is exposed to scripts as on the app page: `window.shapeSplinesFigure` (figure/exposeFigure.ts).
Promise.all([mountEmbed(root), import('./figure/exposeFigure')]).then(
  ([embedded, { exposeFigure }]) => {
    window.shapeSplinesFigure = embedded.space === 's3' ? exposeFigure(embedded.figure) : exposeFigure(embedded.figure);
    document.body.dataset.ready = 'true';
  },
  (e: unknown) => {
    const box = document.createElement('div');
    box.className = 'fatal';
    box.setAttribute('role', 'alert');
    box.textContent = t('embed.fatal', { msg: e instanceof Error ? e.message : String(e) });
    root.prepend(box);
    document.body.dataset.ready = 'error';
  },
);
