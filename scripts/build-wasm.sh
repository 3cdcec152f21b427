#!/usr/bin/env bash
# Builds wasm/ into web/pkg (wasm-pack, release, target web), then optimises it with wasm-opt
# from the npm binaryen package. Skips the build when nothing under wasm/ changed.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PATH"
OUT=web/pkg
WASM=$OUT/shape_splines_bg.wasm
if [ -f "$WASM" ] && [ -z "$(find wasm/src wasm/Cargo.toml wasm/Cargo.lock -newer "$WASM" -print -quit)" ]; then
  exit 0
fi
printf '\033[1m[setup]\033[0m %s\n' "wasm-pack build (release) → $OUT"
RUSTFLAGS="-C target-feature=+simd128" wasm-pack build wasm --release --target web --out-dir ../$OUT --out-name shape_splines --no-pack
# The features rustc enables by default for wasm32-unknown-unknown, and simd128, which the
# build enables (every browser with WebGL2 and wasm has had it since 2021).
node_modules/.bin/wasm-opt -O3 \
  --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
  --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
  "$WASM" -o "$WASM.opt"
mv "$WASM.opt" "$WASM"
rm -f "$OUT/.gitignore"
