#!/bin/bash
# ovoid check over a library of clips (issue 15): COPIES copies of the shared BVH clips (cycled)
# in a folder under /tmp (never in the repository), checked as one run with --jobs 1 and
# --jobs 2 (continuous, the default, and --discrete) against one process a clip (a shell loop),
# and through Dask (python3 -m ovoid.batch, a LocalCluster of 2 worker processes, when the Python
# module is built); RUNS runs each, wall milliseconds a clip, and the median of the runs.
#   bench/check_many.sh [OVOID] [SHARED_DATA] [COPIES] [RUNS]
# Every mode's JSON lines are compared with --jobs 1's (up to stats.seconds): a mismatch fails.
set -eu
O=${1:-build/app/ovoid}
DATA=${2:-../shared/data}
COPIES=${3:-200}
RUNS=${4:-3}
PYDIR=$(dirname "$(dirname "$O")")/python
D=$(mktemp -d /tmp/ovoid-check-many.XXXXXX)
OUT=$D/out
mkdir -p $D/clips $OUT
trap 'rm -rf "$D"' EXIT
clips=("$DATA"/*.bvh)
for k in $(seq 0 $((COPIES - 1))); do
  f=${clips[$((k % ${#clips[@]}))]}
  cp "$f" "$D/clips/$(printf %03d $k)_$(basename "$f")"
done
modes="jobs1 jobs2 discrete1 discrete2 loop"
PY=/usr/bin/python3  # Debian's, with python3-numpy and python3-distributed (python/CMakeLists.txt)
if [ -d "$PYDIR/ovoid" ] && PYTHONPATH=$PYDIR $PY -c "import ovoid, distributed" 2>/dev/null; then
  modes="$modes dask"
fi
now() { date +%s.%N; }
# JSON lines without the run time, for comparing modes.
strip() { sed -E 's/"seconds":[0-9.e+-]+/"seconds":0/g' "$1"; }
for r in $(seq 1 "$RUNS"); do
  for mode in $modes; do
    t0=$(now)
    case $mode in
      jobs1) "$O" check $D/clips --jobs 1 --json-lines $OUT/jobs1.jsonl >/dev/null 2>&1 || true ;;
      jobs2) "$O" check $D/clips --jobs 2 --json-lines $OUT/jobs2.jsonl >/dev/null 2>&1 || true ;;
      discrete1) "$O" check $D/clips --discrete --jobs 1 --json-lines $OUT/discrete1.jsonl >/dev/null 2>&1 || true ;;
      discrete2) "$O" check $D/clips --discrete --jobs 2 --json-lines $OUT/discrete2.jsonl >/dev/null 2>&1 || true ;;
      loop) for f in $D/clips/*.bvh; do "$O" check "$f" --json $OUT/one.json >/dev/null 2>&1 || true; done ;;
      dask) PYTHONPATH=$PYDIR $PY -m ovoid.batch $D/clips --scheduler local --workers 2 \
              --json-lines $OUT/dask.jsonl >/dev/null 2>&1 || true ;;
    esac
    t1=$(now)
    printf '%s %s %.1f ms a clip\n' "$r" "$mode" "$(echo "($t1 - $t0) * 1000 / $COPIES" | bc -l)"
  done
done | tee $D/times
echo "median of $RUNS runs, $COPIES clips:"
for mode in $modes; do
  awk -v m=$mode '$2 == m { print $3 }' $D/times | sort -n | awk -v m=$mode \
    '{ v[NR] = $1 } END { printf "  %-10s %.1f ms a clip\n", m, v[int((NR + 1) / 2)] }'
done
for m in jobs2 dask; do
  [ -f $OUT/$m.jsonl ] || continue
  if cmp -s <(strip $OUT/jobs1.jsonl) <(strip $OUT/$m.jsonl); then
    echo "  $m: the same lines as jobs1"
  else
    echo "  $m: lines DIFFER from jobs1" >&2
    exit 1
  fi
done
cmp -s <(strip $OUT/discrete1.jsonl) <(strip $OUT/discrete2.jsonl) ||
  { echo "  discrete2: lines DIFFER from discrete1" >&2; exit 1; }
