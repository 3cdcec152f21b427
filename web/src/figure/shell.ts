/**
 * The frame both figures (R³ and S³) are built in: the DOM skeleton (views, side panel, plots,
 * the message tray at the top of the side panel), the notices (the link's at once), the sets legend over the first view, the
 * ways in for a state file (file picker and drag-and-drop, with its messages) and the PNG
 * export of a view. A figure fills the panel host, the plots and the views; the shell owns the
 * rest and removes it all on `destroy`.
 */
import { errorMessage } from '../i18n/errors';
import { t } from '../i18n';
import { download } from '../export/download';
import { loadLinkTables, noticeText, type LinkNotice } from '../state/notice';
import { acceptStateFiles } from '../ui/fileDrop';
import { Notices } from '../ui/notices';
import { SET_COLORS } from '../ui/palette';

export interface ShellOptions<S> {
  /** The figure's class next to `figure` ('r3-figure', 's3-figure'). */
  kind: string;
  /** The views, in order (the first carries the legend); `wrap`: a class for a box around them. */
  views: readonly { className: string; label: string; hidden?: boolean }[];
  wrap?: string;
  /** Boxes of the side panel between the parameter panel and the plots (the S³ analysis). */
  side?: readonly HTMLElement[];
  /** What was wrong with the link, shown at once (the link tables loaded: `loadLinkTables`). */
  notices?: readonly LinkNotice[];
  /** Largest state file read. */
  maxFileBytes: number;
  /** Reads a state file's text: the state, or why it cannot be read. */
  parse(text: string): ParseResult<S> | Promise<ParseResult<S>>;
  /** Takes an opened file's state; false (the state kept) when it cannot be drawn. */
  open(state: S): boolean;
}

/** A state file's reading: its state and notices, or why it cannot be read. */
export type ParseResult<S> = { ok: true; state: S; notices: readonly LinkNotice[] } | { ok: false; error: string };

export interface FigureShell {
  readonly root: HTMLElement;
  /** The views' sections, in the order of the options. */
  readonly views: readonly HTMLElement[];
  readonly panelHost: HTMLElement;
  readonly plots: HTMLElement;
  readonly notices: Notices;
  /** The hidden file picker (the panel's Open clicks it). */
  readonly fileInput: HTMLInputElement;
  /**
   * The legend over the first view: one line per parameter set in its colour, the active one
   * marked; hidden for a single set (redrawn only when a line or the active set changed).
   */
  showLegend(lines: readonly string[], active: number): void;
  /** Downloads a PNG of a view: rendered and read back in the same task (the drawing buffer is not preserved). */
  png(view: { renderer: { domElement: HTMLCanvasElement }; renderNow(): void }, name: string): void;
  /** Drops the notices' timers and removes the figure's DOM. */
  destroy(): void;
}

const el = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string): HTMLElementTagNameMap[K] => {
  const e = document.createElement(tag);
  e.className = className;
  return e;
};

/** Builds the shell in `host`. */
export function figureShell<S>(host: HTMLElement, opts: ShellOptions<S>): FigureShell {
  const root = el('div', `figure ${opts.kind}`);
  const main = el('div', 'layout');
  const views = opts.views.map((v) => {
    const section = el('section', v.className);
    section.setAttribute('aria-label', v.label);
    if (v.hidden) section.hidden = true;
    return section;
  });
  let box: HTMLElement[] = views;
  if (opts.wrap) {
    const wrap = el('div', opts.wrap);
    wrap.append(...views);
    box = [wrap];
  }
  const side = el('aside', 'side');
  side.setAttribute('aria-label', t('figure.side'));
  const panelHost = el('div', 'panel');
  const plots = el('div', 'plots');
  // The message tray heads the side panel: beside the views (below them on a phone), never
  // over a curve, and a notice coming or going never resizes a view.
  const messages = el('div', 'messages');
  side.append(messages, panelHost, ...(opts.side ?? []), plots);
  main.append(...box, side);
  root.append(main);
  host.appendChild(root);
  const notices = new Notices(messages);
  const legend = el('ol', 'set-legend');
  legend.setAttribute('aria-label', t('figure.setsLegend'));
  views[0]!.appendChild(legend);
  for (const n of opts.notices ?? []) notices.show(noticeText(n), n.kind, n.kind === 'info' ? 9000 : 0);
  let legendText = '';
  let destroyed = false;

  /** Reads a dropped or picked state file and hands its state to the figure, saying how it went. */
  async function openFile(file: File): Promise<void> {
    const say = (message: string, kind: 'error' | 'info' | 'warning' = 'error', ms?: number): void =>
      notices.show(t('figure.fileMessage', { file: file.name, message }), kind, ms);
    let text: string;
    try {
      text = await file.text();
    } catch (e) {
      say(errorMessage(e));
      return;
    }
    if (destroyed) return;
    const result = await opts.parse(text);
    if (destroyed) return;
    if (!result.ok) say(result.error);
    else if (!opts.open(result.state)) say(t('io.notDrawable'));
    else {
      if (result.notices.length) await loadLinkTables();
      for (const n of result.notices) say(noticeText(n), n.kind, 0);
      notices.show(t('figure.opened', { file: file.name }), 'info');
    }
  }

  return {
    root,
    views,
    panelHost,
    plots,
    notices,
    fileInput: acceptStateFiles(root, notices, opts.maxFileBytes, openFile),
    showLegend(lines, active) {
      const text = `${lines.join('\n')}|${active}`;
      if (text === legendText) return;
      legendText = text;
      legend.replaceChildren(
        ...lines.map((line, i) => {
          const li = document.createElement('li');
          li.style.setProperty('--set-color', SET_COLORS[i]!);
          li.classList.toggle('active', i === active);
          li.textContent = line;
          return li;
        }),
      );
      legend.hidden = lines.length === 0;
    },
    png(view, name) {
      view.renderNow();
      view.renderer.domElement.toBlob((b) => (b ? download(name, b) : notices.show(t('figure.noCapture'), 'error')), 'image/png');
    },
    destroy() {
      destroyed = true;
      notices.dispose();
      root.remove();
    },
  };
}
