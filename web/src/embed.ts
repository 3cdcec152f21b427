/** Entry of the embed page (R³ or S³ figure, chosen by the state in the hash). */
// The S³ figure's styles (a stylesheet of the page, not of the lazily loaded figure module).
import './s3.css';
import { mountEmbed } from './pages/embed';
import type { R3Figure } from './figure/r3figure';
import type { S3Figure } from './figure/s3figure';
import { loadTables, t } from './i18n';
import { catchUncaught } from './ui/pageErrors';

declare global {
  interface Window {
    /** Automation hook for the end-to-end tests: the R³ figure of an R³ embed. */
    shapeSplinesEmbed?: R3Figure;
    /** The same for an S³ embed. */
    shapeSplinesEmbedS3?: S3Figure;
  }
}

// The page's language tables (Chinese is a chunk of its own) before anything is rendered.
await loadTables();

catchUncaught();
const root = document.getElementById('app')!;
mountEmbed(root).then(
  (embedded) => {
    if (embedded.space === 's3') window.shapeSplinesEmbedS3 = embedded.figure;
    else window.shapeSplinesEmbed = embedded.figure;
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
