#!/usr/bin/env bash
# Regenerate the figures and tidy tables of the docs from the shipped sweeps:
#
#   docs/figures.sh SWEEP...    SWEEP: paper, systems-dense, decisions, realistic-80211p-80,
#                               etsi-highway-80, hidden-terminal-stress-80, paper-eval-80,
#                               decisions-realistic-80, systems-dense-realistic, cam-80,
#                               sumo-highway-density, layout; or all
#
# A sweep runs `v2x-emu sweep --config config/sweeps/SWEEP.toml --out sweep-out/SWEEP`
# (resumable: finished points are reused), then its tidy CSVs go to
# docs/data/{runs,summary}-SWEEP.csv and the figures the docs show to docs/figures/:
# the paper sweep's under their own names, every other sweep's prefixed with its name
# (decisions_blr_vs_vehicles_250m.png). `layout` draws docs/figures/layout_250m.{png,svg}
# (`v2x-emu layout`, the default scenario). All of them take about 15 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./target/release/v2x-emu
[[ -x $bin ]] || cargo build --release
sweeps=(paper systems-dense decisions realistic-80211p-80 etsi-highway-80 hidden-terminal-stress-80 paper-eval-80 decisions-realistic-80 systems-dense-realistic cam-80 sumo-highway-density)
(( $# )) || { sed -n '2,13p' "$0"; exit 2; }
[[ $1 == all ]] && set -- layout "${sweeps[@]}"
for s in "$@"; do
  if [[ $s == layout ]]; then
    for ext in png svg; do "$bin" layout --out "docs/figures/layout_250m.$ext" >/dev/null; done
    echo "figures: docs/figures/layout_250m.{png,svg}"
    continue
  fi
  [[ -f config/sweeps/$s.toml ]] || { echo "figures: no sweep config/sweeps/$s.toml" >&2; exit 2; }
  "$bin" sweep --config "config/sweeps/$s.toml" --out "sweep-out/$s"
  cp "sweep-out/$s/runs.csv" "docs/data/runs-$s.csv"
  cp "sweep-out/$s/summary.csv" "docs/data/summary-$s.csv"
  n=0
  for f in "sweep-out/$s/figures/"*; do
    name=$(basename "$f")
    dest=docs/figures/$name
    [[ $s == paper ]] || dest=docs/figures/${s}_$name
    # Only the figures the docs show (a new one is added by hand, once, on purpose).
    if [[ -e $dest ]]; then cp "$f" "$dest"; n=$((n + 1)); fi
  done
  echo "figures: $s: $n figures and 2 tables refreshed in docs/"
done
