#!/usr/bin/env bash
# Builds the peer planners MBA is compared with and the second validator:
# OPTIC (optic-clp), POPF (popf) and VAL (Validate), from their upstream
# repositories at the commits docs/PEER_PLANNERS.md names. Nothing of them
# is kept in this repository: the sources are cloned (or taken from --src)
# into --out and built there, and their sources are not edited.
#
# Usage: tools/build-peer-planners.sh [--out DIR] [--src DIR] [--jobs N] [--no-apt]
#   --out DIR   where the sources are checked out and built (default build-peers)
#   --src DIR   take each source from DIR/<owner>+<name> (a clone, a work tree,
#               or a folder holding a clone named repo) instead of cloning
#               it from GitHub
#   --jobs N    compile jobs (default: the number of cores)
#   --no-apt    do not install the build dependencies with apt-get
#
# At the end it prints the three variables the tests and bench_ipc read
# (MBA_OPTIC, MBA_POPF, MBA_VAL; docs/PEER_PLANNERS.md), and writes them to
# DIR/env.sh for `. build-peers/env.sh`. About ten minutes on two cores.
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit "${1:-2}"; }

OUT=build-peers
SRC=
JOBS=$(nproc)
APT=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage 0 ;;
    --out) OUT=${2:?--out needs a folder}; shift 2 ;;
    --src) SRC=${2:?--src needs a folder}; shift 2 ;;
    --jobs) JOBS=${2:?--jobs needs a number}; shift 2 ;;
    --no-apt) APT=0; shift ;;
    *) echo "build-peer-planners: unknown argument '$1'" >&2; usage 2 ;;
  esac
done
[[ "$JOBS" =~ ^[1-9][0-9]*$ ]] || { echo "build-peer-planners: --jobs takes a whole number from 1, not '$JOBS'" >&2; exit 2; }

# The commits MBA's figures were measured with.
declare -A COMMIT=(
  [KCL-Planning/VAL]=3c7a1f330bdab0ba28a4762bb45c3f06c27fb6d4
  [KavrakiLab/optic]=b8f8d9e48620d2b27311e3fbaafdbcb5defe9b15
  [fmrico/popf]=a828f92c589c391ed01ac1a333d67b865f327d65
)
PACKAGES=(git cmake make g++ flex bison libfl-dev coinor-libclp-dev coinor-libcbc-dev coinor-libcgl-dev
  coinor-libosi-dev coinor-libcoinutils-dev libgsl-dev zlib1g-dev libbz2-dev)

say() { printf '[peers %s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }
fail() { echo "build-peer-planners: $*" >&2; exit 1; }

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd -P)
LOGS="$OUT/logs"
mkdir -p "$LOGS"

# Runs a step with its output in a log of its own, shown only when it fails.
step() {
  local name=$1; shift
  say "$name"
  "$@" > "$LOGS/$name.log" 2>&1 || { tail -30 "$LOGS/$name.log" >&2; fail "$name failed (all of it in $LOGS/$name.log)"; }
}

