#!/usr/bin/env bash
# The web planner's checks in CI (and by hand): the end-to-end test in Debian's chromium
# and the load test, against a real `rcpso serve` on a free loopback port.
#
#   bash crates/serve/e2e/ci.sh        (from the repository's root)
#
# Installs chromium with apt-get where it is missing, the e2e script's one npm package
# with `npm ci`; screenshots go to target/e2e/.
set -euo pipefail
cd "$(dirname "$0")/../../.."
started=$SECONDS
if ! command -v chromium >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi
(cd crates/serve/e2e && npm ci --no-audit --no-fund --loglevel=error)
cargo build --locked -p rcpso-cli
cargo build --locked -p rcpso-serve --example load
echo "web: installs and builds took $((SECONDS - started)) s"

log=$(mktemp)
target/debug/rcpso serve --addr 127.0.0.1:0 2>"$log" &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$log"' EXIT
addr=""
for _ in $(seq 100); do
    addr=$(sed -n 's|.*serving on http://\([^/]*\)/.*|\1|p' "$log")
    [ -n "$addr" ] && break
    kill -0 "$server" 2>/dev/null || { cat "$log"; exit 1; }
    sleep 0.1
done
[ -n "$addr" ] || { echo "web: the server did not start"; cat "$log"; exit 1; }
echo "web: rcpso serve on $addr (pid $server)"

step=$SECONDS
(cd crates/serve/e2e && RCPSO_URL="http://$addr" E2E_OUT="$PWD/../../../target/e2e" node e2e.mjs)
echo "web: e2e took $((SECONDS - step)) s"
step=$SECONDS
target/debug/examples/load --addr "$addr" --pid "$server" --clients 64 --seconds 10 --warmup 2
echo "web: load test took $((SECONDS - step)) s"
kill "$server"
wait "$server" 2>/dev/null || true
echo "web: all took $((SECONDS - started)) s"
