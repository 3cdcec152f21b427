/**
 * Entry of the app page. The hash chooses the space: `space=s3` mounts the S³ app (curves of
 * unit quaternions), anything else the R³ app. The header's tabs switch between them, each
 * remembering its last link for the session. A tab, a link or a step back / forward that
 * changes the space swaps the apps in place (no reload): the old figure is destroyed through
 * the Figure contract, the other mounted, and the chrome (tabs, title, summary,
 * `<body data-space>`, `window.shapeSplinesFigure`) follows.
 */
import { loadTables, stripHashLang, t } from './i18n';
import type { R3FigureHandle } from './figure/mountR3';
import type { S3FigureHandle } from './figure/mountS3';
import { mountApp } from './pages/app';
import type { AppPage } from './pages/urlSync';
import { unpackHash } from './state/link';
import { isS3Hash } from './state/space';
import './s3.css';
import { catchUncaught } from './ui/pageErrors';

declare global {
  interface Window {
    /** Why the app could not start (set with `<body data-ready="error">`). */
    shapeSplinesError?: string;
  }
}

// The page's language tables (Chinese is a chunk of its own) before anything is rendered.
await loadTables();

type Space = 'r3' | 's3';
const spaceOf = (hash: string): Space => (isS3Hash(unpackHash(stripHashLang(hash)).hash) ? 's3' : 'r3');
const DEFAULT_HASH: Record<Space, string> = { r3: '', s3: '#space=s3&v=1' };
const remember = (space: Space, hash: string): void => {
  try {
    sessionStorage.setItem(`shape-splines-hash-${space}`, hash);
  } catch {
    // Storage may be unavailable (private mode): the tabs then open the default scenes.
  }
};
const recall = (space: Space): string => {
  try {
    return sessionStorage.getItem(`shape-splines-hash-${space}`) ?? DEFAULT_HASH[space];
  } catch {
    return DEFAULT_HASH[space];
  }
};

type Mounted = AppPage<R3FigureHandle> | AppPage<S3FigureHandle>;
const root = document.getElementById('app')!;
const tabs = [...document.querySelectorAll<HTMLAnchorElement>('[data-space-tab]')];
// The figure is exposed to scripts as `window.shapeSplinesFigure` (figure/exposeFigure.ts, loaded
// beside the figure rather than with this entry): the contract and its scripting handle.
const scripting = import('./figure/exposeFigure');

/** The space the page is to show, the app mounted (of `shown`'s space), and the queue of swaps. */
let wanted: Space = spaceOf(location.hash);
let shown: Space | undefined;
let app: Mounted | undefined;
let swaps: Promise<void> = Promise.resolve();

/** Mounts the app of `space` (the page's chrome follows); the fatal box when it cannot start. */
async function mount(space: Space): Promise<void> {
  shown = space;
  document.body.dataset.space = space;
  for (const tab of tabs) {
    if (tab.dataset.spaceTab === space) tab.setAttribute('aria-current', 'page');
    else tab.removeAttribute('aria-current');
  }
  try {
    const [page, { exposeFigure }] = await Promise.all([space === 's3' ? import('./pages/s3app').then((m) => m.mountS3App(root)) : mountApp(root), scripting]);
    app = page;
    window.shapeSplinesFigure = space === 's3' ? exposeFigure((page as AppPage<S3FigureHandle>).figure) : exposeFigure((page as AppPage<R3FigureHandle>).figure);
    document.body.dataset.ready = 'true';
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    window.shapeSplinesError = msg;
    const box = document.createElement('div');
    box.className = 'fatal';
    box.setAttribute('role', 'alert');
    box.textContent = t('app.fatal', { msg });
    root.prepend(box);
    document.body.dataset.ready = 'error';
  }
}

/** Swaps the page's app for the one of `wanted` (in place: no reload), after any swap under way. */
function follow(): void {
  swaps = swaps.then(async () => {
    if (shown === wanted) return;
    // The old figure goes through the contract (wasm, GPU, listeners freed); its link is kept.
    if (app && shown) remember(shown, app.close());
    app = undefined;
    window.shapeSplinesFigure = undefined;
    delete document.body.dataset.ready;
    root.querySelector('.fatal')?.remove();
    await mount(wanted);
  });
}

// Registered before the apps' own listeners: a link into the other space (typed, followed, or
// reached by back / forward) does not reach the app of this one, which is swapped instead.
const onHash = (e: Event): void => {
  const space = spaceOf(location.hash);
  if (space === wanted && space === shown && app) return;
  e.stopImmediatePropagation();
  if (space === wanted) return;
  wanted = space;
  follow();
};
window.addEventListener('hashchange', onHash);
window.addEventListener('popstate', onHash);

document.querySelector('.space-tabs')?.setAttribute('aria-label', t('tabs.label'));
for (const tab of tabs) {
  const target = tab.dataset.spaceTab as Space;
  tab.textContent = t(target === 's3' ? 'tabs.s3' : 'tabs.r3');
  tab.addEventListener('click', (e) => {
    e.preventDefault();
    if (target === wanted) return;
    // The current entry keeps this space's latest link; the new one opens the other's last.
    app?.flush();
    if (app && shown) remember(shown, location.hash);
    const hash = recall(target);
    history.pushState(null, '', hash === '' ? location.pathname + location.search : hash);
    wanted = target;
    follow();
  });
}

catchUncaught();
void mount(wanted);
