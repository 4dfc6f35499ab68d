# Sourced by build.sh and sanitize.sh: when ccache is installed, sets `launcher` to the CMake
# flags that compile through it, with paths taken relative to the checkout so that another
# clone of the same commit (CI's) hits the cache. Empty otherwise.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
fi
