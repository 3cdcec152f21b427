/**
 * The language switch and the site navigation links shown in page headers (the app's and the
 * teaching page's), with their styles.
 */
import './switch.css';
import { HTML_LANG, LANGS, lang, pageLink, t, withLang } from './index';

/**
 * The language switch: one link per language ("English", "中文"), the current one marked with
 * `aria-current`. The link is computed when it is followed, so it keeps the page's current
 * hash (the app's state, the section). Returns the `<nav>` element.
 */
export function languageSwitch(): HTMLElement {
  const nav = document.createElement('nav');
  nav.className = 'lang-switch';
  nav.setAttribute('aria-label', t('lang.switch'));
  for (const l of LANGS) {
    const a = document.createElement('a');
    a.textContent = t(`lang.${l}`); // each language by its own name, the same in both tables
    a.lang = HTML_LANG[l];
    a.hreflang = HTML_LANG[l];
    a.dataset.lang = l;
    a.href = withLang(location.href, l);
    if (l === lang()) a.setAttribute('aria-current', 'true');
    const refresh = (): void => {
      a.href = withLang(location.href, l);
    };
    a.addEventListener('pointerenter', refresh);
    a.addEventListener('focus', refresh);
    a.addEventListener('click', refresh);
    nav.appendChild(a);
  }
  return nav;
}

/** A header link to another page of the site, in the current language. */
export function navLink(page: string, key: 'nav.teach' | 'nav.app', title?: 'nav.teachTitle'): HTMLAnchorElement {
  const a = document.createElement('a');
  a.className = 'nav-link';
  a.href = pageLink(page);
  a.textContent = t(key);
  if (title) a.title = t(title);
  return a;
}
