/**
 * The URL side of a page (the R³ app and the S³ app share it): reading a link (language field
 * removed, compressed payloads inflated, field-by-field notices), writing the state back
 * (debounced `history.replaceState`), and the Share action. Each page supplies its own
 * parser and encoder.
 */
import { stripHashLang, t } from '../i18n';
import { packHash, unpackHash } from '../state/link';
import { langNotice, loadLinkTables, noticeText, type LinkNotice } from '../state/notice';

export const URL_DEBOUNCE_MS = 250;

export interface Parsed<S> {
  state: S;
  notices: LinkNotice[];
}

/** Shows a link's notices in the page's language, each as its kind (info or warning). */
export function showNotices(notices: readonly LinkNotice[], notify: (message: string, kind: 'info' | 'warning') => void): void {
  if (notices.length) void loadLinkTables().then(() => notices.forEach((n) => notify(noticeText(n), n.kind)));
}

/** An app mounted in the page (the R³ or the S³ one), which the space tabs swap in place (main.ts). */
export interface AppPage<F> {
  readonly figure: F;
  /** Writes the latest state to the URL now. */
  flush(): void;
  /** Destroys the figure and drops the app's listeners and due write; returns its last link. */
  close(): string;
}

/** The `AppPage` of a mounted figure, its URL state and its hashchange listener. */
export function appPage<F extends { destroy(): unknown }, S>(figure: F, url: UrlSync<S>, onHash: () => void): AppPage<F> {
  window.addEventListener('hashchange', onHash);
  return {
    figure,
    flush: () => url.write(),
    close() {
      window.removeEventListener('hashchange', onHash);
      url.cancel();
      figure.destroy();
      return url.current();
    },
  };
}

export class UrlSync<S> {
  private latest: S | undefined;
  private timer = 0;

  constructor(
    private readonly parse: (readable: string) => Parsed<S>,
    private readonly encode: (s: S) => string,
  ) {}

  /** The readable hash of a link (`lang` removed, a compressed payload inflated). */
  readable(hash: string): string {
    return unpackHash(stripHashLang(hash)).hash;
  }

  /** Parses a link; a damaged compressed payload adds its notice first. */
  read(hash: string): Parsed<S> {
    const unpacked = unpackHash(stripHashLang(hash));
    const p = this.parse(unpacked.hash);
    if (unpacked.notice) p.notices.unshift(unpacked.notice);
    const lang = langNotice(hash);
    if (lang) p.notices.unshift(lang);
    return p;
  }

  /** Whether the link sets the camera (otherwise the figure fits its own view). */
  hasCamera(hash: string): boolean {
    return new URLSearchParams(this.readable(hash)).has('cam');
  }

  /** The hash (with '#') for a state. */
  hashOf(s: S): string {
    return `#${packHash(this.encode(s))}`;
  }

  /** Whether the location already shows the latest state. */
  isCurrent(): boolean {
    return this.latest !== undefined && location.hash === this.hashOf(this.latest);
  }

  /** Records a state; a final change is written after the debounce. */
  changed(s: S, final: boolean): void {
    this.latest = s;
    clearTimeout(this.timer);
    if (final) {
      this.timer = window.setTimeout(() => this.write(), URL_DEBOUNCE_MS);
      // Says that a write is due (tests wait on it: `<html data-url-pending>`).
      document.documentElement.dataset.urlPending = '1';
    }
  }

  /** Writes the latest state now. */
  write(): void {
    clearTimeout(this.timer);
    this.timer = 0;
    delete document.documentElement.dataset.urlPending;
    if (this.latest === undefined) return;
    const hash = this.hashOf(this.latest);
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }

  /** Drops a write that is due (the page is leaving this space: the link is kept, not written). */
  cancel(): void {
    clearTimeout(this.timer);
    this.timer = 0;
    delete document.documentElement.dataset.urlPending;
  }

  /** The hash of the latest state ('' before any). */
  current(): string {
    return this.latest === undefined ? '' : this.hashOf(this.latest);
  }

  /** Writes the URL and copies it, or shows it for copying by hand. */
  share(notify: (message: string) => void): void {
    this.write();
    const link = location.href;
    const done = (): void => notify(t('app.linkCopied'));
    const manual = (): void => notify(t('app.copyThisLink', { link }));
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(done, manual);
    else manual();
  }
}
