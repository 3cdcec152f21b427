/**
 * The "Embed this figure" dialog (R³ and S³ apps): the `<iframe>` snippet for the current
 * state, with its width and height, checkboxes of the controls the current figure has, of
 * the views and plots it can show, and the figure's language. The snippet is rebuilt on every
 * change and can be copied. The sandbox is chosen in the dialog (see `SANDBOX`): isolated when
 * the site sends `Access-Control-Allow-Origin` (the dialog checks its own embed page), else the
 * same-origin form with its cost said next to it. Keyboard: focus moves into the dialog on open, the page behind it is
 * inert (a modal `<dialog>`), Escape closes it and focus returns to where it was.
 */
import { lang, LANGS, t, type Lang, type UiKey } from '../i18n';

export interface EmbedOptions {
  width: number;
  height: number;
  /** data-control ids of the controls to show (empty: none). */
  controls: string[];
  /** Views and plots to show (R³: basis, curvature, torsion; S³: body, omega). */
  plots: string[];
  /** The figure's language ('en' adds nothing to the URL). */
  lang?: Lang;
  /** The iframe's sandbox (default 'isolated'). */
  sandbox?: SandboxKind;
}

/**
 * The iframe sandboxes the dialog offers.
 * - `isolated`: the embed runs in an opaque origin and can never touch its host page, whatever
 *   the host's origin. Its scripts, styles and wasm are then cross-origin requests, so the site
 *   serving `embed.html` must send `Access-Control-Allow-Origin` (GitHub Pages and most CDNs
 *   do; `npm run preview` does).
 * - `same-origin`: adds `allow-same-origin`, which works on any static host but, on a host page
 *   of the same origin as the embed, lets the embed read and rewrite the host page (the
 *   sandbox is then void: browsers warn about this combination). Use it only on a host of
 *   another origin.
 */
export type SandboxKind = 'isolated' | 'same-origin';
export const SANDBOX: Record<SandboxKind, string> = {
  isolated: 'allow-scripts allow-popups allow-popups-to-escape-sandbox',
  'same-origin': 'allow-scripts allow-same-origin allow-popups allow-popups-to-escape-sandbox',
};

/** Whether the site serving `url` sends `Access-Control-Allow-Origin` (an isolated embed's
 * requests need it); false when it cannot tell. */
export async function servesCors(url: string): Promise<boolean> {
  try {
    const r = await fetch(url, { method: 'HEAD', cache: 'no-store' });
    return r.headers.has('access-control-allow-origin');
  } catch {
    return false;
  }
}

/** One checkbox of the dialog: a control (or view) id and its label. */
export interface EmbedChoice {
  id: string;
  label: string;
}

export interface EmbedDialogSpec {
  /** The embed page's absolute URL (…/embed.html, no query or hash). */
  base: string;
  /** The packed state hash (without '#'), read when the snippet is built. */
  hash(): string;
  /** The controls the figure has, in panel order. */
  controls: readonly EmbedChoice[];
  /** The views and plots the figure can show. */
  plots: readonly EmbedChoice[];
  defaults: EmbedOptions;
}

/** Iframe sizes accepted by the dialog (px). */
export const EMBED_SIZE = { min: 120, max: 4000 } as const;

const ID_RE = /^[A-Za-z0-9_-]{1,40}$/;
const attr = (text: string): string => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** The embed URL for a base (…/embed.html), a packed state hash and options. */
export function embedUrl(base: string, hash: string, o: EmbedOptions): string {
  const q = new URLSearchParams();
  // Always written, also when empty: no `controls` means the default controls.
  q.set('controls', o.controls.filter((c) => ID_RE.test(c)).join(','));
  const plots = o.plots.filter((c) => ID_RE.test(c));
  if (plots.length) q.set('plots', plots.join(','));
  if (o.lang && o.lang !== 'en') q.set('lang', o.lang);
  const query = q.toString().replace(/%2C/g, ',');
  return `${base}?${query}#${hash}`;
}

/** The iframe snippet for an embed URL base (…/embed.html), a packed state hash and options. */
export function embedSnippet(base: string, hash: string, o: EmbedOptions): string {
  const title = t('embed.frameTitle');
  return (
    `<iframe src="${attr(embedUrl(base, hash, o))}" width="${o.width}" height="${o.height}" style="border:0" title="${attr(title)}" ` +
    `loading="lazy" sandbox="${SANDBOX[o.sandbox ?? 'isolated']}"></iframe>`
  );
}

