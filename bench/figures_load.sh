#!/usr/bin/env bash
# Does PNG rendering starve /solve? One run on this machine:
#
#  - wrk keeps CONNECTIONS (32) connections busy asking for 1200x630 phase-plane PNGs,
#    each of a new start (x0 drawn at random, so the answer cache cannot help);
#  - meanwhile benches/open_loop.rs asks /solve at a constant RATE (100/s) on one
#    connection and reports p50, p99 and p99.9 from each request's intended send time;
#  - the same /solve run is made first with no PNG load, as the baseline.
#
# The PNG answers counted by status: 200 rendered, 503 refused by the bounded render
# pool (with Retry-After), which is how the server keeps /solve answering.
#
# Usage: bench/figures_load.sh   Env: SECONDS_EACH=10 CONNECTIONS=32 RATE=100
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH="${SECONDS_EACH:-10}"
CONNECTIONS="${CONNECTIONS:-32}"
RATE="${RATE:-100}"
say() { printf '%s\n' "$*" >&2; }
command -v wrk >/dev/null || { say "needs wrk (Debian: apt-get install wrk)"; exit 1; }

# shellcheck source=bench/server.sh
source bench/server.sh

solve="$base/solve?x0=8&v0=2&u_max=3"
curl -sf -o /dev/null "$solve"
curl -sf -o /dev/null "$base/figure/phase.png?x0=8&v0=2&u_max=3&width=1200&height=630"

cat >"$scratch/png.lua" <<'LUA'
math.randomseed(7)
request = function()
  return wrk.format("GET", "/figure/phase.png?v0=2&u_max=3&width=1200&height=630&x0="
    .. string.format("%.17g", math.random() * 20 - 10))
end
done = function(summary, latency, requests)
  io.write(string.format("PNG answers: %d in %.1f s; p50 %.1f ms, p99 %.1f ms\n",
    summary.requests, summary.duration / 1e6, latency:percentile(50) / 1e3, latency:percentile(99) / 1e3))
end
LUA

printf '# %s, %s CPUs, load average %s\n' "$(date -u +%FT%TZ)" "$cpus" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '/solve alone, %s/s for %s s: ' "$RATE" "$SECONDS_EACH"
"${on_load_cpus[@]}" "$open_loop" "$solve" "$RATE" "$SECONDS_EACH" 1 identity

# The PNG load; wrk itself counts the answers that are not 2xx (the pool's 503s).
"${on_load_cpus[@]}" wrk -t 1 -c "$CONNECTIONS" -d "$((SECONDS_EACH + 4))s" -s "$scratch/png.lua" \
  "$base/" >"$scratch/wrk.txt" 2>&1 &
wrk_pid=$!
sleep 2
printf '/solve with %s connections asking PNGs, %s/s for %s s: ' "$CONNECTIONS" "$RATE" "$SECONDS_EACH"
"${on_load_cpus[@]}" "$open_loop" "$solve" "$RATE" "$SECONDS_EACH" 1 identity
wait "$wrk_pid"
grep -E 'PNG answers|Non-2xx|Requests/sec' "$scratch/wrk.txt" || cat "$scratch/wrk.txt"
