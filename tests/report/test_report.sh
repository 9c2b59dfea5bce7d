#!/usr/bin/env bash
# scripts/report on a tiny campaign made from the 8x8 fixture run of the figure tests (figures:run):
# copies of it whose config.toml says seed 2, lambda 2.3 V, run.dt halved, the paper's literal
# damping, the paper's event definition and the paper's shear rate, so that every section has data, plus a run without events or summary.json yet and an
# empty directory that runs.csv calls new. Asserts that reproduction.md has a section per
# figure and for both checks, that every PNG it references exists and is not empty, that the page
# is the same when made twice, and that bad input (no results directory; a run without events.csv)
# exits non-zero with a message naming the path and leaves the previous page untouched; and, on a
# campaign without the Δt/2 and damping runs, that both checks say "not yet run" and name the entry.
#
#   tests/report/test_report.sh REPORT_SCRIPT BUILD_DIR FIXTURE_RUN WORK_DIR
set -euo pipefail
report=$1 build=$2 fixture=$3 work=$4
fail() { echo "test_report: FAIL: $*" >&2; exit 1; }
[[ -f "$fixture/events.csv" ]] || fail "$fixture/events.csv: the fixture run (figures:run) is missing"
rm -rf "$work"
mkdir -p "$work/campaign/runs"
runs=$work/campaign/runs
copy() {  # copy NAME SED-EXPRESSION: the fixture run with its config.toml edited
  mkdir "$runs/$1"
  cp "$fixture"/{config.toml,summary.json,events.csv,timeseries.csv} "$runs/$1/"
  [[ -f "$fixture/events.pvd" ]] && cp "$fixture/events.pvd" "$runs/$1/"
  [[ -d "$fixture/snapshots" ]] && cp -r "$fixture/snapshots" "$runs/$1/"
  sed -i -E "$2" "$runs/$1/config.toml"
}
copy default 's/^$//'
copy seed2 's/^(seed +)= 1 /\1= 2 /'
copy V 's/^(lambda +)= 1\.0 /\1= 2.3 /; s/^(orientation +)= "H"/\1= "V"/'
copy half_dt 's/^(dt +)= 0\.005 /\1= 0.0025 /'
copy literal 's/^(damping +)= "calibrated"/\1= "paper-literal"/'
copy paperdef 's/^(k0_method +)= "baseline"/\1= "profile"/; s/^(threshold_factor +)= 2\.0 /\1= 1.0 /; s/^(min_quiet_gap +)= 0\.5 /\1= 0.0 /'
copy slow 's/^(shear_rate +)= 0\.00125 /\1= 1.25e-05 /'
# A run that has just started (no event yet, no summary.json) and one that has not (status new).
copy young 's/^(seed +)= 1 /\1= 3 /'
head -n 2 "$runs/young/events.csv" >"$work/header" && mv "$work/header" "$runs/young/events.csv"
rm "$runs/young/summary.json"
mkdir "$runs/fresh"
grep -q '^seed *= 2 ' "$runs/seed2/config.toml" || fail "could not edit the seed of the copy"
grep -q '^dt *= 0.0025 ' "$runs/half_dt/config.toml" || fail "could not edit the time step of the copy"
grep -q '^damping *= "paper-literal"' "$runs/literal/config.toml" || fail "could not edit the damping of the copy"
grep -q '^min_quiet_gap *= 0.0 ' "$runs/paperdef/config.toml" || fail "could not edit the event definition of the copy"
grep -q '^shear_rate *= 1.25e-05 ' "$runs/slow/config.toml" || fail "could not edit the shear rate of the copy"
# runs.csv with a machine and CPU time for one run (the others fall back to summary.json).
printf 'run,target_strain,strain,steps,n_events,wall_seconds,cpu_seconds,machine,status\ndefault,0.3,0.3,1,1,1,12.5,testbox,done\nfresh,0.3,0,0,0,,,,new\n' \
  >"$work/campaign/runs.csv"

export GOUGE_BUILD_DIR=$build
docs=$work/docs
run_report() { /usr/bin/python3 "$report" --bootstrap 20 --min-events 3 "$@"; }
run_report --results "$work/campaign" --out "$docs" >"$work/stdout" 2>"$work/stderr" \
  || { cat "$work/stderr" >&2; fail "scripts/report exited non-zero"; }
