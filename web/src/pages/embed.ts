/**
 * The embed page (`embed.html?controls=…&plots=…&lang=…#<state>`): the R³ figure, or the S³
 * figure for an S³ state (`space=s3`), with minimal chrome — its few chosen controls, optional
 * views and plots and an "Open in Shape Splines" link carrying the exact state and language —
 * filling whatever iframe it is in and following its resizes. It never navigates its host
 * (the link opens a new tab) and reads nothing from it; several embeds on one page share
 * nothing.
 *
 * Query options:
 * - `controls` — comma-separated data-control ids (R³ default: the family's global and segment
 *   shape parameters; S³ default: the kind's shape parameters, Play and t); empty: none.
 * - `plots` — views and plots to show (default none). R³: basis, curvature, torsion.
 *   S³: body (the orientation view), omega (the |ω(t)| plot).
 * - `lang` — `zh` for Chinese chrome (also read from the hash, like the app).
 *
 * In a frame, the embed speaks the `postMessage` protocol of `embedMessages.ts` with its
 * parent (ready, content height, every state change; getState and setState).
 */
import { applyDocumentLang, pageLink, stripHashLang, t } from '../i18n';
import { packHash, unpackHash } from '../state/link';
import { langNotice, loadLinkTables, noticeText, type LinkNotice } from '../state/notice';
import { connectParent, type Connection } from './embedMessages';
import { isS3Hash } from '../state/space';
import type { R3FigureHandle } from '../figure/mountR3';
import type { S3FigureHandle } from '../figure/mountS3';

/** The embedded figure under the Figure contract. */
export type Embedded = { space: 'r3'; figure: R3FigureHandle } | { space: 's3'; figure: S3FigureHandle };

export const R3_PLOTS = ['basis', 'curvature', 'torsion'] as const;
export const S3_PANES = ['body', 'omega'] as const;

const ID_RE = /^[A-Za-z0-9_-]{1,40}$/;
/** A comma-separated list of ids from the query (malformed entries dropped); undefined when absent. */
const idList = (query: URLSearchParams, name: string): string[] | undefined => {
  const raw = query.get(name);
  if (raw === null) return undefined;
  return raw
    .split(',')
    .map((c) => c.trim())
    .filter((c) => ID_RE.test(c));
};

export async function mountEmbed(root: HTMLElement): Promise<Embedded> {
  applyDocumentLang();
  document.title = t('embed.frameTitle');
  const title = root.querySelector('#embed-title');
  if (title) title.textContent = t('embed.frameTitle');
  const query = new URLSearchParams(location.search);
  const unpacked = unpackHash(stripHashLang(location.hash));
  const link = root.querySelector<HTMLAnchorElement>('#open-in-app')!;
  link.textContent = t('embed.open');
  link.title = t('embed.openTitle');
  // The app reads `lang` from the query: the link carries the embed's language.
  const setLink = (hash: string): void => {
    link.href = pageLink('./index.html', packHash(hash));
  };
  const host = root.querySelector<HTMLElement>('#figure')!;
  const controls = idList(query, 'controls');
  const plots = idList(query, 'plots') ?? [];
  document.body.dataset.space = isS3Hash(unpacked.hash) ? 's3' : 'r3';
  // The layout's classes before the figure mounts (style.css): it frames its camera in it.
  host.classList.toggle('no-controls', controls?.length === 0);
  host.classList.toggle('no-plots', isS3Hash(unpacked.hash) ? !plots.includes('omega') : !plots.some((p) => (R3_PLOTS as readonly string[]).includes(p)));
  if (isS3Hash(unpacked.hash)) {
    const figure = await mountS3(host, unpacked, controls, plots, setLink);
    return { space: 's3', figure };
  }
  const figure = await mountR3(host, unpacked, controls, plots, setLink);
  return { space: 'r3', figure };
}

type Unpacked = ReturnType<typeof unpackHash>;

async function mountR3(host: HTMLElement, unpacked: Unpacked, controls: string[] | undefined, plotIds: string[], setLink: (hash: string) => void): Promise<R3FigureHandle> {
  // The link tables too: a parent's setState is answered with its notices' text at once.
  const [{ loadShapeSplines }, { mountR3 }, { hashToState, stateToHash }] = await Promise.all([
    import('../core/api'),
    import('../figure/mountR3'),
    import('../state/url'),
    loadLinkTables(),
  ]);
  const { registry } = await loadShapeSplines();
  const parsed = hashToState(unpacked.hash, registry);
  if (unpacked.notice) parsed.notices.unshift(unpacked.notice);
  const lang = langNotice(location.hash);
  if (lang) parsed.notices.unshift(lang);
  const family = registry.familyOrDefault(parsed.state.family);
  const defaults = [...registry.scoped(family, parsed.state.degree, 'global'), ...registry.scoped(family, parsed.state.degree, 'segment')].map((p) => p.key);
  const plots = plotIds.filter((p): p is (typeof R3_PLOTS)[number] => (R3_PLOTS as readonly string[]).includes(p));
  let connection: Connection | undefined;
  const handle = await mountR3(host, {
    initial: parsed.state,
    notices: parsed.notices,
    controls: controls ?? defaults,
    plots,
    frameCamera: !new URLSearchParams(unpacked.hash).has('cam'),
    onChange: (s, final) => {
      setLink(stateToHash(s));
      connection?.changed(final);
    },
  });
  // An embed is its frame's only figure: never suspended.
  const figure = handle.inner!;
  figure.root.classList.add('embedded');
  if (plots.length === 0) figure.root.classList.add('no-plots');
  if (controls?.length === 0) figure.root.classList.add('no-controls');
  controlsToggle(figure.root);
  placeTray(figure.root);
  setLink(stateToHash(figure.state()));
  connection = connectParent({
    space: 'r3',
    getState: () => stateToHash(figure.state()),
    setState: (hash) => {
      const u = unpackHash(hash);
      const p = hashToState(u.hash, registry);
      handle.setState(p.state, !new URLSearchParams(u.hash).has('cam'));
      setLink(stateToHash(figure.state()));
      return shown(figure, u.notice ? [u.notice, ...p.notices] : p.notices);
    },
  });
  return handle;
}