/**
 * The controls shown in a figure's panel (lil-gui controllers with a data-control id), labelled
 * "folder: name"; exports, Share and Embed are left out (an embed has none of them).
 */
export function figureControls(root: HTMLElement): EmbedChoice[] {
  const out: EmbedChoice[] = [];
  const seen = new Set<string>();
  for (const el of root.querySelectorAll<HTMLElement>('.lil-controller[data-control]')) {
    const id = el.dataset.control ?? '';
    if (!ID_RE.test(id) || seen.has(id) || /^(export-|share$)/.test(id)) continue;
    if (el.style.display === 'none' || el.classList.contains('hidden-by-sync')) continue;
    const name = el.querySelector('.lil-name')?.textContent?.trim() || id;
    const folder = el.parentElement?.closest('.lil-gui:not(.lil-root)')?.querySelector(':scope > .lil-title')?.textContent?.trim();
    seen.add(id);
    out.push({ id, label: folder ? `${folder}: ${name}` : name });
  }
  return out;
}

/** Reads a size field: a whole number in range, else the clamped value and a message. */
function readSize(input: HTMLInputElement, fallback: number): { value: number; message: string } {
  const raw = Number(input.value);
  const value = Number.isFinite(raw) && input.value.trim() !== '' ? Math.round(Math.max(EMBED_SIZE.min, Math.min(EMBED_SIZE.max, raw))) : fallback;
  const ok = Number.isInteger(raw) && raw === value && input.value.trim() !== '';
  return { value, message: ok ? '' : t('embed.sizeRange', { min: EMBED_SIZE.min, max: EMBED_SIZE.max, value }) };
}

