/**
 * The S³ app page: the S³ figure with its full panel, and its URL state (`#space=s3&…`).
 * The URL is written from the state (debounced `replaceState`; long links compressed like
 * the R³ ones) and read at load and when the user edits the hash; "Share link" copies it.
 */
import { loadS3 } from '../core/s3api';
import { mountS3Figure, type S3Figure } from '../figure/s3figure';
import { stripHashLang, t } from '../i18n';
import { s3Env } from '../presets_s3';
import { packHash, unpackHash } from '../state/link';
import { hashToS3State, isS3Hash, s3StateToHash, type S3State } from '../state/s3';

const URL_DEBOUNCE_MS = 250;

export async function mountS3App(root: HTMLElement): Promise<S3Figure> {
  const api = await loadS3();
  const env = s3Env(api);
  const host = root.querySelector<HTMLElement>('#figure')!;
  const summary = root.querySelector<HTMLElement>('#summary');
  document.title = t('s3.title');
  const read = (hash: string): ReturnType<typeof hashToS3State> => {
    // A `lang` field in the hash selects the language; it is not part of the state.
    const unpacked = unpackHash(stripHashLang(hash));
    const p = hashToS3State(unpacked.hash, env);
    if (unpacked.notice) p.notices.unshift(unpacked.notice);
    return p;
  };
  const parsed = read(location.hash);
  const linkHasCamera = new URLSearchParams(unpackHash(stripHashLang(location.hash)).hash).has('cam');

  let latest: S3State = parsed.state;
  let timer = 0;
  const hashOf = (s: S3State): string => `#${packHash(s3StateToHash(s))}`;
  const writeUrl = (): void => {
    clearTimeout(timer);
    timer = 0;
    const hash = hashOf(latest);
    if (location.hash !== hash) history.replaceState(null, '', hash);
  };

  const figure = await mountS3Figure(host, {
    initial: parsed.state,
    notices: parsed.notices,
    frameCamera: !linkHasCamera,
    onSummary: (text) => {
      if (summary) summary.textContent = text;
    },
    onChange(s, final) {
      latest = s;
      clearTimeout(timer);
      if (final) timer = window.setTimeout(writeUrl, URL_DEBOUNCE_MS);
    },
    onShare() {
      writeUrl();
      const link = location.href;
      const done = (): void => figure.notify(t('app.linkCopied'));
      const manual = (): void => figure.notify(t('app.copyThisLink', { link }));
      if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(done, manual);
      else manual();
    },
  });
  latest = figure.state();
  writeUrl();

  // A hash edited by hand (or a pasted S³ link) is read like a fresh load; switching to R³ is
  // main.ts's business.
  window.addEventListener('hashchange', () => {
    if (location.hash === hashOf(latest)) return;
    if (!isS3Hash(unpackHash(stripHashLang(location.hash)).hash)) return;
    const p = read(location.hash);
    for (const n of p.notices) figure.notify(n, 'warning');
    figure.setState(p.state, !new URLSearchParams(unpackHash(stripHashLang(location.hash)).hash).has('cam'));
  });
  return figure;
}
