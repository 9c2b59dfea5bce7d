#!/bin/sh
# Side-by-side timing of gouge-stats powerlaw and R's poweRlaw on the same files, in one run.
# Usage: benchmarks/peers/powerlaw_r.sh [GOUGE_STATS_BINARY] [SETS] [THREADS]
#   defaults: build/release/examples/gouge-stats/gouge-stats, 1000 bootstrap sets, 2 threads.
# Prints one line per task for each tool, then the time ratios R / gouge.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:-$root/build/release/examples/gouge-stats/gouge-stats}
sets=${2:-1000}
threads=${3:-2}
data=$root/tests/stats/data
[ -x "$bin" ] || { echo "powerlaw_r.sh: $bin is not an executable (build gouge-stats first)" >&2; exit 1; }
command -v Rscript >/dev/null || { echo "powerlaw_r.sh: Rscript not found (scripts/deps peers)" >&2; exit 1; }

now() { date +%s.%N; }
# gouge-stats: wall time of the whole program (process start and file reading included).
run_gouge() {
  task=$1; shift
  t0=$(now); out=$("$bin" powerlaw "$@" --json); t1=$(now)
  echo "gouge $task seconds=$(echo "$t1 - $t0" | bc -l | sed 's/^\./0./') $out"
}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
{
  run_gouge fires_fit "$data/fires.txt"
  run_gouge words_fit "$data/words.txt" --discrete
  run_gouge words_bootstrap "$data/words.txt" --discrete --bootstrap "$sets" --threads "$threads" --seed 1
  Rscript "$here/powerlaw_r.R" "$data" "$sets" "$threads"
} | tee "$log"
echo "ratio (R seconds / gouge seconds):"
awk '{ for (i = 3; i <= NF; ++i) if ($i ~ /^seconds=/) { split($i, kv, "="); t[$1, $2] = kv[2]; tasks[$2] = 1 } }
     END { for (k in tasks) if (t["gouge", k] > 0) printf "  %s %.1f\n", k, t["R", k] / t["gouge", k] }' "$log"
