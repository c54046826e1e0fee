#!/usr/bin/env bash
# Quick start: installs the missing Debian packages, builds artseg (Release preset,
# build/release) and runs the main job on a bundled recording, printing the result:
#   1. `artseg synth` renders the bundled scene (fixtures/scenes/, default: a chest lid
#      lifted by hand, seen by a Kinect v2) into an artseg-recording/1 folder;
#   2. `artseg estimate` estimates the joint, the states and the part masks, writing
#      result.json, masks/, a PLY of the part and its axis, and overlay pictures;
#   3. `artseg eval` compares the result with the recording's ground truth.
#
#   ./scripts/quickstart.sh [SCENE.json]     SCENE defaults to fixtures/scenes/lid_chest_above_kinect.json
#
# Outputs go to build/release/quickstart/<scene>/ (recording/, result/, part.ply, overlay/).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SCENE="${1:-fixtures/scenes/lid_chest_above_kinect.json}"
PRESET=release
BUILD_DIR="$ROOT/build/$PRESET"

die() { echo "quickstart.sh: $*" >&2; exit 1; }

[[ -f "$SCENE" ]] || die "scene file '$SCENE' not found (the bundled scenes live in fixtures/scenes/)"

"$ROOT/scripts/setup-debian.sh"

echo "quickstart.sh: building the artseg tool (preset '$PRESET', $BUILD_DIR)"
cmake --preset "$PRESET" >/dev/null
cmake --build --preset "$PRESET" --target artseg_cli -j "$(nproc)"

ARTSEG="$BUILD_DIR/port/artseg"
[[ -x "$ARTSEG" ]] || die "the build finished but $ARTSEG is missing"
for command in synth estimate eval; do
  if ! "$ARTSEG" --help 2>/dev/null | grep -qE "^ +$command\b"; then
    die "this artseg has no '$command' command ($ARTSEG --help lists the ones it has)"
  fi
done

NAME="$(basename "$SCENE" .json)"
WORK="$BUILD_DIR/quickstart/$NAME"
RECORDING="$WORK/recording"
mkdir -p "$WORK"

echo "quickstart.sh: artseg synth $SCENE $RECORDING"
"$ARTSEG" synth "$SCENE" "$RECORDING"

echo "quickstart.sh: artseg estimate $RECORDING --out $WORK/result --ply $WORK/part.ply --overlay $WORK/overlay"
"$ARTSEG" estimate "$RECORDING" --out "$WORK/result" --ply "$WORK/part.ply" --overlay "$WORK/overlay"

echo
echo "quickstart.sh: artseg eval $RECORDING $WORK/result   (against the rendered ground truth)"
"$ARTSEG" eval "$RECORDING" "$WORK/result"

echo
echo "quickstart.sh: the result is $WORK/result/result.json (masks in $WORK/result/masks/);"
echo "quickstart.sh: open $WORK/part.ply in MeshLab or CloudCompare, look at $WORK/overlay/*.png."
echo "quickstart.sh: second example, the hand-trajectory fit alone:"
echo "  $ARTSEG fit-track fixtures/tracks/door_arc_35deg.txt"
