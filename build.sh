#!/usr/bin/env bash
# The two entry points of the README, and the sanitizer run CI adds:
#   ./build.sh demo       install what is missing, build the raildyn binary (release), run the default
#                         scenario (the hunting comparison) and draw its plots
#   ./build.sh test       install what is missing, build everything (release), run the whole test suite
#   ./build.sh sanitize   the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# With CI set (as CI runs it), warnings of our own code are errors.
set -euo pipefail
cd "$(dirname "$0")"
what=${1:-}
case "$what" in
  demo) preset=default ;;
  test) preset=default ;;
  sanitize) preset=asan ;;
  *) echo "usage: ./build.sh demo|test|sanitize" >&2; exit 2 ;;
esac
./install-deps.sh
# ccache keys on paths relative to the checkout, so clones and worktrees share the cache.
export CCACHE_BASEDIR="$PWD"
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake --preset "$preset" -DRAILDYN_WERROR="$werror" >/dev/null
if [ "$what" = demo ]; then
  cmake --build --preset default -j "$(nproc)" --target raildyn
  mkdir -p results
  ./build/release/scenarios/raildyn run scenarios/data/hunting/hs_emu_hydraulic_vs_maxwell.yaml -o results/hs_emu_hydraulic_vs_maxwell.h5
  ./build/release/scenarios/raildyn plot results/hs_emu_hydraulic_vs_maxwell.h5 -o results/hs_emu_hydraulic_vs_maxwell_plots
else
  cmake --build --preset "$preset" -j "$(nproc)"
  ctest --preset "$preset"
fi
