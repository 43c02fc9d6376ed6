#!/usr/bin/env bash
# Install what heelwave's build and tests need, each behind a version check so a machine
# that has it already spends no time: the wasm target, pinned wasm-pack and
# wasm-bindgen-cli (from crates.io), Debian's Chromium + ChromeDriver (browser tests, only
# with --browser), and the npm packages of the end-to-end tests. Pins: wasm-pack.toml.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
want_browser=0
[ "${1:-}" = "--browser" ] && want_browser=1

target=$(pin rust_target)
if ! rustup target list --installed | grep -qx "$target"; then
  log "adding Rust target $target"
  rustup target add "$target"
fi

wp=$(pin wasm_pack)
if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" != "$wp" ]; then
  log "installing wasm-pack $wp (about 3 min)"
  cargo install wasm-pack --locked --version "=$wp"
fi

wb=$(pin wasm_bindgen)
if ! grep -q "wasm-bindgen = \"=$wb\"" Cargo.toml; then
  echo "Cargo.toml must pin wasm-bindgen = \"=$wb\" (wasm-pack.toml says $wb)" >&2; exit 2
fi
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wb" ]; then
  log "installing wasm-bindgen-cli $wb (about 5 min)"
  # Not --locked: the registry mirror lacks one of its locked dependencies.
  cargo install wasm-bindgen-cli --version "=$wb"
fi

if [ $want_browser = 1 ]; then
  if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
    log "installing Debian chromium and chromium-driver"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq chromium chromium-driver >/dev/null
  fi
  pc=$(pin playwright_core)
  if [ "$(node -p "try{require('./tests/e2e/node_modules/playwright-core/package.json').version}catch(e){''}" 2>/dev/null)" != "$pc" ]; then
    log "installing playwright-core $pc (npm; no browser download)"
    (cd tests/e2e && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --no-audit --no-fund --loglevel=error "playwright-core@$pc")
  fi
fi
