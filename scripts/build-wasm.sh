#!/usr/bin/env bash
# Builds wasm/ three times with wasm-pack (release, target web) — the R³ half of the facade
# into web/pkg/r3 and the S³ half into web/pkg/s3, so that each app loads only its own module,
# and the library build (both halves and the batch evaluators, cargo feature `api`) into
# web/pkg/lib for the programmatic API and the benchmark — then optimises each with wasm-opt
# from the npm binaryen package. A module is rebuilt only when something under wasm/ is newer
# than it.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PATH"
rm -f web/pkg/shape_splines.js web/pkg/shape_splines_bg.wasm web/pkg/shape_splines.d.ts \
  web/pkg/shape_splines_bg.wasm.d.ts # the single module of earlier versions
for half in r3 s3 lib; do
  case $half in lib) features=api ;; *) features=$half ;; esac
  OUT=web/pkg/$half
  WASM=$OUT/shape_splines_${half}_bg.wasm
  if [ -f "$WASM" ] && [ -z "$(find wasm/src wasm/Cargo.toml wasm/Cargo.lock -newer "$WASM" -print -quit)" ]; then
    continue
  fi
  printf '\033[1m[setup]\033[0m %s\n' "wasm-pack build (release, feature $features) → $OUT"
  RUSTFLAGS="-C target-feature=+simd128" wasm-pack build wasm --release --target web \
    --out-dir "../$OUT" --out-name "shape_splines_$half" --no-pack -- --no-default-features --features "$features"
  # The features rustc enables by default for wasm32-unknown-unknown, and simd128, which the
  # build enables (every browser with WebGL2 and wasm has had it since 2021).
  # --low-memory-unused: nothing lives below address 1024 (rustc links wasm32 stack-first:
  # the 1 MiB stack grows down from 1 MiB to 0, the data follow it), so wasm-opt may fold
  # pointer arithmetic into load/store offsets: 0.5 KiB gzip less for the S³ module.
  node_modules/.bin/wasm-opt -O3 --low-memory-unused \
    --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
    --strip-producers --strip-target-features "$WASM" -o "$WASM.opt"
  mv "$WASM.opt" "$WASM"
  rm -f "$OUT/.gitignore"
done
