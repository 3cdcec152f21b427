/**
 * The embed page (`embed.html?controls=…&plots=…#<state>`): the R³ figure with minimal
 * chrome — its few sliders, optional plots and an "Open in Shape Splines" link carrying the
 * exact state — filling whatever iframe it is in and following its resizes. It never
 * navigates its host (the link opens a new tab) and reads nothing from it.
 *
 * Query options: `controls` — comma-separated control ids (default: the family's global
 * shape parameters, or its segment parameters); `plots` — comma-separated subset of
 * basis, curvature, torsion (default none).
 */
import { loadShapeSplines } from '../core/api';
import { mountR3Figure, type R3Figure } from '../figure/r3figure';
import { packHash, unpackHash } from '../state/link';
import { hashToState, stateToHash } from '../state/url';

type PlotName = 'basis' | 'curvature' | 'torsion';
const PLOTS: readonly PlotName[] = ['basis', 'curvature', 'torsion'];

export async function mountEmbed(root: HTMLElement): Promise<R3Figure> {
  const { registry } = await loadShapeSplines();
  const query = new URLSearchParams(location.search);
  const unpacked = unpackHash(location.hash);
  const parsed = hashToState(unpacked.hash, registry);
  if (unpacked.notice) parsed.notices.unshift(unpacked.notice);
  const family = registry.familyOrDefault(parsed.state.family);
  const defaults = [...registry.scoped(family, parsed.state.degree, 'global'), ...registry.scoped(family, parsed.state.degree, 'segment')].map((p) => p.key);
  const controls = (query.get('controls') ?? defaults.join(','))
    .split(',')
    .map((c) => c.trim())
    .filter((c) => /^[A-Za-z0-9_-]{1,40}$/.test(c));
  const plots = (query.get('plots') ?? '').split(',').filter((p): p is PlotName => (PLOTS as readonly string[]).includes(p));
  const link = root.querySelector<HTMLAnchorElement>('#open-in-app')!;
  const setLink = (hash: string): void => {
    link.href = `./index.html#${packHash(hash)}`;
  };
  const figure = await mountR3Figure(root.querySelector<HTMLElement>('#figure')!, {
    initial: parsed.state,
    notices: parsed.notices,
    controls,
    plots,
    frameCamera: !new URLSearchParams(unpacked.hash).has('cam'),
    onChange: (s) => setLink(stateToHash(s)),
  });
  figure.root.classList.add('embedded');
  if (plots.length === 0) figure.root.classList.add('no-plots');
  setLink(stateToHash(figure.state()));
  return figure;
}
