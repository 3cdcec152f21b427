/**
 * Typesetting the teaching page's formulas without blocking it. The page has about 520
 * formulas; typeset at once they took seconds of one main-thread task (Lighthouse's total
 * blocking time, issue 18). Here a formula is first a placeholder holding its TeX; then
 *
 * 1. the ones near the first screen are typeset at once, before the first paint
 *    ({@link typesetNearViewport}, called when the page is built);
 * 2. the rest are typeset in document order in slices of at most {@link SLICE_MS} between
 *    which the browser paints and handles input, so no task is long;
 * 3. one that scrolls into view first (an anchor, a fast scroll) is typeset as it nears the
 *    screen (an IntersectionObserver one screen ahead), and printing typesets all first.
 *
 * `document.body.dataset.math` is `pending` until every formula is typeset, then `done`
 * (with a `mathready` event on `document`): a condition a test or a script can wait on.
 */

/** The longest slice of the background typesetting, ms (a long task is 50 ms). */
export const SLICE_MS = 12;

type Typeset = (el: HTMLElement, tex: string) => void;

const queue: HTMLElement[] = [];
let done = 0;
/** How each waiting formula is typeset (display or inline). */
const how = new WeakMap<HTMLElement, Typeset>();
let observer: IntersectionObserver | null = null;
let scheduled = false;
/** Whether the page has been built ({@link typesetNearViewport} ran): later formulas queue at once. */
let started = false;

/** Typesets `el` now if it is still a placeholder. */
function settle(el: HTMLElement): void {
  const tex = el.dataset.tex;
  const run = how.get(el);
  if (!run || tex === undefined) return;
  observer?.unobserve(el);
  delete el.dataset.tex;
  el.classList.remove('tex-pending');
  el.textContent = '';
  run(el, tex);
  done++;
  if (done === queue.length) finish();
}

function finish(): void {
  queue.length = 0;
  done = 0;
  observer?.disconnect();
  observer = null;
  window.removeEventListener('beforeprint', settleAll);
  document.body.dataset.math = 'done';
  document.dispatchEvent(new Event('mathready'));
}

function settleAll(): void {
  for (const el of [...queue]) settle(el);
}

/** The next slice of background typesetting, then the one after, each in its own task. */
function slice(): void {
  scheduled = false;
  const end = performance.now() + SLICE_MS;
  for (const el of queue) {
    if (el.dataset.tex === undefined) continue;
    settle(el);
    if (performance.now() > end) break;
  }
  if (queue.length > 0 && done < queue.length) schedule();
}

function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  // A macrotask (not idle time: a page left open in a background tab finishes too).
  setTimeout(slice, 0);
}

/**
 * Defers typesetting `el` (whose TeX is `tex`) to {@link typesetNearViewport} or the
 * background slices; `typeset` renders it when its turn comes.
 */
export function deferTypeset(el: HTMLElement, tex: string, typeset: Typeset): void {
  how.set(el, typeset);
  el.dataset.tex = tex;
  el.textContent = tex;
  el.classList.add('tex-pending');
  queue.push(el);
  document.body.dataset.math = 'pending';
  if (started) {
    observer?.observe(el);
    schedule();
  }
}

/**
 * Called once the page's DOM is in the document: typesets the formulas within one screen of
 * the viewport now, watches the others, and starts the background slices.
 */
export function typesetNearViewport(): void {
  started = true;
  if (queue.length === 0) {
    finish();
    return;
  }
  const h = window.innerHeight;
  const near = queue.filter((el) => {
    const r = el.getBoundingClientRect();
    return r.bottom > -h && r.top < 2 * h;
  });
  for (const el of near) settle(el);
  if (queue.length === 0) return;
  observer = new IntersectionObserver(
    (entries) => {
      for (const e of entries) if (e.isIntersecting) settle(e.target as HTMLElement);
    },
    { rootMargin: '100% 0px' },
  );
  for (const el of queue) if (el.dataset.tex !== undefined) observer.observe(el);
  window.addEventListener('beforeprint', settleAll);
  schedule();
}