export function openEmbedDialog(spec: EmbedDialogSpec): HTMLDialogElement {
  const opener = document.activeElement instanceof HTMLElement ? document.activeElement : null;
  const dialog = document.createElement('dialog');
  dialog.className = 'embed-dialog';
  const h = document.createElement('h2');
  h.id = 'embed-dialog-title';
  h.textContent = t('embed.dialogTitle');
  dialog.setAttribute('aria-labelledby', h.id);
  const intro = document.createElement('p');
  intro.textContent = t('embed.dialogIntro');
  const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls: string): HTMLElementTagNameMap[K] => {
    const e = document.createElement(tag);
    e.className = cls;
    return e;
  };
  const field = (label: UiKey, input: HTMLElement): HTMLLabelElement => {
    const l = document.createElement('label');
    l.append(document.createTextNode(t(label)), input);
    return l;
  };
  const num = (name: string, v: number): HTMLInputElement => {
    const i = document.createElement('input');
    i.type = 'number';
    i.name = name;
    i.min = String(EMBED_SIZE.min);
    i.max = String(EMBED_SIZE.max);
    i.step = '1';
    i.value = String(v);
    return i;
  };
  const width = num('width', spec.defaults.width);
  const height = num('height', spec.defaults.height);
  const sizes = el('div', 'embed-sizes');
  const langSel = document.createElement('select');
  langSel.name = 'lang';
  for (const l of LANGS) {
    const o = document.createElement('option');
    o.value = l;
    o.textContent = t(l === 'en' ? 'lang.en' : 'lang.zh');
    langSel.append(o);
  }
  langSel.value = spec.defaults.lang ?? lang();
  sizes.append(field('embed.width', width), field('embed.height', height), field('embed.lang', langSel));

  // The sandbox: isolated by default when this site sends the CORS header, which is checked
  // once the dialog is open (a user's own choice is kept).
  const sandboxSel = document.createElement('select');
  sandboxSel.name = 'sandbox';
  for (const k of Object.keys(SANDBOX) as SandboxKind[]) {
    const o = document.createElement('option');
    o.value = k;
    o.textContent = t(k === 'isolated' ? 'embed.sandboxIsolated' : 'embed.sandboxSameOrigin');
    sandboxSel.append(o);
  }
  sandboxSel.value = spec.defaults.sandbox ?? 'isolated';
  const sandboxNote = el('p', 'embed-sandbox-note');
  const sandboxBox = el('div', 'embed-sandbox');
  sandboxBox.append(field('embed.sandbox', sandboxSel), sandboxNote);
  let sandboxTouched = false;
  sandboxSel.addEventListener('change', () => (sandboxTouched = true));
  if (spec.defaults.sandbox === undefined) {
    void servesCors(spec.base).then((cors) => {
      if (sandboxTouched || !dialog.isConnected) return;
      sandboxSel.value = cors ? 'isolated' : 'same-origin';
      dialog.dataset.cors = cors ? '1' : '0';
      refresh();
    });
  }

  /** A fieldset of checkboxes; returns it and a reader of the checked ids. */
  const checks = (legend: UiKey, name: string, choices: readonly EmbedChoice[], chosen: readonly string[], bulk: boolean): [HTMLFieldSetElement, () => string[], HTMLInputElement[]] => {
    const fs = el('fieldset', `embed-${name}`);
    const lg = document.createElement('legend');
    lg.textContent = t(legend);
    fs.append(lg);
    const picked = new Set(chosen);
    const boxes = choices.map((c) => {
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.name = name;
      box.value = c.id;
      // A segment / joint slider is also chosen by its bare parameter key.
      box.checked = picked.has(c.id) || picked.has(c.id.replace(/^(segment|joint|seg)-/, ''));
      const l = document.createElement('label');
      l.append(box, document.createTextNode(c.label));
      return { box, l };
    });
    if (bulk && boxes.length > 1) {
      const bar = el('div', 'embed-bulk');
      const b = (key: UiKey, on: boolean): HTMLButtonElement => {
        const btn = document.createElement('button');
        btn.type = 'button';
        btn.textContent = t(key);
        btn.dataset.bulk = on ? 'all' : 'none';
        btn.addEventListener('click', () => {
          for (const x of boxes) x.box.checked = on;
          refresh();
        });
        return btn;
      };
      bar.append(b('embed.allControls', true), b('embed.noControls', false));
      fs.append(bar);
    }
    const list = el('div', 'embed-choices');
    list.append(...boxes.map((x) => x.l));
    fs.append(list);
    return [fs, () => boxes.filter((x) => x.box.checked).map((x) => x.box.value), boxes.map((x) => x.box)];
  };
  const [controlsFs, controls, controlBoxes] = checks('embed.controls', 'controls', spec.controls, spec.defaults.controls, true);
  const [plotsFs, plots, plotBoxes] = checks('embed.panes', 'plots', spec.plots, spec.defaults.plots, false);

  const out = document.createElement('textarea');
  out.readOnly = true;
  out.rows = 5;
  out.setAttribute('aria-label', t('embed.code'));
  const buttons = el('div', 'embed-buttons');
  const copy = document.createElement('button');
  copy.type = 'button';
  copy.textContent = t('embed.copy');
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = t('embed.close');
  const status = document.createElement('span');
  status.className = 'embed-status';
  status.setAttribute('role', 'status');
  buttons.append(copy, close, status);

  function refresh(): void {
    const w = readSize(width, spec.defaults.width);
    const hh = readSize(height, spec.defaults.height);
    status.textContent = w.message || hh.message;
    const sandbox: SandboxKind = sandboxSel.value === 'same-origin' ? 'same-origin' : 'isolated';
    sandboxNote.textContent = t(sandbox === 'isolated' ? 'embed.sandboxIsolatedNote' : 'embed.sandboxSameOriginNote');
    out.value = embedSnippet(spec.base, spec.hash(), { width: w.value, height: hh.value, controls: controls(), plots: plots(), lang: langSel.value === 'zh' ? 'zh' : 'en', sandbox });
  }
  for (const i of [width, height, langSel, sandboxSel, ...controlBoxes, ...plotBoxes]) {
    i.addEventListener('input', refresh);
    i.addEventListener('change', refresh);
  }
  copy.addEventListener('click', () => {
    out.focus();
    out.select();
    const manual = (): void => void (status.textContent = t('embed.copyByHand'));
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(out.value).then(() => (status.textContent = t('embed.copied')), manual);
    else manual();
  });
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => {
    dialog.remove();
    if (opener?.isConnected) opener.focus();
  });
  dialog.append(h, intro, sizes, sandboxBox, controlsFs, plotsFs, out, buttons);
  if (spec.plots.length === 0) plotsFs.hidden = true;
  document.body.appendChild(dialog);
  refresh();
  // showModal makes the rest of the page inert (Tab stays in the dialog) and Escape closes it.
  dialog.showModal();
  width.focus();
  return dialog;
}
