/**
 * The app page: the R³ figure with its full panel, and the URL state. The URL is written
 * from the state (debounced `replaceState`) and read at load and when the user edits the
 * hash; "Share link" copies it.
 */
import { loadShapeSplines } from '../core/api';
import { mountR3Figure, type R3Figure } from '../figure/r3figure';
import type { ViewState } from '../state/schema';
import { packHash, unpackHash } from '../state/link';
import { hashToState, stateToHash } from '../state/url';
import { openEmbedDialog } from '../ui/embedDialog';
import { stripHashLang, t } from '../i18n';

const URL_DEBOUNCE_MS = 250;

export async function mountApp(root: HTMLElement): Promise<R3Figure> {
  const { registry } = await loadShapeSplines();
  const host = root.querySelector<HTMLElement>('#figure')!;
  const summary = root.querySelector<HTMLElement>('#summary')!;
  // The language (chosen by `?lang=`; the header's links and switch: i18n/nav.ts).
  document.title = t('app.title');
  const read = (hash: string): ReturnType<typeof hashToState> => {
    // A `lang` field in the hash selects the language; it is not part of the state.
    const unpacked = unpackHash(stripHashLang(hash));
    const p = hashToState(unpacked.hash, registry);
    if (unpacked.notice) p.notices.unshift(unpacked.notice);
    return p;
  };
  const parsed = read(location.hash);
  // A link without a camera gets a view fitted to its polygon and to this screen's aspect.
  const linkHasCamera = new URLSearchParams(unpackHash(stripHashLang(location.hash)).hash).has('cam');

  let latest: ViewState = parsed.state;
  let timer = 0;
  const writeUrl = (): void => {
    clearTimeout(timer);
    timer = 0;
    const hash = `#${packHash(stateToHash(latest))}`;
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
    onEmbed() {
      const s = figure.state();
      const f = registry.familyOrDefault(s.family);
      const controls = [...registry.scoped(f, s.degree, 'global'), ...registry.scoped(f, s.degree, 'segment')].map((p) => p.key);
      openEmbedDialog(new URL('embed.html', location.href).href.split('#')[0]!, () => packHash(stateToHash(figure.state())), {
        width: 640,
        height: 420,
        controls,
        plots: [],
      });
    },
    onShare() {
      writeUrl();
      const link = location.href;
      const done = (): void => figure.notify(t('app.linkCopied'));
      const manual = (): void => figure.notify(t('app.copyThisLink', { link }));
      if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(done, manual);
      else manual();
    },
  });
  latest = figure.state();
  writeUrl();

  // A hash edited by hand (or a pasted link) is read like a fresh load.
  window.addEventListener('hashchange', () => {
    if (location.hash === `#${packHash(stateToHash(latest))}`) return;
    const p = read(location.hash);
    for (const n of p.notices) figure.notify(n, 'warning');
    figure.setState(p.state);
  });
  return figure;
}
