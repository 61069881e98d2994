# Sourced by build.sh, sanitize.sh and fuzz.sh: with ccache installed, a rebuild of unchanged sources
# (CI's fresh clone, a second worktree) is a cache hit. Paths are taken relative to the tree, so
# clones in other folders share entries. Sets CACHE_LAUNCHER to the CMake arguments ("" without ccache).
CACHE_LAUNCHER=""
if command -v ccache >/dev/null 2>&1; then
  CCACHE_BASEDIR="$(pwd)"
  export CCACHE_BASEDIR
  CACHE_LAUNCHER="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