md=$docs/reproduction.md
[[ -s "$md" ]] || fail "$md was not written"
for section in "Fig. 2:" "Fig. 4:" "Fig. 5:" "Fig. 6a:" "Fig. 6b:" "Fig. 7a:" "Fig. 7b:" "Fig. 8:" "Fig. 9:" \
               "Fig. 10:" "Fig. 11:" "Fig. 12:" "The time-step check" "The paper's event definition" \
               "The paper's shear rate" "Damping:" "## The runs" "Where ours differ"; do
  grep -q "^## .*$section\|^$section" "$md" || fail "$md: no section '$section'"
done
grep -q '| testbox |' "$md" || fail "$md: the machine of runs.csv is not in the runs table"
grep -q 'Not started yet (no output, or status new in runs.csv): `fresh`' "$md" || fail "$md: the run not started is not listed"
grep -q 'Left out, not enough data: .*seed 3 (0 steady events)' "$md" || fail "$md: the run without events is not left out"
grep -q 'Not yet run' "$md" && fail "$md: a check says 'not yet run' though the campaign has its runs"
grep -q 'The comparison failed' "$md" && fail "$md: a comparison failed: $(grep 'The comparison failed' "$md")"
n=0
while IFS= read -r png; do
  [[ -s "$docs/$png" ]] || fail "$md references $png, which does not exist in $docs"
  n=$((n + 1))
done < <(grep -o '!\[[^]]*\]([^)]*)' "$md" | sed -E 's/.*\((.*)\)/\1/')
((n >= 13)) || fail "$md references only $n figures"
grep -q '/tmp\|'"$work" "$md" && fail "$md mentions a temporary path"
# The same inputs give the same page.
cp "$md" "$work/first.md"
run_report --results "$work/campaign" --out "$docs" --keep "$work/keep" >/dev/null 2>&1 || fail "second run failed"
cmp -s "$md" "$work/first.md" || { diff "$work/first.md" "$md" | head -20 >&2; fail "the page differs between two runs"; }
[[ -s "$work/keep/6a/fig06_fits.csv" && -s "$work/keep/8/fig08_fits.csv" ]] || fail "--keep did not keep the CSV files"
if run_report --results "$work/campaign" --out "$docs" --keep "$runs" 2>"$work/err0"; then
  fail "--keep on a directory it did not make exited 0"
fi
[[ -d "$runs/default" ]] || fail "--keep replaced a directory it did not make"

# Without the Δt/2 and damping runs both checks say "not yet run" and name the campaign file's entry.
mkdir -p "$work/short/runs"
cp -r "$runs/default" "$runs/seed2" "$work/short/runs/"
printf '[campaign]\nstrain = 0.3\n\n[[grid]]\naxes = [ { key = "run.dt", values = [0.0025] } ]\n' >"$work/short/campaign.toml"
run_report --results "$work/short" --out "$work/docs_short" >/dev/null 2>"$work/stderr_short" \
  || { cat "$work/stderr_short" >&2; fail "scripts/report on the campaign without checks exited non-zero"; }
grep -q "Not yet run. It is the campaign's grid 1 (\`run.dt = 0.0025\`" "$work/docs_short/reproduction.md" \
  || fail "the Δt section does not name grid 1 of campaign.toml"
grep -q 'has no entry for it' "$work/docs_short/reproduction.md" || fail "the damping section does not say the entry is missing"

# Bad input: no results directory.
if run_report --results "$work/nowhere" --out "$work/docs2" 2>"$work/err1"; then fail "a missing results directory exited 0"; fi
grep -q "$work/nowhere" "$work/err1" || fail "the message does not name the missing directory: $(cat "$work/err1")"
[[ ! -e "$work/docs2/reproduction.md" ]] || fail "a page was written for a missing results directory"
# Bad input: a run without events.csv; the previous page stays as it was.
rm "$runs/V/events.csv"
if run_report --results "$work/campaign" --out "$docs" 2>"$work/err2"; then fail "a run without events.csv exited 0"; fi
grep -q "$runs/V/events.csv" "$work/err2" || fail "the message does not name the file: $(cat "$work/err2")"
cmp -s "$md" "$work/first.md" || fail "a failed report changed the previous page"
[[ -z "$(find "$docs" -name '.reproduction*')" ]] || fail "a failed report left temporary files in $docs"
echo "test_report: ok ($n figures)"
