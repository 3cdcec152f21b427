/**
 * A figure's ways in for a state file: a hidden file picker (returned, for the panel's
 * "Open" button to click) and drag-and-drop of a file onto `root`. Files over `maxBytes` are
 * refused with a message in `notices` before they are read; `open` gets the others.
 */
import { t } from '../i18n';
import type { Notices } from './notices';

export function acceptStateFiles(root: HTMLElement, notices: Notices, maxBytes: number, open: (file: File) => void | Promise<void>): HTMLInputElement {
  const take = (file: File): void => {
    if (file.size > maxBytes) notices.show(t('figure.tooLarge', { file: file.name, size: file.size, max: maxBytes }), 'error');
    else void open(file);
  };
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = '.json,application/json';
  input.hidden = true;
  input.setAttribute('aria-label', t('figure.openFile'));
  root.appendChild(input);
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) take(file);
    input.value = '';
  });
  root.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
  });
  root.addEventListener('drop', (e) => {
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    take(file);
  });
  return input;
}
