/**
 * The app page: the R³ figure with its full panel, and the URL state. The URL is written
 * from the state (debounced `replaceState`) and read at load and when the user edits the
 * hash; "Share link" copies it.
 */
import { loadShapeSplines } from '../core/api';
import { mountR3Figure, type R3Figure } from '../figure/r3figure';
import type { ViewState } from '../state/schema';
import { hashToState, stateToHash } from '../state/url';

const URL_DEBOUNCE_MS = 250;

export async function mountApp(root: HTMLElement): Promise<R3Figure> {
  const { registry } = await loadShapeSplines();
  const host = root.querySelector<HTMLElement>('#figure')!;
  const summary = root.querySelector<HTMLElement>('#summary')!;
  const parsed = hashToState(location.hash, registry);
  // A link without a camera gets a view fitted to its polygon and to this screen's aspect.
  const linkHasCamera = new URLSearchParams(location.hash.slice(1)).has('cam');

  let latest: ViewState = parsed.state;
  let timer = 0;
  const writeUrl = (): void => {
    clearTimeout(timer);
    timer = 0;
    const hash = `#${stateToHash(latest)}`;
    if (location.hash !== hash) history.replaceState(null, '', hash);
  };

  const figure = await mountR3Figure(host, {
    initial: parsed.state,
    notices: parsed.notices,
    frameCamera: !linkHasCamera,
    onSummary: (text) => (summary.textContent = text),
    onChange(s, final) {
      latest = s;
      clearTimeout(timer);
      if (final) timer = window.setTimeout(writeUrl, URL_DEBOUNCE_MS);
    },
    onShare() {
      writeUrl();
      const link = location.href;
      const done = (): void => figure.notify('Link copied to the clipboard.');
      const manual = (): void => figure.notify(`Copy this link: ${link}`);
      if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(done, manual);
      else manual();
    },
  });
  latest = figure.state();
  writeUrl();

  // A hash edited by hand (or a pasted link) is read like a fresh load.
  window.addEventListener('hashchange', () => {
    if (location.hash === `#${stateToHash(latest)}`) return;
    const p = hashToState(location.hash, registry);
    for (const n of p.notices) figure.notify(n, 'warning');
    figure.setState(p.state);
  });
  return figure;
}
