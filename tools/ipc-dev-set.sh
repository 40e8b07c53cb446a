#!/usr/bin/env bash
# ipc-dev-set.sh -- copy issue #15's development set (the 13 IPC temporal
# sets bench_ipc's 60-s record is made on, 320 instances) out of a clone of
# potassco/pddl-instances, into a folder of its own for bench_ipc.
#
# Usage: tools/ipc-dev-set.sh CLONE OUT
#   CLONE  a clone of https://github.com/potassco/pddl-instances: a work
#          tree, or a git directory (bare or not); only git's objects are read
#   OUT    created if missing; gets OUT/ipc-2002/domains/<set>/... and
#          OUT/ipc-2004/domains/<set>/..., the repository's own layout
#
# Then: build/bin/bench_ipc OUT --time-limit 60 --instances all ...
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit "${1:-2}"; }
case "${1:-}" in -h | --help) usage 0 ;; esac
[ $# -eq 2 ] || usage 2
clone=$1
out=$2

sets=()
for domain in depots driverlog rovers satellite zenotravel; do
  sets+=("ipc-2002/domains/$domain-time-automatic" "ipc-2002/domains/$domain-time-simple-automatic")
done
sets+=(ipc-2004/domains/satellite-time-time-windows-strips
  ipc-2004/domains/pipesworld-no-tankage-temporal-deadlines-strips
  ipc-2004/domains/airport-temporal-time-windows-strips)

git_dir=$(git -C "$clone" rev-parse --git-dir 2> /dev/null) || {
  echo "ipc-dev-set.sh: $clone is not a git clone of potassco/pddl-instances" >&2
  exit 1
}
case "$git_dir" in /*) ;; *) git_dir="$clone/$git_dir" ;; esac
mkdir -p "$out"
for set in "${sets[@]}"; do
  git --git-dir "$git_dir" cat-file -e "HEAD:$set" 2> /dev/null || {
    echo "ipc-dev-set.sh: $clone has no $set (is it potassco/pddl-instances?)" >&2
    exit 1
  }
  git --git-dir "$git_dir" archive HEAD "$set" | tar -x -C "$out"
done
count=$(find "$out" -path '*/instances/instance-*.pddl' | wc -l)
echo "ipc-dev-set.sh: ${#sets[@]} sets, $count instances in $out"
