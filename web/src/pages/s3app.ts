/**
 * The S³ app page: the S³ figure with its full panel, and its URL state (`#space=s3&…`).
 * The URL is written from the state (debounced `replaceState`; long links compressed like
 * the R³ ones) and read at load and when the user edits the hash; "Share link" copies it, and
 * "Embed this figure…" gives the `<iframe>` of the embed page for the current state.
 */
import { loadS3 } from '../core/s3api';
import { mountS3, type S3FigureHandle } from '../figure/mountS3';
import { t } from '../i18n';
import { packHash } from '../state/link';
import { figureControls, openEmbedDialog } from '../ui/embedDialog';
import { s3Env } from '../presets_s3';
import { hashToS3State, isS3Hash, s3StateToHash, type S3State } from '../state/s3';
import { appPage, UrlSync, showNotices, type AppPage } from './urlSync';

export async function mountS3App(root: HTMLElement): Promise<AppPage<S3FigureHandle>> {
  const api = await loadS3();
  const env = s3Env(api);
  const host = root.querySelector<HTMLElement>('#figure')!;
  const summary = root.querySelector<HTMLElement>('#summary');
  document.title = t('s3.title');
  const url = new UrlSync<S3State>((readable) => hashToS3State(readable, env), s3StateToHash);
  const parsed = url.read(location.hash);
  const linkHasCamera = url.hasCamera(location.hash);

  const handle = await mountS3(host, {
    initial: parsed.state,
    notices: parsed.notices,
    frameCamera: !linkHasCamera,
    onSummary: (text) => {
      if (summary) summary.textContent = text;
    },
    onChange: (s, final) => url.changed(s, final),
    // Ctrl+Z anywhere on the page (not only with the focus in the figure).
    keys: document,
    onShare: () => url.share((m) => figure.notify(m)),
    onEmbed() {
      const s = figure.state();
      // Checked by default: the shape parameters, Play and t; the orientation view.
      const specs = api.params(s.kind, s.kind === 'spline' ? 2 : s.points.length);
      const controls = [...specs.map((p) => (s.kind === 'spline' ? `seg-${p.key}` : p.key)), 'play', 't'];
      openEmbedDialog({
        base: new URL('embed.html', location.href).href.split(/[?#]/)[0]!,
        hash: () => packHash(s3StateToHash(figure.state())),
        controls: figureControls(figure.root),
        plots: [
          { id: 'body', label: t('embed.pane.body') },
          { id: 'omega', label: t('embed.pane.omega') },
        ],
        defaults: { width: 720, height: 460, controls, plots: ['body'] },
      });
    },
  });
  // The app's figure is never suspended: its live figure stays.
  const figure = handle.inner!;
  url.changed(figure.state(), false);
  url.write();

  // A hash edited by hand (or a pasted S³ link) is read like a fresh load; switching to R³ is
  // main.ts's business.
  return appPage(handle, url, () => {
    if (url.isCurrent()) return;
    if (!isS3Hash(url.readable(location.hash))) return;
    const p = url.read(location.hash);
    showNotices(p.notices, figure.notify);
    handle.setState(p.state, !url.hasCamera(location.hash));
  });
}
