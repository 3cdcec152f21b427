#!/usr/bin/env bash
# Sets up whatever is missing on this machine, then (re)builds the wasm package if its
# sources changed. A second run installs nothing. Usage: setup.sh [--test]
#   --test  also installs what the test suite needs (Debian's chromium, firefox-esr,
#           webkit2gtk-driver and xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$HOME/.cargo/bin:$PATH"

# Pinned tool versions. wasm-bindgen-cli must equal the wasm-bindgen crate in Cargo.lock.
WASM_PACK_VERSION=0.15.1
WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' wasm/Cargo.lock)

step() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }

# 1. npm packages, exactly as locked (skipped when node_modules matches package-lock.json).
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  step "npm ci"
  npm ci --no-audit --no-fund
fi

# 2. Rust: the wasm32 target and the clippy/rustfmt components.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  step "rustup target add wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
for c in clippy rustfmt; do
  if ! rustup component list --installed | grep -q "^$c"; then
    step "rustup component add $c"
    rustup component add "$c"
  fi
done

# 3. wasm-bindgen-cli and wasm-pack at their pinned versions (about 3 minutes each when missing).
if [ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  step "cargo install wasm-bindgen-cli $WASM_BINDGEN_VERSION"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi
if [ "$(wasm-pack --version 2>/dev/null || true)" != "wasm-pack $WASM_PACK_VERSION" ]; then
  step "cargo install wasm-pack $WASM_PACK_VERSION"
  cargo install wasm-pack --version "$WASM_PACK_VERSION" --force
fi

# 4. For the tests: Debian's chromium (playwright-core drives it; it downloads no browser),
#    and a CJK font so that the Chinese teaching page's screenshots show characters.
if [ "${1:-}" = "--test" ]; then
  missing=""
  [ -x /usr/bin/chromium ] || missing="chromium"
  # The cross-engine smoke (tests/engines): Firefox ESR (puppeteer-core over WebDriver BiDi),
  # WebKitGTK's WebKitWebDriver and MiniBrowser (selenium-webdriver), and Xvfb (Firefox runs
  # headed: headless it has no WebGL on these machines).
  [ -x /usr/bin/firefox-esr ] || missing="$missing firefox-esr"
  [ -x /usr/bin/WebKitWebDriver ] || missing="$missing webkit2gtk-driver"
  [ -x /usr/bin/xvfb-run ] || missing="$missing xvfb xauth"
  fc-list 2>/dev/null | grep -qi "wenquanyi\|wqy\|noto sans cjk" || missing="$missing fonts-wqy-microhei"
  if [ -n "$missing" ]; then
    step "apt-get install$missing"
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing
  fi
fi

# 5. The wasm package (only when its sources are newer than the last build).
bash scripts/build-wasm.sh
