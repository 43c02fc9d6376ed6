# Shared helpers of heelwave's scripts: read a key from wasm-pack.toml, log.
# Sourced, not run. Usage: pin KEY  -> prints the value of `KEY = "value"`.
HW_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pin() {
  local v
  v=$(sed -n "s/^[[:space:]]*$1[[:space:]]*=[[:space:]]*\"\([^\"]*\)\".*/\1/p" "$HW_ROOT/wasm-pack.toml" | head -n1)
  if [ -z "$v" ]; then echo "wasm-pack.toml has no key $1" >&2; exit 2; fi
  printf '%s' "$v"
}
log() { printf '\n== %s\n' "$*"; }
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

# Stage timing for the test command: `stage NAME` ends the running stage (printing its wall
# time) and starts NAME; `stage_report` (run on exit) ends the last one and prints every
# stage's time and the total, also into target/stage-times.txt, so each CI log says where its
# minutes went.
HW_STAGES=()
HW_STAGE=
HW_STAGE_T0=0
HW_T0=$(date +%s)
stage_end() {
  if [ -n "$HW_STAGE" ]; then
    local dt=$(($(date +%s) - HW_STAGE_T0))
    HW_STAGES+=("$(printf '%6d s  %s' "$dt" "$HW_STAGE")")
    printf '== %s: %d s\n' "$HW_STAGE" "$dt"
    HW_STAGE=
  fi
}
stage() {
  stage_end
  HW_STAGE=$*
  HW_STAGE_T0=$(date +%s)
  log "$*"
}
stage_report() {
  local rc=$? failed=${HW_STAGE:-}
  stage_end
  {
    printf '\n== stage times (wall clock)\n'
    printf '%s\n' "${HW_STAGES[@]}"
    printf '%6d s  total%s\n' "$(($(date +%s) - HW_T0))" "${failed:+ (failed in: $failed)}"
  } | { mkdir -p "$HW_ROOT/target" && tee "$HW_ROOT/target/stage-times.txt"; }
  return $rc
}
