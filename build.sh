#!/usr/bin/env bash
# The two entry points of the README:
#   ./build.sh demo   install what is missing, build (release), run the default scenario (the hunting comparison)
#   ./build.sh test   install what is missing, build (release), run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"
what=${1:-}
case "$what" in
  demo|test) ;;
  *) echo "usage: ./build.sh demo|test" >&2; exit 2 ;;
esac
./install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
if [ "$what" = demo ]; then
  mkdir -p results
  ./build/release/scenarios/raildyn run scenarios/data/hunting/hs_emu_hydraulic_vs_maxwell.yaml -o results/hs_emu_hydraulic_vs_maxwell.h5
  ./build/release/scenarios/raildyn plot results/hs_emu_hydraulic_vs_maxwell.h5 -o results/hs_emu_hydraulic_vs_maxwell_plots
else
  ctest --preset default
fi
