/// <reference types="vitest/config" />
import { fileURLToPath } from 'node:url';
import { build, defineConfig, type Plugin, type ResolvedConfig } from 'vite';
import { teachMath } from './build/teachMath.js';

const here = fileURLToPath(new URL('.', import.meta.url));

/**
 * The Content-Security-Policy of every built page: scripts only from the site itself (no
 * inline script; wasm compilation allowed), nothing loaded from elsewhere, no plugins, no
 * forms, no <base> at all. Styles come from the site's own files only (no 'unsafe-inline'):
 * lil-gui's stylesheet is bundled as a file (the panels pass `injectStyles: false`), and KaTeX
 * and three.js set styles through the CSSOM, which the policy does not restrict.
 * `frame-ancestors` cannot be set by a meta tag: the README gives the header for the app and
 * the teaching page. The dev server (npm start) runs without it: vite's client injects inline
 * scripts.
 */
export const CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:", // lil-gui's icon font is a data: URI in its stylesheet
  "connect-src 'self'",
  "worker-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

function contentSecurityPolicy(): Plugin {
  return {
    name: 'shape-splines-csp',
    apply: 'build',
    transformIndexHtml: (html) => html.replace('<head>', `<head>\n    <meta http-equiv="Content-Security-Policy" content="${CSP}" />`),
  };
}

/**
 * `<shape-splines-figure>` (web/src/element): a build of its own, after the site's, into the
 * same directory — its module at a stable address (`shape-splines-figure.js`), its chunks,
 * stylesheet and wasm under `element/` — so that the pages' bundles are split as before (an
 * entry sharing their modules would cut the app's entry into many small chunks).
 */
function elementBuild(): Plugin {
  let config: ResolvedConfig;
  return {
    name: 'shape-splines-element',
    apply: 'build',
    configResolved(c) {
      config = c;
    },
    async closeBundle() {
      if (process.env.SS_ELEMENT_BUILD) return;
      process.env.SS_ELEMENT_BUILD = '1';
      try {
        await build({
          configFile: false,
          root: config.root,
          base: './',
          logLevel: 'warn',
          resolve: { alias: { 'lil-gui/lil-gui.css': fileURLToPath(new URL('node_modules/lil-gui/dist/lil-gui.css', import.meta.url)) } },
          build: {
            outDir: config.build.outDir,
            emptyOutDir: false,
            target: 'es2022',
            assetsInlineLimit: 0,
            assetsDir: 'element',
            chunkSizeWarningLimit: 900,
            copyPublicDir: false,
            rolldownOptions: {
              input: { 'shape-splines-figure': fileURLToPath(new URL('web/src/element/element.ts', import.meta.url)) },
              output: { entryFileNames: 'shape-splines-figure.js', chunkFileNames: 'element/[name]-[hash].js' },
            },
          },
        });
      } finally {
        delete process.env.SS_ELEMENT_BUILD;
      }
    },
  };
}

export default defineConfig({
  root: 'web',
  plugins: [contentSecurityPolicy(), elementBuild(), teachMath()],
  // lil-gui's stylesheet (its package exports only the script): imported by style.css.
  resolve: { alias: { 'lil-gui/lil-gui.css': fileURLToPath(new URL('node_modules/lil-gui/dist/lil-gui.css', import.meta.url)) } },
  // Relative base: the built site works from any static host under any sub-path.
  base: './',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    // three.js is most of the bundle (≈ 165 kB gzip in all).
    chunkSizeWarningLimit: 900,
    rolldownOptions: {
      input: {
        main: fileURLToPath(new URL('web/index.html', import.meta.url)),
        embed: fileURLToPath(new URL('web/embed.html', import.meta.url)),
        teach: fileURLToPath(new URL('web/teach.html', import.meta.url)),
        // <shape-splines-figure>: a build of its own (elementBuild above).
      },
    },
  },
  // Access-Control-Allow-Origin as GitHub Pages sends it: an isolated embed (a sandbox without
  // allow-same-origin, see the README) loads the site's files as cross-origin requests.
  server: { port: 5173, strictPort: false, headers: { 'Access-Control-Allow-Origin': '*' } },
  preview: { port: 4173, strictPort: false, headers: { 'Access-Control-Allow-Origin': '*' } },
  test: {
    root: here,
    projects: [
      {
        extends: true,
        // Generated-input suites (10⁴ links each) take seconds on a loaded 2-core machine.
        test: { name: 'unit', include: ['tests/unit/**/*.test.ts'], setupFiles: ['tests/unit/setup.ts'], environment: 'node', testTimeout: 60_000 },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          testTimeout: 120_000,
          hookTimeout: 180_000,
          fileParallelism: false,
        },
      },
      {
        extends: true,
        // The cross-engine smoke (Firefox ESR, WebKitGTK): scripts/test.sh runs it under Xvfb.
        test: {
          name: 'engines',
          include: ['tests/engines/**/*.test.ts'],
          environment: 'node',
          testTimeout: 180_000,
          hookTimeout: 180_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
