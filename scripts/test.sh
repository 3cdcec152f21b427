#!/usr/bin/env bash
# Every test, in order of cost; stops at the first failure (non-zero exit).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PATH"
step() { printf '\n\033[1m[test]\033[0m %s\n' "$*"; }

step "cargo fmt --check"
(cd wasm && cargo fmt --check)
step "cargo clippy -D warnings"
(cd wasm && cargo clippy --all-targets -- -D warnings)
# Each half of the facade alone and the library build (what scripts/build-wasm.sh builds), and the wasm32-only code
# (the global allocator, js::num, the wasm-bindgen-test suites).
(cd wasm && for half in r3 s3 api; do cargo clippy --lib --no-default-features --features "$half" -- -D warnings; done)
(cd wasm && cargo clippy --all-targets --target wasm32-unknown-unknown -- -D warnings)
step "cargo test"
(cd wasm && cargo test)
step "cargo doc (the Rust API reference; broken links are errors)"
(cd wasm && RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --lib)
step "wasm-pack test --node"
# The facade tests run with simd128, as the release build does (the scalar fallbacks are
# covered by the native cargo test).
(cd wasm && RUSTFLAGS="-C target-feature=+simd128" wasm-pack test --node -- --test facade --test sphere_facade --test fuzz --test r3_constructions)
step "tsc --noEmit"
npx tsc --noEmit
step "typedoc (the package's API reference, warnings as errors, nothing written)"
npx typedoc --emit none --treatWarningsAsErrors
step "vitest (unit)"
npx vitest run --project unit
step "vite build"
npx vite build
step "vitest (end-to-end, headless chromium)"
npx vitest run --project e2e
step "vitest (cross-engine smoke: Firefox ESR and WebKitGTK, under Xvfb)"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1920x1080x24" npx vitest run --project engines
