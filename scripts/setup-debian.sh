#!/usr/bin/env bash
# Installs the Debian 12 packages that artseg's build, tests and cross builds need,
# if any is missing. Idempotent: when all are there it only asks dpkg and exits.
# Runs as root, or through sudo for a user who has it. No questions asked.
#
#   ./scripts/setup-debian.sh          install what is missing
#   ./scripts/setup-debian.sh --check  only list what is missing (exit 1 if any)
#   ./scripts/setup-debian.sh --list   print the package list
set -euo pipefail

# The one list of the packages artseg needs.
ARTSEG_DEBIAN_PACKAGES=(
  # build
  build-essential cmake pkg-config
  # core (header-only)
  libeigen3-dev libnanoflann-dev
  # tests
  catch2
  # port layer: images, JSON, command line
  libopencv-core-dev libopencv-imgcodecs-dev libopencv-imgproc-dev
  nlohmann-json3-dev libcli11-dev
  # cross builds and running their tests
  qemu-user g++-aarch64-linux-gnu g++-arm-linux-gnueabihf
  # the benchmark: callgrind's instruction counts (and its header, valgrind/callgrind.h)
  valgrind
  # fuzzers (libFuzzer comes with clang's runtime libraries)
  clang-14 libclang-rt-14-dev
)

mode=install
case "${1:-}" in
  "") ;;
  --check) mode=check ;;
  --list) printf '%s\n' "${ARTSEG_DEBIAN_PACKAGES[@]}"; exit 0 ;;
  -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "setup-debian.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
esac

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "setup-debian.sh: dpkg-query not found: this script is for Debian 12 (bookworm)" >&2
  exit 1
fi

# A package counts as present only when dpkg says "install ok installed"
# (one dpkg-query call for the whole list).
declare -A installed=()
while read -r pkg state; do
  [[ "$state" == "install ok installed" ]] && installed["$pkg"]=1
done < <(dpkg-query -W -f='${Package} ${Status}\n' "${ARTSEG_DEBIAN_PACKAGES[@]}" 2>/dev/null || true)
missing=()
for pkg in "${ARTSEG_DEBIAN_PACKAGES[@]}"; do
  [[ -n "${installed[$pkg]:-}" ]] || missing+=("$pkg")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup-debian.sh: all ${#ARTSEG_DEBIAN_PACKAGES[@]} packages are installed"
  exit 0
fi

echo "setup-debian.sh: missing: ${missing[*]}"
if [[ "$mode" == check ]]; then
  exit 1
fi

if [[ "$(id -u)" -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "setup-debian.sh: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"
echo "setup-debian.sh: installed ${#missing[@]} package(s)"
