/**
 * The app page: the R³ figure with its full panel, and the URL state. The URL is written
 * from the state (debounced `replaceState`) and read at load and when the user edits the
 * hash; "Share link" copies it.
 */
import { loadShapeSplines } from '../core/api';
import { mountR3, type R3FigureHandle } from '../figure/mountR3';
import type { ViewState } from '../state/schema';
import { packHash } from '../state/link';
import { hashToState, stateToHash } from '../state/url';
import { t } from '../i18n';
import { UrlSync, showNotices } from './urlSync';

export async function mountApp(root: HTMLElement): Promise<R3FigureHandle> {
  const { registry } = await loadShapeSplines();
  const host = root.querySelector<HTMLElement>('#figure')!;
  const summary = root.querySelector<HTMLElement>('#summary')!;
  // The language (chosen by `?lang=`; the header's links and switch: i18n/nav.ts).
  document.title = t('app.title');
  const url = new UrlSync<ViewState>((readable) => hashToState(readable, registry), stateToHash);
  const parsed = url.read(location.hash);
  // A link without a camera gets a view fitted to its polygon and to this screen's aspect.
  const linkHasCamera = url.hasCamera(location.hash);

  const handle = await mountR3(host, {
    initial: parsed.state,
    notices: parsed.notices,
    frameCamera: !linkHasCamera,
    onSummary: (text) => (summary.textContent = text),
    onChange: (s, final) => url.changed(s, final),
    // Ctrl+Z anywhere on the page (not only with the focus in the figure).
    keys: document,
    onEmbed() {
      // The dialog's code is loaded when it is first asked for (it is not needed to start).
      void import('../ui/embedDialog').then(({ figureControls, openEmbedDialog }) => {
        const s = figure.state();
        const f = registry.familyOrDefault(s.family);
        const controls = [...registry.scoped(f, s.degree, 'global'), ...registry.scoped(f, s.degree, 'segment')].map((p) => p.key);
        openEmbedDialog({
          base: new URL('embed.html', location.href).href.split(/[?#]/)[0]!,
          hash: () => packHash(stateToHash(figure.state())),
          controls: figureControls(figure.root),
          plots: [
            { id: 'basis', label: t('embed.pane.basis') },
            { id: 'curvature', label: t('embed.pane.curvature') },
            { id: 'torsion', label: t('embed.pane.torsion') },
          ],
          defaults: { width: 640, height: 420, controls, plots: [] },
        });
      });
    },
    onShare: () => url.share((m) => figure.notify(m)),
  });
  // The app's figure is never suspended: its live figure stays.
  const figure = handle.inner!;
  url.changed(figure.state(), false);
  url.write();

  // A hash edited by hand (or a pasted link) is read like a fresh load.
  window.addEventListener('hashchange', () => {
    if (url.isCurrent()) return;
    const p = url.read(location.hash);
    showNotices(p.notices, figure.notify);
    handle.setState(p.state);
  });
  return handle;
}
