/**
 * The app page's site navigation (index.html, both the R³ and the S³ app): the document
 * language, the link to the teaching page and the language switch in the header's
 * `#site-nav`. A `lang` field in the hash is moved to the query string, where it survives
 * the app rewriting its hash from the state.
 */
import { applyDocumentLang, hashLang, lang, loadTables, withLang } from './index';
import { languageSwitch, navLink } from './switch';

await loadTables(); // the same fetch as the app's (one promise), before any text is written
applyDocumentLang();
if (hashLang(location.hash)) history.replaceState(null, '', withLang(location.href, lang()));
document.getElementById('site-nav')?.replaceChildren(navLink('./teach.html', 'nav.teach', 'nav.teachTitle'), languageSwitch());
