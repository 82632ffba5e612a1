# Sourced by the scripts/results_*.sh: checks the beams-design path given as $1, makes it
# absolute in $bin, and moves to the repository root.
if [[ $# -ne 1 ]]; then
  echo "usage: $0 path/to/beams-design" >&2
  exit 2
fi
bin=$1
if [[ $bin == */* ]]; then bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin"); fi
if ! command -v "$bin" >/dev/null; then
  echo "$0: no beams-design executable at '$1'" >&2
  exit 2
fi
cd "$(dirname "${BASH_SOURCE[0]}")/.."
