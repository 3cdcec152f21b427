/** Entry of the embed page. */
import { mountEmbed } from './pages/embed';
import type { R3Figure } from './figure/r3figure';
import { catchUncaught } from './ui/pageErrors';

declare global {
  interface Window {
    shapeSplinesEmbed?: R3Figure;
  }
}

catchUncaught();
const root = document.getElementById('app')!;
mountEmbed(root).then(
  (figure) => {
    window.shapeSplinesEmbed = figure;
    document.body.dataset.ready = 'true';
  },
  (e: unknown) => {
    const box = document.createElement('div');
    box.className = 'fatal';
    box.setAttribute('role', 'alert');
    box.textContent = `This figure could not start: ${e instanceof Error ? e.message : String(e)}.`;
    root.prepend(box);
    document.body.dataset.ready = 'error';
  },
);
