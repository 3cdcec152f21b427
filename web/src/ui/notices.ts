/**
 * The message area: dismissible notices (errors, link problems, confirmations) and the
 * persistent warnings of the current parameters. Text only: nothing is inserted as HTML.
 */
import { t } from '../i18n';

export type NoticeKind = 'error' | 'info' | 'warning';

export class Notices {
  private readonly list: HTMLElement;
  private readonly warnings: HTMLElement;
  /** The fade-out timers of info notices (cleared by `dispose`). */
  private readonly timers = new Set<number>();

  /** `withWarnings: false` for a message area without the persistent warnings (the page's own). */
  constructor(root: HTMLElement, { withWarnings = true } = {}) {
    this.warnings = document.createElement('div');
    this.warnings.className = 'warnings';
    this.warnings.setAttribute('role', 'status');
    this.warnings.setAttribute('aria-live', 'polite');
    this.list = document.createElement('div');
    this.list.className = 'notices';
    this.list.setAttribute('role', 'log');
    this.list.setAttribute('aria-live', 'polite');
    if (withWarnings) root.append(this.warnings);
    root.append(this.list);
  }

  /**
   * Adds a dismissible notice; info notices fade after `ttl` ms (errors stay). One message per
   * cause: a notice with the same text, or with the same `cause` (e.g. 'preset'), replaces the
   * old one, and at most six are shown (the oldest goes first: a link with several problems
   * says each).
   */
  show(message: string, kind: NoticeKind = 'info', ttl = kind === 'info' ? 4000 : 0, cause?: string): void {
    for (const old of [...this.list.children] as HTMLElement[]) {
      if (old.dataset.message === message || (cause !== undefined && old.dataset.cause === cause)) old.remove();
    }
    const item = document.createElement('div');
    item.className = `notice notice-${kind}`;
    item.dataset.kind = kind;
    item.dataset.message = message;
    if (cause !== undefined) item.dataset.cause = cause;
    const text = document.createElement('span');
    text.textContent = message;
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'notice-close';
    close.textContent = '×';
    close.setAttribute('aria-label', t('notices.dismiss'));
    close.addEventListener('click', () => item.remove());
    item.append(text, close);
    this.list.appendChild(item);
    while (this.list.childElementCount > 6) this.list.firstElementChild?.remove();
    if (ttl > 0) {
      const timer = window.setTimeout(() => {
        this.timers.delete(timer);
        item.remove();
      }, ttl);
      this.timers.add(timer);
    }
  }

  /** Replaces the persistent warnings (one line each). */
  setWarnings(lines: readonly string[]): void {
    this.warnings.replaceChildren(
      ...lines.map((l) => {
        const d = document.createElement('div');
        d.className = 'warning';
        d.textContent = `⚠ ${l}`;
        return d;
      }),
    );
  }

  clear(): void {
    this.list.replaceChildren();
  }

  /** Clears the pending fade-out timers (the figure is being destroyed). */
  dispose(): void {
    for (const timer of this.timers) clearTimeout(timer);
    this.timers.clear();
  }
}
