#!/usr/bin/env bash
# The package's build (`npm run build:lib`, and `npm pack` through `prepack`): the library
# module (web/pkg/lib, cargo feature `api`, built by scripts/build-wasm.sh when missing or
# stale) and the TypeScript entries under web/src/package compiled by tsc (tsconfig.lib.json)
# into dist-lib/, with the module's glue and wasm beside them (dist-lib/pkg/lib); and the viewer
# entry (`shape-splines/viewer`): the <shape-splines-figure> module of the site's build
# (vite build: dist/shape-splines-figure.js and dist/element/) with its declarations.
set -euo pipefail
cd "$(dirname "$0")/.."
# Sets up what is missing first (setup.sh also builds the wasm modules), unless the caller has
# (SS_NO_SETUP=1: the package test, which runs beside other suites that use node_modules).
if [ "${SS_NO_SETUP:-}" = 1 ]; then bash scripts/build-wasm.sh; else bash scripts/setup.sh; fi
rm -rf dist-lib
node_modules/.bin/tsc -p tsconfig.lib.json
mkdir -p dist-lib/pkg/lib
cp web/pkg/lib/shape_splines_lib.js web/pkg/lib/shape_splines_lib.d.ts \
  web/pkg/lib/shape_splines_lib_bg.wasm web/pkg/lib/shape_splines_lib_bg.wasm.d.ts dist-lib/pkg/lib/
node_modules/.bin/vite build --logLevel warn
mkdir -p dist-lib/viewer
cp dist/shape-splines-figure.js dist-lib/viewer/
cp -r dist/element dist-lib/viewer/element
cp web/src/package/viewer.d.ts dist-lib/viewer/shape-splines-figure.d.ts
