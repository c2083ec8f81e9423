#!/usr/bin/env bash
# Load test of the release server on this machine, in one run:
#
#  1. closed loop (wrk): the most requests per second each endpoint sustains, as a
#     ratio to /healthz, which does no work and so is the framework's ceiling. The
#     endpoints are measured in turn, ROUNDS times, and the best round counts: other
#     work on the machine can only lower a figure, never raise it;
#  2. open loop (benches/open_loop.rs, like wrk2: a constant rate of half that
#     maximum, latencies measured from the intended send time, so a stall is not
#     hidden by coordinated omission): p50, p99 and p99.9.
#
# Usage: bench/load.sh            (from anywhere; builds, starts, measures, stops)
# Env:   DURATION=10 (seconds of each open-loop run), ROUNDS=3 and ROUND_SECONDS=5
#        (closed loop), LOAD_FRACTION=0.5 (open-loop rate as a fraction of the
#        maximum), CONNECTIONS=64, THREADS (wrk threads; default: the load
#        generator's CPUs), ONLY (an extended regular expression: only the rows whose
#        PATH|ACCEPT-ENCODING matches it, and the /healthz rows they are compared with),
#        and CARGO_TARGET_DIR as for cargo.
#
# Only 127.0.0.1 is loaded; every measurement is bounded in time; the server is
# stopped on exit. With two or more CPUs the server is pinned to the first half and
# the load generators to the rest, so they do not take each other's cores.
set -euo pipefail
cd "$(dirname "$0")/.."

DURATION="${DURATION:-10}"
ROUNDS="${ROUNDS:-3}"
ROUND_SECONDS="${ROUND_SECONDS:-5}"
LOAD_FRACTION="${LOAD_FRACTION:-0.5}"
CONNECTIONS="${CONNECTIONS:-64}"
say() { printf '%s\n' "$*" >&2; }

if ! command -v wrk >/dev/null; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    say "installing wrk"
    apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends wrk >/dev/null
  else
    say "bench/load.sh needs wrk (Debian: apt-get install wrk)"; exit 1
  fi
fi
# shellcheck source=bench/server.sh
source bench/server.sh
scratch_random_lua="$scratch/random.lua"

# PATH|ACCEPT-ENCODING. Uncompressed answers measure our work; the page's own request
# with the browser's Accept-Encoding measures a slider move as a student makes it.
# A repeated question is answered from the answer cache (src/http/answers.rs); a PATH
# starting with `random:` asks a new question every time (x0 drawn at random by a wrk
# script), so those rows measure the solve, serialization and compression themselves.
# Random rows are closed loop only.
browser="gzip, deflate, br"
endpoints=(
  "/healthz|identity"
  "/solve?x0=8&v0=2&u_max=3|identity"
  "random:/solve?v0=2&u_max=3|identity"
  "/solve?x0=8&v0=2&u_max=3|br"
  "/solve?x0=8&v0=2&u_max=3&u_min=-1&x_target=-1&v_target=0.5&v_max=4|identity"
  "random:/solve?v0=2&u_max=3&u_min=-1&x_target=-1&v_target=0.5&v_max=4|identity"
  "/healthz|$browser"
  "/solve?x0=8&v0=2&u_max=3&curve=true|$browser"
  "random:/solve?v0=2&u_max=3&curve=true|$browser"
  "/trajectory?x0=8&v0=2&u_max=3&samples=1000|identity"
)
if [ "$(curl -s -o /dev/null -w '%{http_code}' "$base/simulate?x0=8&v0=2&u_max=3")" = 200 ]; then
  endpoints+=("/simulate?x0=8&v0=2&u_max=3|identity")
fi
endpoints+=("/trajectory?x0=8&v0=2&u_max=3&samples=400|br")
if [ -n "${ONLY:-}" ]; then
  chosen=()
  for entry in "${endpoints[@]}"; do
    if [[ "$entry" == /healthz\|* ]] || grep -Eq -- "$ONLY" <<<"$entry"; then chosen+=("$entry"); fi
  done
  endpoints=("${chosen[@]}")
fi

# wrk script for the random rows: every request a new x0 in (−10, 10).
cat >"$scratch_random_lua" <<'LUA'
math.randomseed(42)
request = function()
  return wrk.format("GET", wrk.path .. "&x0=" .. string.format("%.17g", math.random() * 20 - 10))
end
LUA

say "server $base (CPUs $server_cpus), load generators on CPUs $load_cpus;"
say "$CONNECTIONS connections; closed loop $ROUNDS x $ROUND_SECONDS s, open loop $DURATION s"
printf '\n# %s, %s CPUs (%s), load average %s\n' "$(date -u +%FT%TZ)" "$cpus" \
  "$(lscpu | sed -n 's/^Model name: *//p' | head -1)" "$(cut -d' ' -f1-3 /proc/loadavg)"

# The server's CPU time (user + system, all threads) in clock ticks, from /proc.
server_ticks() { awk '{ print $14 + $15 }' "/proc/$server_pid/stat"; }
ticks_per_second="$(getconf CLK_TCK)"

declare -A max_rps rounds errors cpu_us
for entry in "${endpoints[@]}"; do
  endpoint="${entry%|*}" encoding="${entry##*|}"
  if [ "${endpoint#random:}" != "$endpoint" ]; then endpoint="${endpoint#random:}&x0=1"; fi
  curl -sf -o /dev/null -H "accept-encoding: $encoding" "$base$endpoint" # warm
  max_rps["$entry"]=0 rounds["$entry"]="" errors["$entry"]=0 cpu_us["$entry"]="float('inf')"
