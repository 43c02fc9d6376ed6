#!/usr/bin/env bash
# Build the WebAssembly module for the page into the out_dir of wasm-pack.toml (www/pkg).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
"$HW_ROOT/scripts/setup.sh"
log "building the wasm module ($(pin profile), target $(pin target)) into $(pin out_dir)"
wasm-pack build --"$(pin profile)" --target "$(pin target)" --out-dir "$HW_ROOT/$(pin out_dir)" --no-typescript --no-pack
