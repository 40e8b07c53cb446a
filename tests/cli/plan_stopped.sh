#!/usr/bin/env bash
# `mba plan` with an external planner, stopped by SIGTERM: it must stop the
# planner's process, remove the planner's working folder and exit 1
# (cancelled, no plan). Usage: plan_stopped.sh MBA SOURCE_DIR
set -u
mba=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/tmp"
cat > "$work/planner.sh" << PLANNER
#!/bin/sh
echo \$\$ > "$work/planner.pid"
exec sleep 60
PLANNER
chmod +x "$work/planner.sh"
TMPDIR="$work/tmp" "$mba" plan "$src/domains/mba/domain.pddl" "$src/domains/mba/examples/small.pddl" \
  --planner external --command "$work/planner.sh {domain} {problem}" --timeout 60 > "$work/out" 2>&1 &
mba_pid=$!
for _ in $(seq 100); do [ -s "$work/planner.pid" ] && break; sleep 0.1; done
[ -s "$work/planner.pid" ] || { echo "the planner never started"; kill -KILL "$mba_pid"; exit 1; }
planner_pid=$(cat "$work/planner.pid")
kill -TERM "$mba_pid"
wait "$mba_pid"
rc=$?
status=0
[ "$rc" = 1 ] || { echo "exit status $rc, expected 1"; status=1; }
grep -q "cancelled" "$work/out" || { echo "no 'cancelled' in: $(cat "$work/out")"; status=1; }
left=$(find "$work/tmp" -mindepth 1 | head -5)
[ -z "$left" ] || { echo "left behind: $left"; status=1; }
# Gone, or a zombie nobody has reaped yet (this shell is not its parent).
alive() { case "$(ps -o stat= -p "$1" 2> /dev/null)" in "" | Z*) return 1 ;; *) return 0 ;; esac; }
for _ in $(seq 20); do alive "$planner_pid" || break; sleep 0.1; done
if alive "$planner_pid"; then
  echo "the planner's process $planner_pid still runs"
  kill -KILL "$planner_pid"
  status=1
fi
exit $status