done
for round in $(seq "$ROUNDS"); do
  say "closed loop, round $round of $ROUNDS"
  for entry in "${endpoints[@]}"; do
    endpoint="${entry%|*}" encoding="${entry##*|}"
    script=()
    if [ "${endpoint#random:}" != "$endpoint" ]; then
      endpoint="${endpoint#random:}" script=(-s "$scratch_random_lua")
    fi
    before="$(server_ticks)"
    "${on_load_cpus[@]}" wrk -t"$THREADS" -c"$CONNECTIONS" -d"${ROUND_SECONDS}s" "${script[@]}" \
      -H "accept-encoding: $encoding" "$base$endpoint" >"$scratch/wrk"
    after="$(server_ticks)"
    rps="$(sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p' "$scratch/wrk")"
    done_requests="$(sed -n 's/^ *\([0-9]*\) requests in .*/\1/p' "$scratch/wrk")"
    # The server's own cost of one request, whatever the load generator could send: the
    # least over the rounds (other work on the machine can only add to it).
    cpu_us["$entry"]="$(python3 -c "print(min(${cpu_us[$entry]}, ($after - $before) / $ticks_per_second * 1e6 / max(1, ${done_requests:-0})))")"
    bad="$(sed -n 's/^ *Non-2xx or 3xx responses: *//p' "$scratch/wrk")"
    socket="$(sed -n 's/^ *Socket errors: *//p' "$scratch/wrk")"
    [ -z "$socket" ] || bad="${bad:-0} (socket errors: $socket)"
    [ -z "$bad" ] || errors["$entry"]="$bad"
    rounds["$entry"]+="${rounds[$entry]:+ / }$(printf '%.0f' "$rps")"
    max_rps["$entry"]="$(python3 -c "print(max($rps, ${max_rps[$entry]}))")"
  done
done
printf '\n## Maximum throughput (wrk -t%s -c%s, %s rounds of %s s, best round)\n\n' \
  "$THREADS" "$CONNECTIONS" "$ROUNDS" "$ROUND_SECONDS"
printf 'The last two columns are the server'"'"'s CPU time per request (user + system, all its threads,\n'
printf 'from /proc) and /healthz'"'"'s divided by the row'"'"'s: the throughput ratio the server would reach\n'
printf 'if it alone were the limit, whatever the load generator manages to send.\n\n'
printf '| endpoint | Accept-Encoding | requests/s | ratio to /healthz | rounds | errors | server CPU µs/request | CPU ratio |\n'
printf '| --- | --- | ---: | ---: | --- | ---: | ---: | ---: |\n'
for entry in "${endpoints[@]}"; do
  endpoint="${entry%|*}" encoding="${entry##*|}" rps="${max_rps[$entry]}"
  # Each row against /healthz with the same Accept-Encoding (identity if none).
  reference="${max_rps[/healthz|$encoding]:-${max_rps[/healthz|identity]}}"
  ratio="$(python3 -c "print(f'{$rps / $reference:.3f}')")"
  cpu_reference="${cpu_us[/healthz|$encoding]:-${cpu_us[/healthz|identity]}}"
  cpu="$(python3 -c "print(f'{${cpu_us[$entry]}:.2f}')")"
  cpu_ratio="$(python3 -c "print(f'{$cpu_reference / ${cpu_us[$entry]}:.3f}')")"
  printf '| `%s` | %s | %.0f | %s | %s | %s | %s | %s |\n' "$endpoint" "$encoding" "$rps" "$ratio" \
    "${rounds[$entry]}" "${errors[$entry]}" "$cpu" "$cpu_ratio"
done

printf '\n## Latency at %s of the maximum (open loop, %s connections, %s s, from the intended send time)\n\n' \
  "$LOAD_FRACTION" "$CONNECTIONS" "$DURATION"
printf '| endpoint | Accept-Encoding | rate (req/s) | achieved | p50 (ms) | p99 (ms) | p99.9 (ms) | max (ms) | non-2xx | errors |\n'
printf '| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n'
for entry in "${endpoints[@]}"; do
  endpoint="${entry%|*}" encoding="${entry##*|}"
  [ "${endpoint#random:}" = "$endpoint" ] || continue
  rate="$(python3 -c "print(max(1, int(${max_rps[$entry]} * $LOAD_FRACTION)))")"
  say "open loop: $endpoint at $rate/s"
  "${on_load_cpus[@]}" "$open_loop" "$base$endpoint" "$rate" "$DURATION" "$CONNECTIONS" "$encoding" \
    >"$scratch/open_loop.json"
  python3 - "$endpoint" "$encoding" "$scratch/open_loop.json" <<'PY'
import json, sys
endpoint, encoding, path = sys.argv[1:4]
r = json.load(open(path))
print(f"| `{endpoint}` | {encoding} | {r['rate']:.0f} | {r['achieved_rps']:.0f} | {r['p50_ms']:.3f} | "
      f"{r['p99_ms']:.3f} | {r['p999_ms']:.3f} | {r['max_ms']:.3f} | {r['non_2xx']} | {r['errors']} |")
PY
done
