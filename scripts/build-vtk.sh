#!/usr/bin/env bash
# Builds and installs VTK (default 9.7.0) for headless rendering with OSMesa, with only the
# modules this project needs and Python wrapping for /usr/bin/python3, into a cache
# directory outside the clone:
#   ${PREINTEGRATION_CACHE:-$HOME/.cache/preintegration}/vtk-<version>-osmesa-<hash>/
#     build/    the CMake/Ninja build tree (kept: rerunning continues an interrupted build)
#     install/  the install tree (VTK_DIR is install/lib/cmake/vtk-<major.minor>)
#     BUILD-INFO  version, options, build time, sizes (written when the install finished)
# <hash> is a short hash of the version and of the CMake options below: changing either
# makes a new directory; an existing finished one is reused as it is.
#
# The source: VTK_SOURCE_DIR=/path/to/vtk (a checkout or an export of the tag), else
# $CACHE/src/vtk-<version>, cloned from VTK_GIT_URL at tag v<version> when missing (needs
# the network). The source's own version (CMake/vtkVersion.cmake) must match.
#
# Usage: scripts/build-vtk.sh                  build (or reuse), print VTK_DIR
#        scripts/build-vtk.sh --print-dir        print the cache directory only (no build)
#        scripts/build-vtk.sh --print-vtk-dir    print VTK_DIR only (no build)
# Environment: VTK_VERSION (9.7.0), VTK_SOURCE_DIR, VTK_GIT_URL, PREINTEGRATION_CACHE,
#              VTK_JOBS (2), VTK_NICE (19), PYTHON (/usr/bin/python3), VTK_SKIP_DEPS=1.
set -euo pipefail

VTK_VERSION="${VTK_VERSION:-9.7.0}"
VTK_GIT_URL="${VTK_GIT_URL:-https://gitlab.kitware.com/vtk/vtk.git}"
CACHE="${PREINTEGRATION_CACHE:-$HOME/.cache/preintegration}"
JOBS="${VTK_JOBS:-2}"
NICE="${VTK_NICE:-19}"
PYTHON="${PYTHON:-/usr/bin/python3}"
here="$(cd "$(dirname "$0")" && pwd)"

# The modules the project uses (vtk.module, CMakeLists.txt's find_package, the Python tests
# and the CLI); everything else stays off. VTK::glad replaces 9.1's VTK::glew/VTK::opengl.
modules=(
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
  CommonTransforms RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2
  RenderingFreeType RenderingAnnotation RenderingUI InteractionStyle ImagingCore
  ImagingSources ImagingGeneral ImagingColor ImagingMath IOImage IOXML IOLegacy
  FiltersCore FiltersGeneral FiltersSources TestingCore TestingRendering
  Python WrappingPythonCore
)

options=(
  -DCMAKE_BUILD_TYPE=Release
  -DBUILD_SHARED_LIBS=ON
  -DVTK_BUILD_TESTING=OFF
  -DVTK_BUILD_EXAMPLES=OFF
  -DVTK_BUILD_DOCUMENTATION=OFF
  -DVTK_BUILD_ALL_MODULES=OFF
  -DVTK_ENABLE_REMOTE_MODULES=OFF
  -DVTK_USE_MPI=OFF
  -DVTK_USE_CUDA=OFF
  -DVTK_ENABLE_CATALYST=OFF
  -DVTK_SMP_IMPLEMENTATION_TYPE=STDThread
  -DVTK_WRAP_PYTHON=ON
  -DVTK_PYTHON_VERSION=3
  "-DPython3_EXECUTABLE=$PYTHON"
  # Headless: no X, no Wayland, no EGL; vtkRenderWindow is then vtkOSOpenGLRenderWindow,
  # which loads Mesa's libOSMesa at run time (9.7 always builds it; 9.1 needed
  # VTK_OPENGL_HAS_OSMESA=ON, added below when the source still has that option).
  -DVTK_USE_X=OFF
  -DVTK_USE_Wayland=OFF
  -DVTK_OPENGL_HAS_EGL=OFF
  -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON
)
for group in StandAlone Rendering Imaging MPI Qt Tk Views Web; do
  options+=("-DVTK_GROUP_ENABLE_$group=DONT_WANT")
done
for m in "${modules[@]}"; do
  options+=("-DVTK_MODULE_ENABLE_VTK_$m=YES")
done

# The hash names the build: version, options, compiler and Python.
compiler="$(c++ --version 2>/dev/null | head -1 || echo none)"
hash_input="$VTK_VERSION|${options[*]}|$compiler|$("$PYTHON" -V 2>&1)"
hash="$(printf '%s' "$hash_input" | sha1sum | cut -c1-10)"
dir="$CACHE/vtk-$VTK_VERSION-osmesa-$hash"
vtk_dir="$dir/install/lib/cmake/vtk-${VTK_VERSION%.*}"

case "${1:-}" in
  --print-dir) echo "$dir"; exit 0 ;;
  --print-vtk-dir) echo "$vtk_dir"; exit 0 ;;
  "") ;;
  *) echo "usage: $0 [--print-dir | --print-vtk-dir]" >&2; exit 2 ;;
esac

