#!/usr/bin/env bash
# Install what heelwave's build and tests need, each behind a version check so that a machine
# that has it already spends no time. Pins: wasm-pack.toml.
#
#   scripts/setup.sh [PART...]      parts (default: target bindgen):
#     target    the Rust target wasm32-unknown-unknown (rustup)
#     bindgen   wasm-bindgen-cli (wasm-bindgen and wasm-bindgen-test-runner), from crates.io
#     wasmpack  wasm-pack (the test command's `wasm-pack test --node`), from crates.io
#     browser   Debian's Chromium + ChromeDriver (apt) and playwright-core (npm, tests/e2e)
#     binaryen  wasm-opt from npm binaryen (scripts/node_modules), for scripts/build-site.sh
#     docs      npm marked (scripts/node_modules), which renders docs/model.md for the site
#   --browser   the old spelling of "target bindgen browser binaryen" (everything)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"

parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(target bindgen)
[ "${parts[*]}" = "--browser" ] && parts=(target bindgen browser binaryen docs)

npm_version() { # npm_version DIR PACKAGE -> the installed version, or nothing
  node -p "try{require('./$1/node_modules/$2/package.json').version}catch(e){''}" 2>/dev/null
}

for part in "${parts[@]}"; do
  case "$part" in
    target)
      target=$(pin rust_target)
      if ! rustup target list --installed | grep -qx "$target"; then
        log "adding Rust target $target"
        rustup target add "$target"
      fi
      ;;
    bindgen)
      wb=$(pin wasm_bindgen)
      if ! grep -q "wasm-bindgen = \"=$wb\"" Cargo.toml; then
        echo "Cargo.toml must pin wasm-bindgen = \"=$wb\" (wasm-pack.toml says $wb)" >&2; exit 2
      fi
      if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wb" ] \
          || [ "$(wasm-bindgen-test-runner --version 2>/dev/null | awk '{print $2}')" != "$wb" ]; then
        log "installing wasm-bindgen-cli $wb (about 4 min on 2 cores)"
        # Not --locked: the registry mirror lacks one of its locked dependencies.
        # shellcheck disable=SC2046
        cargo install wasm-bindgen-cli --version "=$wb" $(pin wasm_bindgen_features)
      fi
      ;;
    wasmpack)
      wp=$(pin wasm_pack)
      if [ "$(wasm-pack --version 2>/dev/null | awk '{print $2}')" != "$wp" ]; then
        log "installing wasm-pack $wp"
        cargo install wasm-pack --version "$wp" --locked
      fi
      ;;
    browser)
      if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
        log "installing Debian chromium and chromium-driver"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq
        apt-get install -y -qq chromium chromium-driver >/dev/null
      fi
      pc=$(pin playwright_core)
      if [ "$(npm_version tests/e2e playwright-core)" != "$pc" ]; then
        log "installing playwright-core $pc (npm; no browser download)"
        (cd tests/e2e && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --no-audit --no-fund --loglevel=error "playwright-core@$pc")
      fi
      ;;
    binaryen)
      bv=$(pin binaryen)
      if [ "$(npm_version scripts binaryen)" != "$bv" ]; then
        if ! grep -q "\"binaryen\": \"$bv\"" scripts/package.json; then
          echo "scripts/package.json must pin \"binaryen\": \"$bv\" (wasm-pack.toml says $bv)" >&2; exit 2
        fi
        log "installing binaryen $bv (npm ci in scripts/: wasm-opt)"
        (cd scripts && npm ci --no-audit --no-fund --loglevel=error)
      fi
      ;;
    docs)
      mv=$(node -p "require('./scripts/package.json').dependencies.marked")
      if [ "$(npm_version scripts marked)" != "$mv" ]; then
        log "installing marked $mv (npm ci in scripts/: docs/model.md for the site)"
        (cd scripts && npm ci --no-audit --no-fund --loglevel=error)
      fi
      ;;
    *) echo "setup.sh: unknown part $part (target, bindgen, wasmpack, browser, binaryen, docs)" >&2; exit 2 ;;
  esac
done
