#!/usr/bin/env bash
# Quick start: installs the missing Debian packages, builds artseg (Release preset,
# build/release) and runs the main job on a bundled input, printing the result.
#
#   ./scripts/quickstart.sh [INPUT]     INPUT defaults to the bundled door track
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# The bundled input: a hand path opening a door by 35 degrees (fixtures/tracks/).
INPUT="${1:-fixtures/tracks/door_arc_35deg.txt}"
PRESET=release
BUILD_DIR="$ROOT/build/$PRESET"

die() { echo "quickstart.sh: $*" >&2; exit 1; }

[[ -f "$INPUT" ]] || die "input file '$INPUT' not found (the bundled tracks live in fixtures/tracks/)"

"$ROOT/scripts/setup-debian.sh"

echo "quickstart.sh: building the artseg tool (preset '$PRESET', $BUILD_DIR)"
cmake --preset "$PRESET" >/dev/null
cmake --build --preset "$PRESET" --target artseg_cli -j "$(nproc)"

ARTSEG="$BUILD_DIR/port/artseg"
[[ -x "$ARTSEG" ]] || die "the build finished but $ARTSEG is missing"
if ! "$ARTSEG" --help 2>/dev/null | grep -qE '^ +fit-track\b'; then
  die "this artseg has no 'fit-track' command yet ($ARTSEG --help lists the ones it has)"
fi

echo "quickstart.sh: artseg fit-track $INPUT"
"$ARTSEG" fit-track "$INPUT"
