/**
 * What the R³ and the S³ panel share in their look (styled in `panel.css`): the panel filling
 * the side column, a shape parameter's name as its thesis symbol with its range beside it, the
 * phone layout's folded groups, and the projector-mode toggle.
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { t } from '../i18n';

/** The width below which the figure stacks its view above its panel (as in style.css). */
export const PHONE_QUERY = '(max-width: 760px)';

/** Makes the panel fill its column instead of lil-gui's fixed default width, with the sizes of
 * `panel.css` (lil-gui's own touch sizes, 28 px, are below a finger's 40). */
export function fillWidth(gui: GUI): void {
  gui.domElement.style.setProperty('--width', '100%');
  gui.domElement.style.width = '100%';
  gui.domElement.classList.remove('lil-allow-touch-styles');
}

/**
 * Names controller `c` by a thesis symbol (`symbol`, set in the symbol's type) followed by a
 * quieter `detail` (its range); the text is the same as `name(symbol + detail)`.
 */
export function symbolName(c: Controller, symbol: string, detail: string): Controller {
  c.name(`${symbol}${detail}`);
  const s = document.createElement('span');
  s.className = 'param-symbol';
  s.textContent = symbol;
  const d = document.createElement('span');
  d.className = 'param-range';
  d.textContent = detail;
  c.$name.replaceChildren(s, d);
  return c;
}

/**
 * On a phone-sized screen, folds every group of `gui` but those in `open` (the shape
 * parameters: the figure's current task), so that the view and the task's sliders share the
 * first screen; the groups stay one tap away.
 */
export function foldForPhone(gui: GUI, open: readonly GUI[]): void {
  if (typeof matchMedia !== 'function' || !matchMedia(PHONE_QUERY).matches) return;
  for (const f of gui.foldersRecursive()) if (!open.includes(f)) f.close();
}

/** Unfolds every group but the export menu (a panel reduced to a few controls shows them all). */
export function unfoldAll(gui: GUI): void {
  for (const f of gui.foldersRecursive()) if (!f.domElement.querySelector(':scope > .lil-children > [data-control^="export-"]')) f.open();
}

/** Adds the projector-mode checkbox (data-control `projector`) to `folder`. */
export function addProjectorToggle(folder: GUI, model: Record<string, unknown>, onChange: (on: boolean) => void): Controller {
  model.projector = false;
  const c = folder
    .add(model, 'projector')
    .name(t('panel.projector'))
    .onChange((v: boolean) => onChange(v));
  c.domElement.dataset.control = 'projector';
  c.domElement.title = t('panel.projectorTitle');
  return c;
}
