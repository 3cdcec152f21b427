/**
 * The "Embed this figure" dialog: the `<iframe>` snippet for the current state, with its
 * width, height and the controls to show, ready to copy into a host page.
 */
export interface EmbedOptions {
  width: number;
  height: number;
  controls: string[];
  plots: string[];
}

/** The iframe snippet for an embed URL base (…/embed.html), a packed state hash and options. */
export function embedSnippet(base: string, hash: string, o: EmbedOptions): string {
  const q = new URLSearchParams();
  if (o.controls.length) q.set('controls', o.controls.join(','));
  if (o.plots.length) q.set('plots', o.plots.join(','));
  const query = q.toString().replace(/%2C/g, ',');
  const src = `${base}${query ? `?${query}` : ''}#${hash}`;
  const attr = (t: string): string => t.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return `<iframe src="${attr(src)}" width="${o.width}" height="${o.height}" style="border:0" title="Shape Splines figure" loading="lazy" sandbox="allow-scripts allow-same-origin allow-popups allow-popups-to-escape-sandbox"></iframe>`;
}

export function openEmbedDialog(base: string, hash: () => string, defaults: EmbedOptions): HTMLDialogElement {
  const dialog = document.createElement('dialog');
  dialog.className = 'embed-dialog';
  dialog.setAttribute('aria-label', 'Embed this figure');
  const h = document.createElement('h2');
  h.textContent = 'Embed this figure';
  const field = (label: string, input: HTMLInputElement): HTMLLabelElement => {
    const l = document.createElement('label');
    l.append(document.createTextNode(label), input);
    return l;
  };
  const num = (v: number): HTMLInputElement => {
    const i = document.createElement('input');
    i.type = 'number';
    i.min = '120';
    i.max = '4000';
    i.value = String(v);
    return i;
  };
  const width = num(defaults.width);
  const height = num(defaults.height);
  const controls = document.createElement('input');
  controls.type = 'text';
  controls.value = defaults.controls.join(',');
  controls.name = 'controls';
  const plots = document.createElement('input');
  plots.type = 'text';
  plots.value = defaults.plots.join(',');
  plots.placeholder = 'basis,curvature,torsion';
  const out = document.createElement('textarea');
  out.readOnly = true;
  out.setAttribute('aria-label', 'Embed code');
  const copy = document.createElement('button');
  copy.type = 'button';
  copy.textContent = 'Copy';
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Close';
  const status = document.createElement('span');
  status.setAttribute('role', 'status');
  const list = (t: string): string[] => t.split(',').map((x) => x.trim()).filter((x) => /^[A-Za-z0-9_-]{1,40}$/.test(x));
  const refresh = (): void => {
    out.value = embedSnippet(base, hash(), {
      width: Math.max(120, Math.min(4000, Number(width.value) || defaults.width)),
      height: Math.max(120, Math.min(4000, Number(height.value) || defaults.height)),
      controls: list(controls.value),
      plots: list(plots.value),
    });
  };
  for (const i of [width, height, controls, plots]) i.addEventListener('input', refresh);
  copy.addEventListener('click', () => {
    out.select();
    const ok = (): void => void (status.textContent = ' Copied.');
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(out.value).then(ok, () => (status.textContent = ' Select the text and copy it.'));
  });
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.append(h, field('Width', width), field('Height', height), field('Controls', controls), field('Plots', plots), out, copy, close, status);
  document.body.appendChild(dialog);
  refresh();
  dialog.showModal();
  return dialog;
}
