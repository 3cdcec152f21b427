/** The still image a suspended figure shows in its place (figure/contract.ts). */
import type { LiveFigure } from './contract';

/**
 * A still image of a live figure: its DOM copied (inert), each canvas replaced by an <img> of
 * what it shows. The WebGL views render and are read back in the same task (their drawing
 * buffers are not preserved past it).
 */
export function stillImage(live: LiveFigure<unknown>): HTMLElement {
  const canvases = [...live.root.querySelectorAll('canvas')];
  const images = new Map<HTMLCanvasElement, string>();
  for (const v of live.views) {
    try {
      v.renderNow();
    } catch {
      // A view that cannot draw any more (context lost) is shown as it was last read.
    }
  }
  for (const c of canvases) {
    try {
      images.set(c, c.toDataURL('image/png'));
    } catch {
      // An unreadable canvas leaves an empty box of its size.
    }
  }
  const copy = live.root.cloneNode(true) as HTMLElement;
  const copies = [...copy.querySelectorAll('canvas')];
  canvases.forEach((c, i) => {
    const img = document.createElement('img');
    img.className = `${c.className} figure-still-image`.trim();
    img.alt = c.getAttribute('aria-label') ?? '';
    img.style.width = `${c.clientWidth}px`;
    img.style.height = `${c.clientHeight}px`;
    img.src = images.get(c) ?? '';
    copies[i]?.replaceWith(img);
  });
  copy.classList.add('figure-still');
  copy.inert = true;
  copy.setAttribute('aria-busy', 'true');
  return copy;
}
