/**
 * The embed's `postMessage` protocol (version 1): how a host page talks to an `embed.html`
 * iframe. Every message, either way, is a plain object with `protocol: 'shape-splines'` and
 * `version: 1`; the state travels as a share-link hash (readable `v=2&…`, or compressed
 * `z=1.…`), exactly what the app's links carry, and is validated by the same parser.
 *
 * The embed sends to its parent (target origin `*`: a state is what its own URL shows):
 * - `{ event: 'ready', space, state, height }` once the figure is drawn;
 * - `{ event: 'height', height }` whenever the content height changes (px; a host may size
 *   the iframe to it);
 * - `{ event: 'change', state, final, source }` on every state change (`final`: false while a
 *   drag or slider move is under way; `source`: 'user', or 'parent' for a change asked by
 *   `setState`);
 * - `{ event: 'state', id, state, notices }` in reply to `getState` / `setState` (`notices`:
 *   what was wrong with a state it was given, as text; the valid fields were applied);
 * - `{ event: 'error', id, message }` in reply to a command it could not carry out.
 *
 * The parent sends:
 * - `{ command: 'getState', id? }`;
 * - `{ command: 'setState', state, id? }` (`id`, any string or number, is echoed in the reply).
 *
 * Messages not from the parent window, and messages that do not have this shape, are ignored
 * without a reply; nothing received is ever evaluated or inserted as HTML.
 */

export const PROTOCOL = 'shape-splines';
export const PROTOCOL_VERSION = 1;
/** Longest state accepted by `setState` (the compressed-link limit of state/link.ts, and more
 * than any readable link). */
const MAX_STATE_CHARS = 1 << 20;

/** A command from the parent, once its shape is checked. */
export type Command = { command: 'getState'; id?: string | number } | { command: 'setState'; state: string; id?: string | number };

/** Reads a message as a command of this protocol; undefined for anything else. */
export function parseCommand(data: unknown): Command | undefined {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return undefined;
  const m = data as Record<string, unknown>;
  if (m.protocol !== PROTOCOL || m.version !== PROTOCOL_VERSION) return undefined;
  const id = typeof m.id === 'string' || typeof m.id === 'number' ? m.id : undefined;
  if (m.id !== undefined && id === undefined) return undefined;
  if (m.command === 'getState') return { command: 'getState', id };
  if (m.command === 'setState' && typeof m.state === 'string' && m.state.length <= MAX_STATE_CHARS) return { command: 'setState', state: m.state, id };
  return undefined;
}

/** What the protocol needs of a mounted figure. */
export interface Messenger {
  space: 'r3' | 's3';
  /** The figure's state as a share-link hash (without '#'). */
  getState(): string;
  /** Applies a share-link hash; returns the notices (text) of what was wrong with it. */
  setState(hash: string): string[];
}

export interface Connection {
  /** Announces a state change (called by the figure's onChange). */
  changed(final: boolean): void;
  /** Stops listening. */
  close(): void;
}

/**
 * Connects a figure to its parent window: announces `ready` and the content height, and
 * answers commands. Returns a no-op connection when the page is not in a frame.
 */
export function connectParent(figure: Messenger, win: Window = window): Connection {
  const parent = win.parent;
  if (parent === win) return { changed: () => {}, close: () => {} };
  const post = (body: Record<string, unknown>): void => parent.postMessage({ protocol: PROTOCOL, version: PROTOCOL_VERSION, ...body }, '*');
  let applying = false;
  const height = (): number => Math.ceil(win.document.documentElement.scrollHeight);
  let lastHeight = height();

  const onMessage = (e: MessageEvent): void => {
    if (e.source !== parent) return;
    const c = parseCommand(e.data);
    if (!c) return;
    try {
      if (c.command === 'getState') {
        post({ event: 'state', id: c.id, state: figure.getState(), notices: [] });
        return;
      }
      applying = true;
      let notices: string[];
      try {
        notices = figure.setState(c.state);
      } finally {
        applying = false;
      }
      // One change, announced after the state is applied (the figure's own reports while it
      // applies it are not repeated).
      post({ event: 'change', state: figure.getState(), final: true, source: 'parent' });
      post({ event: 'state', id: c.id, state: figure.getState(), notices });
    } catch (err) {
      post({ event: 'error', id: c.id, message: err instanceof Error ? err.message : String(err) });
    }
  };
  win.addEventListener('message', onMessage);
  const resize = new ResizeObserver(() => {
    const h = height();
    if (h === lastHeight) return;
    lastHeight = h;
    post({ event: 'height', height: h });
  });
  resize.observe(win.document.documentElement);
  post({ event: 'ready', space: figure.space, state: figure.getState(), height: lastHeight });
  return {
    changed: (final) => {
      if (!applying) post({ event: 'change', state: figure.getState(), final, source: 'user' });
    },
    close: () => {
      win.removeEventListener('message', onMessage);
      resize.disconnect();
    },
  };
}
