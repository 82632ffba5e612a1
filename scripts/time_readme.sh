#!/usr/bin/env bash
# Times the README's two commands in a fresh clone, for the "Fresh machine" section of
# results/bench.md (beams-bench --fresh-machine FILE includes the table this writes).
#
#   scripts/time_readme.sh [--readme FILE] [--dry-run] OUT.md
#
# The commands are read from README.md (its first two ```sh blocks), not copied here, so the
# timing cannot drift from what a reader runs. The repository's committed HEAD is cloned into a
# temporary folder and each command runs there as written, the first one part by part (its
# `&&` steps: install, configure, build, main job) so the table shows where the time goes.
# Run it as root on the machine to describe (install-deps.sh calls apt-get); it takes about as
# long as a fresh machine does and loads every core. --dry-run prints the commands and steps
# and runs nothing (OUT.md is not needed then).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
readme="$repo/README.md"
dry_run=false
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --dry-run) dry_run=true ;;
    --readme) shift; readme=${1:?time_readme: --readme needs a file} ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "time_readme: unknown option '$1' (expected --dry-run, --readme FILE)" >&2; exit 2 ;;
    *) [ -z "$out" ] || { echo "time_readme: one output file, got '$out' and '$1'" >&2; exit 2; }
       out=$1 ;;
  esac
  shift
done
[ -r "$readme" ] || { echo "time_readme: cannot read '$readme'" >&2; exit 2; }

# The body of the N-th fenced block opened by a line "```sh" (N from 1), lines joined by
# newlines; empty when there is no such block.
sh_block() {
  awk -v want="$1" '
    inside && /^```[[:space:]]*$/ { inside = 0; if (n == want) exit; next }
    inside { if (n == want) print; next }
    /^```sh[[:space:]]*$/ { n++; inside = 1 }
  ' "$readme"
}
first=$(sh_block 1)
second=$(sh_block 2)
for name in first second; do
  [ -n "${!name}" ] || { echo "time_readme: '$readme' has no $name \`\`\`sh block" >&2; exit 2; }
done
# The first command's steps: its `&&`-joined parts, one a line.
steps=()
while IFS= read -r step || [ -n "$step" ]; do
  [ -n "$step" ] && steps+=("$step")
done < <(printf '%s\n' "$first" | sed -e ':a' -e '/\\$/N; s/\\\n//; ta' | tr '\n' ' ' | sed 's/[[:space:]]\{1,\}/ /g; s/[[:space:]]*&&[[:space:]]*/\n/g; s/^[[:space:]]*//; s/[[:space:]]*$//')

if $dry_run; then
  printf 'first command:\n%s\n' "$first"
  for step in "${steps[@]}"; do printf '  step: %s\n' "$step"; done
  printf 'second command:\n%s\n' "$second"
  exit 0
fi
[ -n "$out" ] || { echo "time_readme: name the output file (OUT.md), or give --dry-run" >&2; exit 2; }
: > "$out" || { echo "time_readme: cannot write '$out'" >&2; exit 2; }
out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")

work=$(mktemp -d /tmp/beams_time_readme_XXXXXX)
trap 'rm -rf "$work"' EXIT
git clone -q "$repo" "$work/beams-design"
cd "$work/beams-design"
commit=$(git rev-parse --short=12 HEAD)
log="$work/log.txt"

# Runs one command in the clone; prints its wall time in seconds. On failure, shows the end of
# its output and stops.
timed() {
  local start end
  start=$(date +%s.%N)
  if ! bash -eo pipefail -c "$1" >> "$log" 2>&1; then
    echo "time_readme: failed: $1" >&2
    tail -n 30 "$log" >&2
    exit 1
  fi
  end=$(date +%s.%N)
  echo "$start $end" | awk '{ printf "%.1f", $2 - $1 }'
}
mmss() { awk -v s="$1" 'BEGIN { printf "%dm%04.1fs", int(s / 60), s - 60 * int(s / 60) }'; }

rows=()
total=0
for step in "${steps[@]}"; do
  echo "time_readme: $step" >&2
  seconds=$(timed "$step")
  total=$(awk -v a="$total" -v b="$seconds" 'BEGIN { printf "%.1f", a + b }')
  rows+=("| first, step | \`$step\` | $(mmss "$seconds") |")
done
echo "time_readme: $second" >&2
second_seconds=$(timed "$second")

cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)
os=$(. /etc/os-release 2>/dev/null && echo "${PRETTY_NAME:-}" || true)
{
  echo "Measured by \`scripts/time_readme.sh\` on $(date -u +%Y-%m-%d) at commit \`$commit\`:"
  echo "a fresh clone, no build folder, no compiler cache; ${os:-unknown OS}, $(nproc) cores"
  echo "(${cpu:-unknown CPU}), $(awk '/^MemTotal/ { printf "%.0f", $2 / 1048576 }' /proc/meminfo) GB."
  echo "The install step's time depends on the package mirror and on what is installed already"
  echo "(install-deps.sh skips the packages present)."
  echo
  echo "| command | as in the README | wall time |"
  echo "|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo "| **first**, whole | (the steps above, in one line) | **$(mmss "$total")** |"
  echo "| **second** | \`$second\` | **$(mmss "$second_seconds")** |"
} > "$out"
echo "time_readme: wrote $out" >&2
