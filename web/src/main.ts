/**
 * Entry of the app page. The hash chooses the space: `space=s3` mounts the S³ app (curves of
 * unit quaternions), anything else the R³ app. The header's tabs switch between them, each
 * remembering its last link for the session; a hash that changes the space reloads the page
 * into the other app.
 */
import { loadTables, stripHashLang, t } from './i18n';
import { mountApp } from './pages/app';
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

const space = spaceOf(location.hash);
document.body.dataset.space = space;

// Registered before the app's own listener, so that a link into the other space does not
// reach it: the page reloads into the other app instead.
window.addEventListener('hashchange', (e) => {
  if (spaceOf(location.hash) === space) return;
  e.stopImmediatePropagation();
  location.reload();
});

const tabs = document.querySelector<HTMLElement>('.space-tabs');
tabs?.setAttribute('aria-label', t('tabs.label'));
for (const tab of document.querySelectorAll<HTMLAnchorElement>('[data-space-tab]')) {
  const target = tab.dataset.spaceTab as Space;
  tab.textContent = t(target === 's3' ? 'tabs.s3' : 'tabs.r3');
  if (target === space) tab.setAttribute('aria-current', 'page');
  tab.addEventListener('click', (e) => {
    e.preventDefault();
    if (target === space) return;
    remember(space, location.hash);
    const hash = recall(target);
    history.replaceState(null, '', hash === '' ? location.pathname + location.search : hash);
    location.reload();
  });
}

catchUncaught();
const root = document.getElementById('app')!;
// The figure is exposed to scripts as `window.shapeSplinesFigure` (figure/exposeFigure.ts, loaded
// beside the figure rather than with this entry): the contract and its scripting handle.
const scripting = import('./figure/exposeFigure');
const started: Promise<unknown> =
  space === 's3'
    ? Promise.all([import('./pages/s3app').then((m) => m.mountS3App(root)), scripting]).then(([app, { exposeFigure }]) => {
        window.shapeSplinesFigure = exposeFigure(app);
      })
    : Promise.all([mountApp(root), scripting]).then(([app, { exposeFigure }]) => {
        window.shapeSplinesFigure = exposeFigure(app);
      });
started.then(
  () => {
    document.body.dataset.ready = 'true';
  },
  (e: unknown) => {
    const msg = e instanceof Error ? e.message : String(e);
    window.shapeSplinesError = msg;
    const box = document.createElement('div');
    box.className = 'fatal';
    box.setAttribute('role', 'alert');
    box.textContent = t('app.fatal', { msg });
    root.prepend(box);
    document.body.dataset.ready = 'error';
  },
);
