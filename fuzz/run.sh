#!/usr/bin/env bash
# A bounded fuzz run of every target: fuzz/run.sh [SECONDS_PER_TARGET] (default 60).
#
# Needs cargo-fuzz (`cargo install cargo-fuzz --locked`) and libFuzzer's sanitizer
# runtime, which stable Rust has behind RUSTC_BOOTSTRAP=1 (no nightly toolchain needed).
# Starts from the corpus in fuzz/corpus/<target> (seeds: the presets, the sweep files, a
# record, CDR and uplink seeds) and works on a copy, so the repository's corpus only
# changes when you copy new finds back. A crash stops the run with its input saved in
# fuzz/artifacts/<target>/; reproduce it with
#   RUSTC_BOOTSTRAP=1 cargo fuzz run -O <target> fuzz/artifacts/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")"
secs=${1:-60}
export RUSTC_BOOTSTRAP=1
command -v cargo-fuzz >/dev/null || { echo "fuzz: cargo-fuzz is missing: cargo install cargo-fuzz --locked" >&2; exit 1; }
targets=(config sweep_file cdr_msgs uplinks record)
cargo fuzz build -O 2>&1 | tail -1
work=$(mktemp -d /tmp/v2x-fuzz.XXXXXX)
trap 'rm -rf "$work"' EXIT
for t in "${targets[@]}"; do
  mkdir -p "$work/$t"
  cp -r corpus/"$t"/. "$work/$t"/
  echo "== fuzz $t for $secs s" >&2
  # -rss_limit_mb: a target must never need much memory; -max_len: inputs up to 64 kB.
  cargo fuzz run -O "$t" "$work/$t" -- -max_total_time="$secs" -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 2>"$work/$t.log" || { tail -40 "$work/$t.log" >&2; echo "fuzz: $t FAILED" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$t.log" | sed "s/^/  $t: /" >&2
  echo "  $t: corpus $(ls "$work/$t" | wc -l) inputs" >&2
done
echo "fuzz: every target ran $secs s without a crash" >&2
