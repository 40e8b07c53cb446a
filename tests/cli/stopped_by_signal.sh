#!/usr/bin/env bash
# An external planner at work when a signal stops MBA: the planner's
# process must be stopped, its working folder removed, and MBA exit 1.
#   plan: `mba plan`, stopped by SIGTERM, says "cancelled".
#   run:  a simulated `mba run`, stopped by SIGINT, says "stopped by a
#         signal" and writes the records so far ("stopped": true).
# Usage: stopped_by_signal.sh MBA SOURCE_DIR plan|run
set -u
mba=$1
src=$2
mode=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/tmp"
cat > "$work/planner.sh" << PLANNER
#!/bin/sh
echo \$\$ > "$work/planner.pid"
exec sleep 60
PLANNER
chmod +x "$work/planner.sh"
case $mode in
  plan)
    signal=TERM
    said="cancelled"
    TMPDIR="$work/tmp" "$mba" plan "$src/domains/mba/domain.pddl" "$src/domains/mba/examples/small.pddl" \
      --planner external --command "$work/planner.sh {domain} {problem}" --timeout 60 > "$work/out" 2>&1 &
    ;;
  run)
    signal=INT
    said="stopped by a signal"
    cat > "$work/stopped.yaml" << SCENARIO
name: stopped
waypoints: $src/maps/office.waypoints.yaml
seed: 1
duration: "30:00"
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true, engine: external, command: "$work/planner.sh {domain} {problem}"}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p3, to: p8}}
SCENARIO
    TMPDIR="$work/tmp" "$mba" run "$work/stopped.yaml" --out "$work/records" --quiet > "$work/out" 2>&1 &
    ;;
  *)
    echo "mode $mode: expected plan or run"
    exit 2
    ;;
esac
mba_pid=$!
for _ in $(seq 100); do [ -s "$work/planner.pid" ] && break; sleep 0.1; done
[ -s "$work/planner.pid" ] || { echo "the planner never started: $(cat "$work/out")"; kill -KILL "$mba_pid"; exit 1; }
planner_pid=$(cat "$work/planner.pid")
kill -"$signal" "$mba_pid"
wait "$mba_pid"
rc=$?
status=0
[ "$rc" = 1 ] || { echo "exit status $rc, expected 1: $(cat "$work/out")"; status=1; }
grep -q "$said" "$work/out" || { echo "no '$said' in: $(cat "$work/out")"; status=1; }
if [ "$mode" = run ] && ! grep -q '"stopped": true' "$work/records/summary.json" 2> /dev/null; then
  echo "summary.json does not say stopped"
  status=1
fi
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
