#!/usr/bin/env bash
# Build the calculator and serve it on loopback: http://127.0.0.1:8080/ (host and port in
# wasm-pack.toml; override with HEELWAVE_PORT). Everything runs in the browser. This is the
# development page (www/ as it is, no service worker) with the site's help and model pages;
# the site a host serves is scripts/build-site.sh.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
# The model's description (model.html, which every help link opens) is rendered by npm
# marked: installed here when missing, so that the page served is the site's, help included.
"$HW_ROOT/scripts/setup.sh" docs
"$HW_ROOT/scripts/build-wasm.sh"
host=$(pin host); port=${HEELWAVE_PORT:-$(pin port)}
log "serving www/ at http://$host:$port/ (Ctrl-C to stop)"
exec python3 -m http.server "$port" --bind "$host" --directory "$HW_ROOT/www"
