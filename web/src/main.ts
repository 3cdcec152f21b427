/** Entry of the app page. */
import type { R3Figure } from './figure/r3figure';
import { mountApp } from './pages/app';

declare global {
  interface Window {
    /** Automation hook for the end-to-end tests and for scripting the app from the console. */
    shapeSplines?: R3Figure;
    shapeSplinesError?: string;
  }
}

const root = document.getElementById('app')!;
mountApp(root).then(
  (app) => {
    window.shapeSplines = app;
    document.body.dataset.ready = 'true';
  },
  (e: unknown) => {
    const msg = e instanceof Error ? e.message : String(e);
    window.shapeSplinesError = msg;
    const box = document.createElement('div');
    box.className = 'fatal';
    box.setAttribute('role', 'alert');
    box.textContent = `Shape Splines could not start: ${msg}. WebGL2 and WebAssembly are required.`;
    root.prepend(box);
    document.body.dataset.ready = 'error';
  },
);
