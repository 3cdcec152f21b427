/**
 * The teaching page's figures: the app's own viewer components (`mountR3Figure`,
 * `mountS3Figure`) mounted with a section's preset states and a reduced set of controls,
 * when they scroll into view. Each figure has buttons for its states (when it has several)
 * and an "open in the app" link carrying its exact current state.
 */
import { loadShapeSplines } from '../core/api';
import { errorMessage } from '../i18n/errors';
import type { R3Figure } from '../figure/r3figure';
import type { S3Figure } from '../figure/s3figure';
import type { R3FigureHandle } from '../figure/mountR3';
import type { FigureElement } from '../figure/exposeFigure';
import type { S3FigureHandle } from '../figure/mountS3';
import { lang, pageLink } from '../i18n';
import { tt } from '../i18n/teach';
import { packHash } from '../state/link';
import { defaultStateFor, withPreset, type ViewState } from '../state/schema';
import type { S3State } from '../state/s3';
import { stateToHash } from '../state/url';
import { rich } from './render';
import type { FigureSpec, R3Choice, R3FigureSpec, S3Choice, S3FigureSpec } from './types';

/** What the page (and its tests) can ask of a mounted figure. */
export interface TeachFigure {
  id: string;
  space: 'r3' | 's3';
  /** 'pending' until it scrolls into view, then 'ready' or 'error'. */
  status: 'pending' | 'mounting' | 'ready' | 'error';
  /** The id of the choice shown. */
  choice: string;
  /** Sampled points of parameter set `set` (R³: xyz; S³: the quaternions wxyz), f64. */
  sampled(set: number): number[];
  /** Number of parameter sets shown. */
  sets(): number;
  /** The "open in the app" href (relative to the page). */
  link(): string;
  /** Shows another of the figure's states. */
  choose(id: string): void;
  /** The live component (undefined before it mounts and while it is suspended off-screen). */
  readonly component?: R3Figure | S3Figure;
  /** The figure under the Figure contract (figure/contract.ts), once mounted. */
  figure?: R3FigureHandle | S3FigureHandle;
}

/** The app link for a readable state hash, in the page's language. */
export const appLink = (hash: string): string => pageLink('./index.html', packHash(hash));

/** The R³ state of a choice. */
export async function r3ChoiceState(choice: R3Choice): Promise<ViewState> {
  const { registry } = await loadShapeSplines();
  const f = registry.familyOrDefault(choice.preset.family);
  const s = withPreset(registry, defaultStateFor(registry, f, choice.preset.degree), choice.preset);
  return { ...s, ...choice.tweak };
}

/** The S³ state of a choice (player paused: the page does not animate on its own). */
async function s3ChoiceState(choice: S3Choice): Promise<S3State> {
  const [{ loadS3 }, { baseS3State, buildS3Presets, withS3Preset }] = await Promise.all([import('../core/s3api'), import('../presets_s3')]);
  const api = await loadS3();
  const p = buildS3Presets(api.examples).find((x) => x.id === choice.preset);
  if (!p) throw new Error(`unknown S³ preset ${choice.preset}`);
  const s = withS3Preset(baseS3State(), p.state);
  return { ...s, projection: choice.projection ?? s.projection, play: false };
}

let figureCount = 0;

/** Builds a figure block; the component is mounted when the block nears the viewport. */
export function figureBlock(spec: FigureSpec, registry: TeachFigure[]): HTMLElement {
  const n = ++figureCount;
  const el = document.createElement('figure');
  el.className = 'teach-figure';
  el.id = spec.id;
  el.dataset.space = spec.space;
  el.dataset.state = 'pending';

  const handle: TeachFigure = {
    id: spec.id,
    space: spec.space,
    status: 'pending',
    choice: spec.choices[0]!.id,
    sampled: () => [],
    sets: () => 0,
    link: () => link.getAttribute('href') ?? '',
    choose: () => undefined,
    get component() {
      return this.figure?.inner;
    },
  };
  registry.push(handle);

  const buttons: HTMLButtonElement[] = [];
  if (spec.choices.length > 1) {
    const bar = document.createElement('div');
    bar.className = 'figure-choices';
    bar.setAttribute('role', 'group');
    const label = document.createElement('span');
    label.className = 'figure-choices-label';
    label.textContent = tt('page.show');
    bar.setAttribute('aria-label', tt('page.show'));
    bar.append(label);
    for (const c of spec.choices) {
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.choice = c.id;
      b.textContent = tt(c.label);
      b.setAttribute('aria-pressed', String(c.id === handle.choice));
      b.disabled = true;
      b.addEventListener('click', () => handle.choose(c.id));
      buttons.push(b);
      bar.append(b);
    }
    el.append(bar);
  }
  const host = document.createElement('div');
  host.className = `figure-host figure-host-${spec.space}`;
  const placeholder = document.createElement('p');
  placeholder.className = 'figure-placeholder';
  placeholder.textContent = tt('page.loading');
  host.append(placeholder);
  el.append(host);

  const caption = document.createElement('figcaption');
  const num = document.createElement('strong');
  num.className = 'figure-number';
  num.textContent = `${tt('page.figure', { n })}. `;
  caption.append(num);
  rich(caption, tt(spec.caption));
  caption.append(' ');
  const link = document.createElement('a');
  link.className = 'teach-open';
  link.textContent = tt('page.openInApp');
  link.target = '_blank';
  link.rel = 'noopener';
  link.hreflang = lang();
  // A real link from the start (the app in the figure's space); the figure's exact state once it has mounted.
  link.href = appLink(spec.space === 's3' ? 'space=s3' : '');
  caption.append(link);
  el.append(caption);

  const setStatus = (s: TeachFigure['status']): void => {
    handle.status = s;
    el.dataset.state = s;
  };
  const markChoice = (id: string): void => {
    handle.choice = id;
    el.dataset.choice = id;
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.choice === id));
  };
  markChoice(handle.choice);

  const mount = async (): Promise<void> => {
    if (handle.status !== 'pending') return;
    setStatus('mounting');
    try {
      const [{ exposeFigure }] = await Promise.all([
        import('../figure/exposeFigure'),
        spec.space === 'r3' ? mountR3(spec, host, handle, link, markChoice) : mountS3(spec, host, handle, link, markChoice),
      ]);
      // Scripts (and the tests) reach the figure through the contract, on its element.
      const f = handle.figure!;
      (el as FigureElement).figure = f.space === 'r3' ? exposeFigure(f as R3FigureHandle) : exposeFigure(f as S3FigureHandle);
      placeholder.remove();
      // The figure's landmarks (view, controls) named after the figure: several on one page stay distinguishable.
      for (const l of host.querySelectorAll<HTMLElement>('section[aria-label], aside[aria-label]')) l.setAttribute('aria-label', `${l.getAttribute('aria-label')} (${tt('page.figure', { n })})`);
      for (const b of buttons) b.disabled = false;
      setStatus('ready');
    } catch (e) {
      placeholder.textContent = tt('page.figureError', { message: errorMessage(e) });
      placeholder.classList.add('figure-error');
      setStatus('error');
      console.error(`teaching figure ${spec.id}:`, e);
    }
  };

  if (typeof IntersectionObserver === 'undefined') queueMicrotask(() => void mount());
  else {
    const io = new IntersectionObserver(
      (entries) => {
        if (entries.some((x) => x.isIntersecting)) {
          io.disconnect();
          void mount().then(() => {
            if (handle.figure) keepUnderContextCap(el, handle, setStatus);
          });
        }
      },
      { rootMargin: '200px 0px' },
    );
    io.observe(host);
  }
  return el;
}

