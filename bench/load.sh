#!/usr/bin/env bash
# Load test of the release server on this machine, in one run:
#
#  1. closed loop (wrk): the most requests per second each endpoint sustains, as a
#     ratio to /healthz, which does no work and so is the framework's ceiling;
#  2. open loop (oha at a constant rate of half that maximum, latencies measured from
#     the intended send time, so a stall is not hidden by coordinated omission):
#     p50, p99 and p99.9.
#
# Usage: bench/load.sh            (from anywhere; builds, starts, measures, stops)
# Env:   DURATION=10 (seconds per measurement), CONNECTIONS=64, THREADS (wrk threads,
#        default: the load generator's CPUs), and CARGO_TARGET_DIR as for cargo.
#
# Only 127.0.0.1 is loaded; every measurement is bounded in time; the server is
# stopped on exit. With two or more CPUs the server is pinned to the first half and
# the load generators to the rest, so they do not take each other's cores.
set -euo pipefail
cd "$(dirname "$0")/.."

DURATION="${DURATION:-10}"
CONNECTIONS="${CONNECTIONS:-64}"
say() { printf '%s\n' "$*" >&2; }

if ! command -v wrk >/dev/null; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    say "installing wrk"
    apt-get install -y -q --no-install-recommends wrk >/dev/null
  else
    say "bench/load.sh needs wrk (Debian: apt-get install wrk)"; exit 1
  fi
fi
if ! command -v oha >/dev/null; then
  say "installing oha (constant-rate load generator; a few minutes, once)"
  cargo install oha --locked --quiet
fi

say "building the release binary"
cargo build --release --locked --quiet --bin bangbang
target_dir="$(cargo metadata --format-version 1 --no-deps |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"
binary="$target_dir/release/bangbang"

cpus="$(nproc)"
server_cpus="" load_cpus=""
if [ "$cpus" -ge 2 ] && command -v taskset >/dev/null; then
  half=$((cpus / 2))
  server_cpus="0-$((half - 1))"
  load_cpus="$half-$((cpus - 1))"
  THREADS="${THREADS:-$((cpus - half))}"
fi
THREADS="${THREADS:-1}"
pin() { # pin CPUS COMMAND...
  local cpus="$1"; shift
  if [ -n "$cpus" ]; then taskset -c "$cpus" "$@"; else "$@"; fi
}

scratch="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$scratch"
}
trap cleanup EXIT

# A high concurrency limit: here we measure speed, not load shedding.
RUST_LOG=warn pin "$server_cpus" "$binary" serve --addr 127.0.0.1:0 --max-concurrent 100000 \
  >"$scratch/stdout" 2>"$scratch/stderr" &
server_pid=$!
for _ in $(seq 100); do
  grep -q '^listening on ' "$scratch/stdout" 2>/dev/null && break
  sleep 0.1
done
base="$(sed -n 's/^listening on //p' "$scratch/stdout")"
[ -n "$base" ] || { say "the server did not start:"; cat "$scratch/stderr" >&2; exit 1; }

endpoints=(
  "/healthz"
  "/solve?x0=8&v0=2&u_max=3"
  "/trajectory?x0=8&v0=2&u_max=3&samples=1000"
)
if [ "$(curl -s -o /dev/null -w '%{http_code}' "$base/simulate?x0=8&v0=2&u_max=3")" = 200 ]; then
  endpoints+=("/simulate?x0=8&v0=2&u_max=3")
fi

say "server $base (CPUs ${server_cpus:-all}), load generators on CPUs ${load_cpus:-all};"
say "${DURATION} s per measurement, $CONNECTIONS connections"
printf '\n# %s, %s CPUs (%s), load average %s\n' "$(date -u +%FT%TZ)" "$cpus" \
  "$(lscpu | sed -n 's/^Model name: *//p' | head -1)" "$(cut -d' ' -f1-3 /proc/loadavg)"

declare -A max_rps
printf '\n## Maximum throughput (wrk -t%s -c%s -d%ss)\n\n' "$THREADS" "$CONNECTIONS" "$DURATION"
printf '| endpoint | requests/s | ratio to /healthz | errors |\n| --- | ---: | ---: | ---: |\n'
for endpoint in "${endpoints[@]}"; do
  curl -sf -o /dev/null "$base$endpoint" # warm
  pin "$load_cpus" wrk -t"$THREADS" -c"$CONNECTIONS" -d"${DURATION}s" "$base$endpoint" >"$scratch/wrk"
  rps="$(sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p' "$scratch/wrk")"
  errors="$(sed -n 's/^ *Non-2xx or 3xx responses: *//p' "$scratch/wrk")"
  if grep -q 'Socket errors' "$scratch/wrk"; then
    errors="${errors:-0}; $(sed -n 's/^ *Socket errors: *//p' "$scratch/wrk")"
  fi
  max_rps["$endpoint"]="$rps"
  ratio="$(python3 -c "print(f'{$rps / ${max_rps[/healthz]}:.3f}')")"
  printf '| `%s` | %.0f | %s | %s |\n' "$endpoint" "$rps" "$ratio" "${errors:-0}"
done

printf '\n## Latency at half the maximum (oha -q RATE --latency-correction -c%s -z %ss)\n\n' \
  "$CONNECTIONS" "$DURATION"
printf '| endpoint | rate (req/s) | achieved | p50 (ms) | p99 (ms) | p99.9 (ms) | max (ms) | non-200 |\n'
printf '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n'
for endpoint in "${endpoints[@]}"; do
  rate="$(python3 -c "print(max(1, int(${max_rps[$endpoint]} / 2)))")"
  pin "$load_cpus" oha --no-tui --output-format json -q "$rate" --latency-correction \
    -c "$CONNECTIONS" -z "${DURATION}s" "$base$endpoint" >"$scratch/oha.json"
  python3 - "$endpoint" "$rate" "$scratch/oha.json" <<'PY'
import json, sys
endpoint, rate, path = sys.argv[1], sys.argv[2], sys.argv[3]
report = json.load(open(path))
p = report["latencyPercentiles"]
ms = lambda seconds: f"{1000 * seconds:.3f}" if seconds is not None else "-"
codes = report.get("statusCodeDistribution", {})
bad = sum(n for code, n in codes.items() if code != "200") + sum(report.get("errorDistribution", {}).values())
print(f"| `{endpoint}` | {rate} | {report['summary']['requestsPerSec']:.0f} | {ms(p['p50'])} | "
      f"{ms(p['p99'])} | {ms(p['p99.9'])} | {ms(report['summary']['slowest'])} | {bad} |")
PY
done
