/**
 * A figure whose state is a share-link hash (what `<shape-splines-figure state="…">` and the
 * embed carry): the hash chooses the space (`space=s3` → the S³ figure, anything else R³),
 * is read by the same parsers as the app's links, and every change is reported as the new
 * hash. Changing the space of a mounted figure (an R³ hash given to an S³ figure) remounts it.
 */
import { packHash, unpackHash } from '../state/link';
import { loadLinkTables, noticeText, type LinkNotice } from '../state/notice';
import { isS3Hash } from '../state/space';
import type { Figure, Space } from '../figure/contract';

export interface HashFigureOptions {
  /** Data-control ids to show ('full' or undefined: the embed's defaults; []: none). */
  controls?: readonly string[] | 'full';
  /** R³: basis, curvature, torsion; S³: body (the orientation view), omega. */
  plots?: readonly string[];
  /** Called with the readable hash after every change the user makes. */
  onChange(hash: string, final: boolean): void;
}

export interface HashFigure {
  readonly space: Space;
  /** The figure under the contract (getState/setState in its own state type, suspend, resume…). */
  readonly figure: Figure<unknown>;
  /** The current state as a readable hash (`v=2&…` or `space=s3&v=1&…`). */
  hash(): string;
  /** The current state as a share link's hash (compressed when long). */
  packed(): string;
  /** Replaces the state by a hash's (readable or compressed); returns the hash's notices as text. */
  setHash(hash: string): string[];
  notify(message: string, kind?: 'error' | 'info' | 'warning'): void;
}

const R3_PLOTS = ['basis', 'curvature', 'torsion'] as const;

/** Mounts the figure of `hash` into `host`. */
export async function mountHashFigure(host: HTMLElement, hash: string, opts: HashFigureOptions): Promise<HashFigure> {
  const unpacked = unpackHash(hash.replace(/^#/, ''));
  return isS3Hash(unpacked.hash) ? mountS3Hash(host, unpacked, opts) : mountR3Hash(host, unpacked, opts);
}

type Unpacked = ReturnType<typeof unpackHash>;

const camFrom = (readable: string): boolean => !new URLSearchParams(readable).has('cam');

async function mountR3Hash(host: HTMLElement, unpacked: Unpacked, opts: HashFigureOptions): Promise<HashFigure> {
  const [{ loadShapeSplines }, { mountR3 }, { hashToState, stateToHash }] = await Promise.all([
    import('../core/api'),
    import('../figure/mountR3'),
    import('../state/url'),
    loadLinkTables(), // setState answers with its notices' text at once
  ]);
  const { registry } = await loadShapeSplines();
  const parsed = hashToState(unpacked.hash, registry);
  if (unpacked.notice) parsed.notices.unshift(unpacked.notice);
  const family = registry.familyOrDefault(parsed.state.family);
  const defaults = [...registry.scoped(family, parsed.state.degree, 'global'), ...registry.scoped(family, parsed.state.degree, 'segment')].map((p) => p.key);
  const plots = (opts.plots ?? []).filter((p): p is (typeof R3_PLOTS)[number] => (R3_PLOTS as readonly string[]).includes(p));
  const figure = await mountR3(host, {
    initial: parsed.state,
    notices: parsed.notices,
    controls: opts.controls ?? defaults,
    plots,
    frameCamera: camFrom(unpacked.hash),
  });
  figure.addEventListener('change', (e) => {
    const d = (e as CustomEvent<{ state: Parameters<typeof stateToHash>[0]; final: boolean }>).detail;
    opts.onChange(stateToHash(d.state), d.final);
  });
  const hashOf = (): string => stateToHash(figure.getState());
  return {
    space: 'r3',
    figure: figure as unknown as Figure<unknown>,
    hash: hashOf,
    packed: () => packHash(hashOf()),
    setHash(h) {
      const u = unpackHash(h.replace(/^#/, ''));
      const p = hashToState(u.hash, registry);
      figure.setState(p.state, camFrom(u.hash));
      return texts(u.notice ? [u.notice, ...p.notices] : p.notices);
    },
    notify: (m, kind) => figure.inner?.notify(m, kind),
  };
}

async function mountS3Hash(host: HTMLElement, unpacked: Unpacked, opts: HashFigureOptions): Promise<HashFigure> {
  const [{ loadS3 }, { mountS3 }, { s3Env }, { hashToS3State, s3StateToHash }] = await Promise.all([
    import('../core/s3api'),
    import('../figure/mountS3'),
    import('../presets_s3'),
    import('../state/s3'),
    loadLinkTables(),
  ]);
  const api = await loadS3();
  const env = s3Env(api);
  const parsed = hashToS3State(unpacked.hash, env);
  if (unpacked.notice) parsed.notices.unshift(unpacked.notice);
  const s = parsed.state;
  const specs = api.params(s.kind, s.kind === 'spline' ? 2 : s.points.length);
  const defaults = [...specs.map((p) => (s.kind === 'spline' ? `seg-${p.key}` : p.key)), 'play', 't'];
  const plots = opts.plots ?? [];
  const figure = await mountS3(host, {
    initial: s,
    notices: parsed.notices,
    controls: opts.controls ?? defaults,
    plots: plots.includes('omega') ? ['omega'] : [],
    body: plots.includes('body'),
    frameCamera: camFrom(unpacked.hash),
  });
  figure.addEventListener('change', (e) => {
    const d = (e as CustomEvent<{ state: Parameters<typeof s3StateToHash>[0]; final: boolean }>).detail;
    opts.onChange(s3StateToHash(d.state), d.final);
  });
  const hashOf = (): string => s3StateToHash(figure.getState());
  return {
    space: 's3',
    figure: figure as unknown as Figure<unknown>,
    hash: hashOf,
    packed: () => packHash(hashOf()),
    setHash(h) {
      const u = unpackHash(h.replace(/^#/, ''));
      const p = hashToS3State(u.hash, env);
      figure.setState(p.state, camFrom(u.hash));
      return texts(u.notice ? [u.notice, ...p.notices] : p.notices);
    },
    notify: (m, kind) => figure.inner?.notify(m, kind),
  };
}

const texts = (notices: readonly LinkNotice[]): string[] => notices.map(noticeText);

/** Whether a hash is of the S³ space (compressed hashes are unpacked first). */
export const spaceOfHash = (hash: string): Space => (isS3Hash(unpackHash(hash.replace(/^#/, '')).hash) ? 's3' : 'r3');