/**
 * Suspends the figure when it is far off-screen (two screens away) and resumes it as it comes
 * back, so that however many figures the page has, only those near the viewport hold WebGL
 * contexts (Chromium keeps about 16 per page; an S³ figure uses two).
 */
function keepUnderContextCap(el: HTMLElement, handle: TeachFigure, setStatus: (s: TeachFigure['status']) => void): void {
  const figure = handle.figure!;
  const io = new IntersectionObserver(
    (entries) => {
      const near = entries[entries.length - 1]!.isIntersecting;
      if (!near && !figure.suspended) {
        figure.suspend();
        el.dataset.state = 'suspended';
      } else if (near && figure.suspended) {
        void figure.resume().then(() => setStatus('ready'));
      }
    },
    { rootMargin: '200% 0px' },
  );
  io.observe(el);
}

async function mountR3(
  spec: R3FigureSpec,
  host: HTMLElement,
  handle: TeachFigure,
  link: HTMLAnchorElement,
  markChoice: (id: string) => void,
): Promise<void> {
  const { mountR3: mount } = await import('../figure/mountR3');
  const setLink = (s: ViewState): void => {
    link.href = appLink(stateToHash(s));
  };
  const initial = await r3ChoiceState(spec.choices[0]!);
  const figure = await mount(host, {
    initial,
    controls: spec.controls,
    plots: spec.plots,
    frameCamera: true,
    onChange: (s) => setLink(s),
  });
  const mark = (): void => figure.inner?.root.classList.add('teaching');
  mark();
  figure.addEventListener('resume', mark);
  setLink(figure.getState());
  handle.figure = figure;
  handle.sampled = (set) => figure.inner?.sampledPoints(set) ?? [];
  handle.sets = () => figure.getState().sets.length;
  handle.choose = (id) => {
    const c = spec.choices.find((x) => x.id === id);
    if (!c) return;
    void r3ChoiceState(c).then((s) => {
      figure.setState(s, true);
      setLink(figure.getState());
      markChoice(id);
    });
  };
}

async function mountS3(
  spec: S3FigureSpec,
  host: HTMLElement,
  handle: TeachFigure,
  link: HTMLAnchorElement,
  markChoice: (id: string) => void,
): Promise<void> {
  const [{ mountS3: mount }, { s3StateToHash }] = await Promise.all([import('../figure/mountS3'), import('../state/s3')]);
  const setLink = (s: S3State): void => {
    link.href = appLink(s3StateToHash(s));
  };
  const initial = await s3ChoiceState(spec.choices[0]!);
  const figure = await mount(host, {
    initial,
    controls: spec.controls,
    plots: spec.plots,
    body: spec.body,
    frameCamera: true,
    onChange: (s) => setLink(s),
  });
  const mark = (): void => figure.inner?.root.classList.add('teaching');
  mark();
  figure.addEventListener('resume', mark);
  setLink(figure.getState());
  handle.figure = figure;
  handle.sampled = (set) => figure.inner?.sampledQuaternions(set) ?? [];
  handle.sets = () => figure.getState().sets.length;
  handle.choose = (id) => {
    const c = spec.choices.find((x) => x.id === id);
    if (!c) return;
    void s3ChoiceState(c).then((s) => {
      figure.setState(s, true);
      setLink(figure.getState());
      markChoice(id);
    });
  };
}
