#!/usr/bin/env bash
# install_consumer.sh BUILD_DIR SOURCE_DIR WORK_DIR
# Installs the built tree into WORK_DIR/prefix, then builds every example two ways:
# with CMake's find_package(scansim) and with pkg-config, and runs each program.
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

echo "== find_package(scansim)"
cmake -S "$src/examples" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_RPATH="$prefix/lib" > "$work/configure.log"
cmake --build "$work/cmake-build" -j 2 > "$work/build.log"
for exe in "$work"/cmake-build/example_*; do
  echo "-- $(basename "$exe")"
  "$exe" "$src/scenes/servo-step.yaml"
done

echo "== pkg-config scansim"
libdir=$(dirname "$(find "$prefix" -name scansim.pc | head -1)")
export PKG_CONFIG_PATH="$libdir"
for c in "$src"/examples/*.c; do
  name=$(basename "$c" .c)
  # shellcheck disable=SC2046
  cc -std=c11 -Wall -Werror "$c" -o "$work/pc_$name" $(pkg-config --cflags --libs scansim) \
     -Wl,-rpath,"$(pkg-config --variable=libdir scansim)" -lm
  echo "-- pc_$name"
  "$work/pc_$name" "$src/scenes/servo-step.yaml"
done
echo "== the installed program and its study program (libexec/scansim/scansim-study)"
"$prefix/bin/scansim" --version
"$prefix/bin/scansim" sweep --help | grep -q "usage: scansim sweep" || { echo "scansim sweep: no usage"; exit 1; }
"$prefix/bin/scansim" tune --help | grep -q "usage: scansim tune" || { echo "scansim tune: no usage"; exit 1; }
# the plots come from the drawing module in <libdir>/scansim/, found from the program itself,
# also when it is found through PATH (argv[0] without a directory)
(cd "$work" && PATH="$prefix/bin:$PATH" scansim run "$src/scenes/servo-step.yaml" --until 0.2 --out "$work/run")
for png in scanner aircraft; do
  [ -s "$work/run/$png.png" ] || { echo "installed scansim run: no $png.png"; exit 1; }
done
# and from scansim-study in <libexecdir>/scansim/ (the tuning's plots)
"$prefix/bin/scansim" tune "$src/tests/study/data/tune_zeta.yaml" -j 1 --quiet --out "$work/tune" > "$work/tune.log"
[ -s "$work/tune/convergence.png" ] || { echo "installed scansim tune: no convergence.png"; exit 1; }
echo "install consumer: ok"
