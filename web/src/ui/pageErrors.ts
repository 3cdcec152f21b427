/**
 * The page's own message area, for what no figure caught: an exception thrown by an event
 * handler or an animation frame, or a rejected promise, anywhere on the page. It is shown as a
 * dismissible error notice (text only) and nothing else is touched: the figure it came from
 * stops that one action, every other figure and the rest of the page go on. A message that
 * repeats (an error thrown in every frame) is shown once, with a count.
 */
import { t } from '../i18n';
import { Notices } from './notices';

/** Installs the handlers once per page and returns the message area (appended to `parent`). */
export function catchUncaught(parent: HTMLElement = document.body): Notices {
  const region = document.createElement('div');
  region.className = 'page-messages';
  region.setAttribute('role', 'region');
  region.setAttribute('aria-label', t('page.messages'));
  parent.append(region);
  const notices = new Notices(region, { withWarnings: false });
  const seen = new Map<string, number>();
  const report = (reason: unknown): void => {
    const raw = reason instanceof Error ? reason.message : typeof reason === 'string' ? reason : String(reason);
    const message = raw.trim() || t('page.unknownError');
    const n = (seen.get(message) ?? 0) + 1;
    seen.set(message, n);
    // Shown on the first occurrence and again at 10, 100, … (with the count), not every frame.
    if (n === 1 || n === 10 ** Math.round(Math.log10(n))) notices.show(t(n === 1 ? 'page.uncaught' : 'page.uncaughtRepeated', { message, n }), 'error');
  };
  window.addEventListener('error', (e) => report(e.error ?? e.message));
  window.addEventListener('unhandledrejection', (e) => report(e.reason));
  return notices;
}