install_packages() {
  [ "$APT" = 1 ] || return 0
  local missing=()
  for p in "${PACKAGES[@]}"; do dpkg -s "$p" > /dev/null 2>&1 || missing+=("$p"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=
  [ "$(id -u)" = 0 ] || sudo=sudo
  step apt-get $sudo sh -c "apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
}

# The git directory holding a repository's history: --src's copy, or a clone.
git_dir_of() {
  local repo=$1 name=${1/\//+}
  if [ -n "$SRC" ]; then
    local base="$SRC/$name"
    for d in "$base/repo" "$base/.git" "$base"; do
      if git --git-dir="$d" rev-parse --git-dir > /dev/null 2>&1; then echo "$d"; return; fi
    done
    fail "$base: not a git clone of $repo (--src wants DIR/<owner>+<name>)"
  fi
  local clone="$OUT/clones/$name.git"
  [ -d "$clone" ] || step "clone-$name" git clone --bare "https://github.com/$repo.git" "$clone"
  echo "$clone"
}

# A tree of the pinned commit in $OUT/<name>: kept (with its build) when it
# is of that commit already, else made afresh.
checkout() {
  local repo=$1 commit=${COMMIT[$1]} tree="$OUT/${1#*/}"
  if [ "$(cat "$tree/.mba-commit" 2> /dev/null)" = "$commit" ]; then
    echo "$tree"
    return
  fi
  local git_dir
  git_dir=$(git_dir_of "$repo")
  git --git-dir="$git_dir" cat-file -e "$commit^{commit}" 2> /dev/null || fail "$repo: commit $commit is not in $git_dir"
  rm -rf "$tree"
  mkdir -p "$tree"
  git --git-dir="$git_dir" archive "$commit" | tar -x -C "$tree"
  echo "$commit" > "$tree/.mba-commit"
  echo "$tree"
}

# POPF predates C++11 and g++ 12 refuses it in its default C++17, so it is
# compiled as C++98; its one file that includes CoinUtils' headers (which
# need C++11) as C++14. That one setting comes from a file of ours CMake
# reads after POPF's own project() call, not from an edit of POPF's files.
popf_settings() {
  cat > "$OUT/popf-settings.cmake" << 'EOF'
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL mba_popf_solver_standard)
function(mba_popf_solver_standard)
  set_source_files_properties("${CMAKE_SOURCE_DIR}/src/popf/solver-clp.cpp"
    DIRECTORY "${CMAKE_SOURCE_DIR}/src/popf" PROPERTIES COMPILE_OPTIONS "-std=gnu++14")
endfunction()
EOF
  echo "$OUT/popf-settings.cmake"
}

install_packages

val=$(checkout KCL-Planning/VAL)
step val-configure cmake -S "$val" -B "$val/build" -DCMAKE_BUILD_TYPE=Release
step val-build cmake --build "$val/build" --target Validate -j "$JOBS"

optic=$(checkout KavrakiLab/optic)
step optic-configure cmake -S "$optic" -B "$optic/build"
step optic-build cmake --build "$optic/build" --target optic-clp -j "$JOBS"

popf=$(checkout fmrico/popf)
step popf-configure cmake -S "$popf" -B "$popf/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-std=gnu++98 \
  -DCMAKE_PROJECT_INCLUDE="$(popf_settings)"
step popf-build cmake --build "$popf/build" --target popf -j "$JOBS"

VAL_BIN=$(find "$val/build" -name Validate -type f -perm -u+x | head -1)
OPTIC_BIN=$(find "$optic/build" -name optic-clp -type f -perm -u+x | head -1)
POPF_BIN=$(find "$popf/build" -name popf -type f -perm -u+x | head -1)
for b in "$VAL_BIN" "$OPTIC_BIN" "$POPF_BIN"; do [ -n "$b" ] || fail "a binary is missing after the build (logs in $LOGS)"; done

# Each must run: a toy problem through both planners, the plans through VAL.
smoke="$OUT/smoke"
mkdir -p "$smoke"
cat > "$smoke/domain.pddl" << 'EOF'
(define (domain smoke)
  (:requirements :durative-actions :typing)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place))
  (:durative-action move
    :parameters (?a ?b - place)
    :duration (= ?duration 2)
    :condition (and (at start (at ?a)) (over all (link ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))
EOF
cat > "$smoke/problem.pddl" << 'EOF'
(define (problem smoke-1) (:domain smoke)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c))
  (:goal (at c)))
EOF
# OPTIC stops at its first plan with -N; POPF always does.
for run in "$OPTIC_BIN -N" "$POPF_BIN"; do
  name=$(basename "${run%% *}")
  step "smoke-$name" sh -c "timeout 60 $run '$smoke/domain.pddl' '$smoke/problem.pddl' > '$smoke/$name.out'"
  grep -E '^[0-9.]+: *\(' "$smoke/$name.out" > "$smoke/$name.plan" || fail "$name gave no plan for the toy problem ($smoke/$name.out)"
  step "validate-$name" "$VAL_BIN" -t 0.001 "$smoke/domain.pddl" "$smoke/problem.pddl" "$smoke/$name.plan"
done

cat > "$OUT/env.sh" << EOF
export MBA_OPTIC=$OPTIC_BIN
export MBA_POPF=$POPF_BIN
export MBA_VAL=$VAL_BIN
EOF
say "built; for the tests and bench_ipc: . $OUT/env.sh"
cat "$OUT/env.sh"
