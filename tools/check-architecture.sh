#!/usr/bin/env bash
# Checks the module layering of docs/ARCHITECTURE.md: every #include "x/..."
# in src/<module>/ must name the module itself or one it may depend on. This
# is where the NEVER rules are enforced (core knows nothing of sim, nav,
# pddl, planner or motivations; pddl, planner and reactive know nothing of
# core; sim knows nothing of core, behaviors or motivations).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root/src"

declare -A allowed=(
  [geometry]=""
  [io]=""
  [core]="geometry io"
  [trace]="core geometry"
  [nav]="geometry io"
  [sim]="geometry nav io"
  [pddl]="io"
  [planner]="pddl io"
  [reactive]="planner pddl"
  [behaviors]="core nav geometry"
  [application]="core pddl reactive nav geometry io"
  [motivations]="core nav reactive planner pddl geometry application io"
  [scenario]="*"
  [sim_node]="scenario net core"
  [evaluation]="scenario motivations application nav io geometry core"
  [viz]="geometry nav io"
  [net]="core geometry planner pddl"
  [bridge]="core trace motivations net geometry"
)

status=0
for dir in */; do
  module=${dir%/}
  if [ -z "${allowed[$module]+set}" ]; then
    echo "architecture: src/$module is not a module of docs/ARCHITECTURE.md (add it to tools/check-architecture.sh)" >&2
    status=1
    continue
  fi
  [ "${allowed[$module]}" = "*" ] && continue
  while IFS=: read -r file line text; do
    target=$(sed -E 's/.*#include "([^/"]+)\/.*/\1/' <<<"$text")
    [ "$target" = "$module" ] && continue
    case " ${allowed[$module]} " in
      *" $target "*) ;;
      *)
        echo "architecture: src/$file:$line: $module must not include $target ($text)" >&2
        status=1
        ;;
    esac
  done < <(grep -rnE '^\s*#\s*include "[^/"]+/' "$module" || true)
done
[ $status -eq 0 ] && echo "architecture: every module includes only what it may"
exit $status
