#!/usr/bin/env bash
# The one command that regenerates the paper's Section IV figures and tables into a folder:
#   bash tools/make_report.sh [quick|paper] [OUTDIR]        (defaults: quick results)
# Builds (tools/suite.sh build; skip with UAVVLC_NO_BUILD=1), then runs bench_all three times
# with the profile's budgets and seeds:
#   main.json      --profile P --record-paths                     Fig. 3, the table, Fig. 2(b)
#   altitude.json  --gu-counts 10,15,20 --altitudes 10:25:1       Fig. 2(a)
#   learning.json  --planners td3-plain,td3,td3-large --gu-counts 10   Fig. 2(c)
# and renders every figure (PNG + SVG), table.md and report.md with tools/plot_figures.py.
# Planners that are not registered in this build are left out (and said so in COMMAND.md and
# report.md), never faked. Overrides (environment): UAVVLC_ALT_PLANNERS, UAVVLC_ALTITUDES,
# UAVVLC_LEARN_PLANNERS, UAVVLC_LEARN_GU_COUNT (space- or comma-separated lists).
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-quick}
out=${2:-results}
case "$profile" in
  quick) alt_default="scan greedy-rrt aco-rrt" ;;      # TD3 x 16 altitudes x 3 I x seeds is hours
  paper) alt_default="scan greedy-rrt aco-rrt td3" ;;
  *) echo "usage: bash tools/make_report.sh [quick|paper] [OUTDIR]" >&2; exit 2 ;;
esac
alt_planners=${UAVVLC_ALT_PLANNERS:-$alt_default}
altitudes=${UAVVLC_ALTITUDES:-10:25:1}
learn_planners=${UAVVLC_LEARN_PLANNERS:-td3-plain td3 td3-large}
learn_gu=${UAVVLC_LEARN_GU_COUNT:-10}
py=/usr/bin/python3  # Debian's, with python3-matplotlib

build=${UAVVLC_BUILD_DIR:-build}
[ "${UAVVLC_NO_BUILD:-0}" = 1 ] || bash tools/suite.sh build
bench=$build/bench_all
mkdir -p "$out"
# Only what this script writes (a README.md kept in OUTDIR stays).
rm -f "$out"/{main,altitude,learning}.{json,txt} "$out"/fig*.{png,svg} "$out"/{report,table,COMMAND}.md

registered=$("$bench" --list-planners | grep -v '^ ')
log="$out/COMMAND.md"
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
dirty=$(git status --porcelain --untracked-files=no 2>/dev/null | grep -v " $out/" || true)
{
  echo "# How these results were made"
  echo
  echo "    bash tools/make_report.sh $profile $out"
  echo
  echo "- commit: \`$commit\`$([ -n "$dirty" ] && echo ' (with uncommitted changes to tracked files)')"
  echo "- date (UTC): $(date -u +%Y-%m-%dT%H:%M:%SZ); machine: $(nproc) cores, $(uname -sm)"
  echo "- registered planners: $(echo $registered)"
  echo
  echo "The bench_all runs, in order (each output's \`config\` reproduces it with \`bench_all --config\`):"
  echo
} >"$log"

# Keeps the registered names of a list; notes the others.
available() {
  local what=$1 kept=() p
  shift
  for p in $(echo "$@" | tr ',' ' '); do
    if grep -qx -- "$p" <<<"$registered"; then kept+=("$p"); else echo "- $what: planner $p is not registered in this build; left out" >>"$log.notes"; fi
  done
  (IFS=,; echo "${kept[*]:-}")
}

bench_run() {  # NAME ARGS...: runs bench_all, keeps its table, logs command and wall time
  local name=$1 t0
  shift
  set -- "$@" --threads "${UAVVLC_THREADS:-$(nproc)}"  # results are identical whatever the thread count
  t0=$(date +%s)
  echo "make_report: bench_all $* --out $out/$name.json" >&2
  "$bench" "$@" --out "$out/$name.json" >"$out/$name.txt"
  echo "- \`bench_all $* --out $out/$name.json\` ($(( $(date +%s) - t0 )) s)" >>"$log"
}

rm -f "$log.notes"
bench_run main --profile "$profile" --record-paths

alt=$(available "Fig. 2(a)" "$alt_planners")
if [ -n "$alt" ]; then
  bench_run altitude --profile "$profile" --planners "$alt" --gu-counts 10,15,20 --altitudes "$altitudes"
fi

# Fig. 2(c): TD3 variants whose learning curves at I = learn_gu main.json does not carry already.
learn=$(available "Fig. 2(c)" "$learn_planners")
if [ -n "$learn" ]; then
  learn=$("$py" - "$out/main.json" "$learn" "$learn_gu" <<'EOF'
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
have = {r["planner"] for r in runs if r["gu_count"] == int(sys.argv[3]) and "learning_curve" in r.get("info", {})}
print(",".join(p for p in sys.argv[2].split(",") if p not in have))
EOF
)
  [ -n "$learn" ] && bench_run learning --profile "$profile" --planners "$learn" --gu-counts "$learn_gu"
fi

jsons=("$out/main.json")
[ -f "$out/altitude.json" ] && jsons+=("$out/altitude.json")
[ -f "$out/learning.json" ] && jsons+=("$out/learning.json")
echo "- \`/usr/bin/python3 tools/plot_figures.py --out $out ${jsons[*]}\`" >>"$log"
"$py" tools/plot_figures.py --out "$out" "${jsons[@]}"
if [ -f "$log.notes" ]; then
  { echo; echo "Left out:"; echo; cat "$log.notes"; } >>"$log"
  { echo; cat "$log.notes"; } >>"$out/report.md"
  rm -f "$log.notes"
fi
echo "make_report: wrote $out/ (report.md, table.md, COMMAND.md, figures)" >&2