async function mountS3(host: HTMLElement, unpacked: Unpacked, controls: string[] | undefined, plotIds: string[], setLink: (hash: string) => void): Promise<S3FigureHandle> {
  const [{ loadS3 }, { mountS3 }, { s3Env }, { hashToS3State, s3StateToHash }] = await Promise.all([
    import('../core/s3api'),
    import('../figure/mountS3'),
    import('../presets_s3'),
    import('../state/s3'),
    loadLinkTables(),
  ]);
  const api = await loadS3();
  const env = s3Env(api);
  const parsed = hashToS3State(unpacked.hash, env);
  if (unpacked.notice) parsed.notices.unshift(unpacked.notice);
  const lang = langNotice(location.hash);
  if (lang) parsed.notices.unshift(lang);
  const s = parsed.state;
  const specs = api.params(s.kind, s.kind === 'spline' ? 2 : s.points.length);
  const defaults = [...specs.map((p) => (s.kind === 'spline' ? `seg-${p.key}` : p.key)), 'play', 't'];
  const showOmega = plotIds.includes('omega');
  let connection: Connection | undefined;
  const handle = await mountS3(host, {
    initial: s,
    notices: parsed.notices,
    controls: controls ?? defaults,
    plots: showOmega ? ['omega'] : [],
    body: plotIds.includes('body'),
    frameCamera: !new URLSearchParams(unpacked.hash).has('cam'),
    onChange: (st, final) => {
      setLink(s3StateToHash(st));
      connection?.changed(final);
    },
  });
  // An embed is its frame's only figure: never suspended.
  const figure = handle.inner!;
  figure.root.classList.add('embedded');
  if (!showOmega) figure.root.classList.add('no-plots');
  if (controls?.length === 0) figure.root.classList.add('no-controls');
  controlsToggle(figure.root);
  placeTray(figure.root);
  setLink(s3StateToHash(figure.state()));
  connection = connectParent({
    space: 's3',
    getState: () => s3StateToHash(figure.state()),
    setState: (hash) => {
      const u = unpackHash(hash);
      const p = hashToS3State(u.hash, env);
      handle.setState(p.state, !new URLSearchParams(u.hash).has('cam'));
      setLink(s3StateToHash(figure.state()));
      return shown(figure, u.notice ? [u.notice, ...p.notices] : p.notices);
    },
  });
  return handle;
}

/**
 * The button that folds the side panel (controls and plots) in frames below 320 × 240, where
 * it would cover the figure (style.css: the button shows only there; from 320 × 240 up the
 * panel is a column beside the views). Opened, the panel floats over the figure; Escape in it
 * closes it. None when the embed shows neither controls nor plots.
 */
function controlsToggle(root: HTMLElement): void {
  const side = root.querySelector<HTMLElement>('.side');
  if (!side || (root.classList.contains('no-controls') && root.classList.contains('no-plots'))) return;
  side.id = 'embed-side';
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'embed-controls-toggle';
  button.textContent = t('embed.toggle');
  button.setAttribute('aria-controls', side.id);
  button.setAttribute('aria-expanded', 'false');
  const open = (on: boolean): void => {
    root.classList.toggle('controls-open', on);
    button.setAttribute('aria-expanded', String(on));
  };
  button.addEventListener('click', () => open(!root.classList.contains('controls-open')));
  // Capture: lil-gui's fields stop the keys they hear.
  side.addEventListener(
    'keydown',
    (e) => {
      if (e.key !== 'Escape' || !root.classList.contains('controls-open')) return;
      open(false);
      button.focus();
    },
    true,
  );
  root.appendChild(button);
}

/**
 * Where an embed shows its messages: in the side panel's tray when the side is a column beside
 * the views (controls or a plot shown); otherwise in a strip under the views, which covers
 * nothing (a side with nothing in it is hidden). Below 320 × 240 the tray folds with the panel.
 */
function placeTray(root: HTMLElement): void {
  const tray = root.querySelector('.messages');
  if (tray && root.classList.contains('no-controls') && root.classList.contains('no-plots')) root.append(tray);
}

/** Shows a state's notices in the figure (as a link's are) and returns their text. */
function shown(figure: { notify(message: string, kind?: 'error' | 'info' | 'warning'): void }, notices: readonly LinkNotice[]): string[] {
  const texts = notices.map(noticeText);
  notices.forEach((n, i) => figure.notify(texts[i]!, n.kind));
  return texts;
}
