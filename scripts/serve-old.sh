#!/usr/bin/env bash
# Build the calculator and serve it on loopback: http://127.0.0.1:8080/ (host and port in
# pins.toml; override with HEELWAVE_PORT). Everything runs in the browser. This is the
# development page (www/ as it is, no service worker); the site a host serves is
# scripts/build-site.sh.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
"$HW_ROOT/scripts/build-wasm.sh"
host=$(pin host); port=${HEELWAVE_PORT:-$(pin port)}
log "serving www/ at http://$host:$port/ (Ctrl-C to stop)"
exec python3 -m http.server "$port" --bind "$host" --directory "$HW_ROOT/www"
