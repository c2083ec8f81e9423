# Sourced by bench/load.sh and bench/figures_load.sh: builds the release server and the
# open-loop generator, splits the CPUs (the server on the first half, the load generators on
# the rest, when there are two or more), and starts the server on a free loopback port.
# Sets: binary, open_loop, cpus, server_cpus, load_cpus, on_server_cpus, on_load_cpus, THREADS,
# scratch (a folder removed on exit), server_pid and base (http://127.0.0.1:PORT).

say "building the release binary and the load generator"
cargo build --release --locked --quiet --bin bangbang
target_dir="$(cargo metadata --format-version 1 --no-deps |
  python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')"
binary="$target_dir/release/bangbang"
open_loop="$(cargo bench --locked --quiet --bench open_loop --no-run --message-format json |
  python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "open_loop" and m.get("executable"):
        print(m["executable"])')"
[ -x "$open_loop" ] || { say "cannot build benches/open_loop.rs"; exit 1; }

cpus="$(nproc)"
server_cpus="all" load_cpus="all" on_server_cpus=() on_load_cpus=()
if [ "$cpus" -ge 2 ] && command -v taskset >/dev/null; then
  half=$((cpus / 2))
  server_cpus="0-$((half - 1))"
  load_cpus="$half-$((cpus - 1))"
  on_server_cpus=(taskset -c "$server_cpus")
  on_load_cpus=(taskset -c "$load_cpus")
  THREADS="${THREADS:-$((cpus - half))}"
fi
THREADS="${THREADS:-1}"

scratch="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$scratch"
}
trap cleanup EXIT

# A high concurrency limit: here we measure speed, not load shedding.
# Started directly (taskset execs it), so $! is the server itself.
RUST_LOG=warn "${on_server_cpus[@]}" "$binary" serve --addr 127.0.0.1:0 --max-concurrent 100000 \
  >"$scratch/stdout" 2>"$scratch/stderr" &
server_pid=$!
for _ in $(seq 100); do
  grep -q '^listening on ' "$scratch/stdout" 2>/dev/null && break
  sleep 0.1
done
base="$(sed -n 's/^listening on //p' "$scratch/stdout")"
[ -n "$base" ] || { say "the server did not start:"; cat "$scratch/stderr" >&2; exit 1; }