# Ninja's own wall time over all its runs, from build/.ninja_log (a run's entries end in
# order; a new run starts where the end times drop back): counted even for runs that were
# killed before this script could add up its own time (build/.elapsed).
ninja_time() {
  [ -f "$dir/build/.ninja_log" ] || { echo "unknown"; return; }
  awk -F'\t' '!/^#/ { e = $2 + 0; if (e < prev) { total += last; runs++ } prev = e; last = e }
    END { total += last; runs++; s = int(total / 1000);
          printf "%d h %d min (%d runs)\n", s / 3600, (s % 3600) / 60, runs }' \
    "$dir/build/.ninja_log"
}

if [ -f "$dir/BUILD-INFO" ] && [ -f "$vtk_dir/vtk-config.cmake" ]; then
  echo "build-vtk: reusing $dir"
  # A BUILD-INFO written before the Ninja time was recorded gets it (its "build time (all
  # runs)" missed the runs that were killed).
  if ! grep -q '^ninja time' "$dir/BUILD-INFO"; then
    sed -i 's/^build time (all runs)/script time (runs that ended normally)/' "$dir/BUILD-INFO"
    echo "ninja time (all runs, build/.ninja_log) $(ninja_time)" >> "$dir/BUILD-INFO"
  fi
  cat "$dir/BUILD-INFO"
  echo "VTK_DIR=$vtk_dir"
  exit 0
fi

if [ "${VTK_SKIP_DEPS:-0}" != 1 ]; then
  "$here/install-deps.sh" libosmesa6-dev python3-dev git
fi

# The source tree.
src="${VTK_SOURCE_DIR:-$CACHE/src/vtk-$VTK_VERSION}"
if [ ! -f "$src/CMakeLists.txt" ]; then
  if [ -n "${VTK_SOURCE_DIR:-}" ]; then
    echo "build-vtk: VTK_SOURCE_DIR=$VTK_SOURCE_DIR has no CMakeLists.txt" >&2
    exit 1
  fi
  echo "build-vtk: cloning $VTK_GIT_URL at v$VTK_VERSION into $src"
  mkdir -p "$(dirname "$src")"
  git clone --depth 1 --branch "v$VTK_VERSION" "$VTK_GIT_URL" "$src.partial"
  mv "$src.partial" "$src"
fi
src="$(cd "$src" && pwd)"
src_version="$(sed -n 's/^set(VTK_\(MAJOR\|MINOR\|BUILD\)_VERSION \([0-9]*\)).*/\2/p' \
  "$src/CMake/vtkVersion.cmake" | paste -sd.)"
if [ "$src_version" != "$VTK_VERSION" ]; then
  echo "build-vtk: $src is VTK $src_version, not $VTK_VERSION" >&2
  exit 1
fi
if grep -q 'VTK_OPENGL_HAS_OSMESA' "$src/CMake/vtkOpenGLOptions.cmake"; then
  options+=(-DVTK_OPENGL_HAS_OSMESA=ON)
fi

mkdir -p "$dir/build"
# One build at a time in a directory (a second run would start a second Ninja there).
exec 9> "$dir/.lock"
if ! flock -n 9; then
  echo "build-vtk: another build-vtk.sh is running in $dir (its log: $dir/build.log)" >&2
  exit 1
fi
echo "build-vtk: VTK $VTK_VERSION from $src"
echo "build-vtk: $dir (log: $dir/build.log)"
printf '%s\n' "${options[@]}" > "$dir/OPTIONS"

# The time of every run is added up in build/.elapsed, interrupted runs included when the
# shell gets to run its EXIT trap (not for a SIGKILL; ninja_time above counts those too).
start=$(date +%s)
add_elapsed() {
  local prev=0
  [ -f "$dir/build/.elapsed" ] && prev=$(cat "$dir/build/.elapsed")
  echo $((prev + $(date +%s) - start)) > "$dir/build/.elapsed"
  start=$(date +%s)
}
trap add_elapsed EXIT
{
  if [ ! -f "$dir/build/build.ninja" ]; then
    nice -n "$NICE" cmake -S "$src" -B "$dir/build" -G Ninja \
      "-DCMAKE_INSTALL_PREFIX=$dir/install" "${options[@]}"
  fi
  nice -n "$NICE" cmake --build "$dir/build" -j "$JOBS"
  nice -n "$NICE" cmake --install "$dir/build"
} 2>&1 | tee -a "$dir/build.log"
add_elapsed
trap - EXIT
total=$(cat "$dir/build/.elapsed")

site="$(cd "$dir/install" && find . -name vtkmodules -type d -path '*-packages/*' | head -1)"
{
  echo "VTK $VTK_VERSION (OSMesa, no X) from $src"
  echo "built $(date -u +%Y-%m-%dT%H:%MZ) on $(nproc) cores, jobs $JOBS, nice $NICE"
  echo "script time (runs that ended normally) $((total / 60)) min $((total % 60)) s"
  echo "ninja time (all runs, build/.ninja_log) $(ninja_time)"
  echo "install size $(du -sh "$dir/install" | cut -f1), build tree $(du -sh "$dir/build" | cut -f1)"
  echo "python site-packages $dir/install/${site#./}" | sed 's|/vtkmodules$||'
} > "$dir/BUILD-INFO"
cat "$dir/BUILD-INFO"
echo "VTK_DIR=$vtk_dir"
