#!/usr/bin/env bash
# Several takes of the scene catalog: `artseg catalog` once per render seed
# offset (0 = the catalog as it is; others re-render every scene with other
# sensor noise, grip and detector errors), each in its own cache, then the
# full estimator's figures of every scene side by side and each take's
# summary. One take's per-scene figure can move by a degree for no real
# reason; what holds over the takes is the evidence.
#
#   scripts/catalog-takes.sh [-t ARTSEG] [-c CACHE_ROOT] [-- CATALOG_ARGS...] 
#     -t  the artseg tool (default build/dev/port/artseg)
#     -c  where the caches go (default build/catalog-takes: <root>/take<offset>/)
#     OFFSETS: env ARTSEG_TAKES, default "0 1000 2000 3000"
#     CATALOG_ARGS: passed to every `artseg catalog` (e.g. --no-person-masks)
# Tables: <root>/take<offset>[-<tag>].txt, tag from ARTSEG_TAKES_TAG.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
TOOL=build/dev/port/artseg
CACHE_ROOT=build/catalog-takes
while getopts "t:c:" opt; do
  case "$opt" in
    t) TOOL="$OPTARG" ;;
    c) CACHE_ROOT="$OPTARG" ;;
    *) echo "usage: $0 [-t ARTSEG] [-c CACHE_ROOT] [-- CATALOG_ARGS...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ -x "$TOOL" ]] || { echo "catalog-takes.sh: '$TOOL' is not an executable artseg tool" >&2; exit 2; }
TAKES=(${ARTSEG_TAKES:-0 1000 2000 3000})
TAG="${ARTSEG_TAKES_TAG:+-$ARTSEG_TAKES_TAG}"
mkdir -p "$CACHE_ROOT"

tables=()
for offset in "${TAKES[@]}"; do
  table="$CACHE_ROOT/take$offset$TAG.txt"
  "$TOOL" catalog --quiet --cache "$CACHE_ROOT/take$offset" --render-seed-offset "$offset" "$@" > "$table"
  tables+=("$table")
done

# Per scene: status, direction error, axis position error, state error, IoU of each take.
echo "full estimator per take (${TAKES[*]}): type (or status) dir_deg axis_cm state IoU"
awk '
  FNR == 1 { take++ }
  $2 == "full" {
    if (!(($1) in row)) { order[++n] = $1 }
    row[$1] = row[$1] sprintf("  | %-8s %6s %6s %6s %-3s %5s", ($3 == "ok" ? $4 : $3), $5, $6, $7, $8, $9)
  }
  END { for (i = 1; i <= n; i++) printf "%-32s%s\n", order[i], row[order[i]] }
' "${tables[@]}"
for k in "${!TAKES[@]}"; do
  echo "take ${TAKES[$k]}: $(grep '^full:' "${tables[$k]}")"
done

# Pooled over every scene of every take: the median and the worst.
pooled() {  # column name, awk field, "worst" = max or min
  local values
  values=$(awk -v f="$2" '$2 == "full" && $3 == "ok" && $f != "-" { print $f }' "${tables[@]}" | sort -g)
  [[ -n "$values" ]] || return 0
  local n median worst
  n=$(wc -l <<< "$values")
  median=$(sed -n "$(( (n + 1) / 2 ))p" <<< "$values")
  if [[ "$3" == max ]]; then worst=$(tail -n 1 <<< "$values"); else worst=$(head -n 1 <<< "$values"); fi
  echo "pooled over ${#TAKES[@]} takes ($n rows): $1 median $median worst $worst"
}
pooled "direction error deg" 5 max
pooled "revolute axis position error cm" 6 max
pooled "part-mask IoU" 9 min
