/**
 * The teaching page: the thesis section by section (web/src/teach/), prose in the current
 * language (web/src/i18n/teach.*.ts), formulas typeset by KaTeX, one or more live figures per
 * section, a table of contents, and the language switch. Text is inserted as text nodes and
 * formulas as the DOM nodes KaTeX builds; no HTML string is parsed.
 */
import { applyDocumentLang, lang, type Lang } from '../i18n';
import { tt } from '../i18n/teach';
import { languageSwitch, navLink } from '../i18n/switch';
import { figureBlock, type TeachFigure } from '../teach/figures';
import { SECTIONS } from '../teach/index';
import { displayMath, rich } from '../teach/render';
import { typesetNearViewport } from '../teach/lazyMath';
import type { Block, SectionSpec } from '../teach/types';

export interface TeachPage {
  lang: Lang;
  figures: TeachFigure[];
}

const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string): HTMLElementTagNameMap[K] => {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
};

/** One block; an erratum's title is one level below the section's last heading (h3 after §'s h2, h4 after an h3). */
function block(b: Block, figures: TeachFigure[], titleTag: 'h3' | 'h4' = 'h4'): HTMLElement {
  switch (b.kind) {
    case 'p':
      return rich(el('p'), tt(b.key));
    case 'h3': {
      const h = rich(el('h3'), tt(b.key));
      if (b.id) h.id = b.id;
      return h;
    }
    case 'math':
      return displayMath(b.tex, b.tag);
    case 'list': {
      const ul = el('ul', 'teach-list');
      for (const k of b.keys) ul.append(rich(el('li'), tt(k)));
      return ul;
    }
    case 'note': {
      const aside = el('aside', 'teach-note');
      aside.setAttribute('role', 'note');
      const tag = el('strong', 'box-tag');
      tag.textContent = `${tt('page.note')}. `;
      const p = el('p');
      p.append(tag);
      aside.append(rich(p, tt(b.key)));
      return aside;
    }
    case 'erratum': {
      const aside = el('aside', 'erratum');
      aside.id = `erratum-${b.id}`;
      aside.setAttribute('role', 'note');
      const h = el(titleTag, 'erratum-title');
      const tag = el('span', 'box-tag');
      tag.textContent = tt('page.erratum');
      h.append(tag, ' ');
      rich(h, tt(b.title));
      aside.append(h);
      const row = (cls: string, label: string, tex: string): HTMLElement => {
        const d = el('div', `erratum-row ${cls}`);
        const l = el('span', 'erratum-label');
        l.textContent = label;
        d.append(l, displayMath(tex));
        return d;
      };
      if (b.printed) aside.append(row('printed', tt('page.printed'), b.printed));
      aside.append(row('corrected', tt('page.corrected'), b.corrected));
      aside.append(rich(el('p'), tt(b.why)));
      return aside;
    }
    case 'figure':
      return figureBlock(b.figure, figures);
  }
}

function section(s: SectionSpec, figures: TeachFigure[]): HTMLElement {
  const sec = el('section', 'teach-section');
  sec.id = s.id;
  sec.setAttribute('aria-labelledby', `${s.id}-title`);
  const h = el('h2');
  h.id = `${s.id}-title`;
  const num = el('span', 'section-number');
  num.textContent = `§${s.number}`;
  h.append(num, ' ');
  rich(h, tt(s.title));
  sec.append(h);
  let titleTag: 'h3' | 'h4' = 'h3';
  for (const b of s.blocks) {
    if (b.kind === 'h3') titleTag = 'h4';
    sec.append(block(b, figures, titleTag));
  }
  return sec;
}

export function mountTeach(root: HTMLElement): TeachPage {
  applyDocumentLang();
  document.title = tt('page.title');
  const figures: TeachFigure[] = [];

  const header = el('header', 'teach-bar');
  const brand = el('a', 'brand');
  brand.href = navLink('./index.html', 'nav.app').href;
  brand.textContent = 'Shape Splines';
  const nav = el('div', 'site-nav');
  nav.append(navLink('./index.html', 'nav.app'), languageSwitch());
  header.append(brand, nav);

  const main = el('main', 'teach-main');
  main.id = 'teach-main';
  const intro = el('div', 'teach-intro');
  const h1 = el('h1');
  h1.textContent = tt('page.heading');
  intro.append(h1, rich(el('p', 'lead'), tt('page.lead')), rich(el('p'), tt('page.errata')), rich(el('p'), tt('page.howto')));

  const toc = el('nav', 'teach-toc');
  toc.setAttribute('aria-label', tt('page.toc'));
  const tocTitle = el('h2');
  tocTitle.textContent = tt('page.toc');
  const ol = el('ol');
  for (const s of SECTIONS) {
    const li = el('li');
    const a = el('a');
    a.href = `#${s.id}`;
    const num = el('span', 'section-number');
    num.textContent = `§${s.number}`;
    a.append(num, ' ');
    rich(a, tt(s.title));
    li.append(a);
    ol.append(li);
  }
  toc.append(tocTitle, ol);
  intro.append(toc);
  main.append(intro);
  for (const s of SECTIONS) main.append(section(s, figures));

  const footer = el('footer', 'teach-footer');
  footer.append(rich(el('p'), tt('page.footer')));
  root.replaceChildren(header, main, footer);

  // A section anchor in the hash (#s2-1) scrolls there once the page is built.
  const anchor = location.hash.slice(1).split('&').find((p) => /^[\w-]+$/.test(p));
  if (anchor) document.getElementById(anchor)?.scrollIntoView();
  typesetNearViewport();
  return { lang: lang(), figures };
}
