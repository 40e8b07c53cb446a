# The AAAI Robot Challenge day: a robot at a conference registers at the
# desk while it is open, gives a talk in a room at a set time, carries
# messages and guards areas, and keeps its battery up on the way. The
# second application (docs/APPLICATIONS.md walks through it); the paper's
# robot entered this challenge.
#
# Its planning model differs from the paper's in one resource: the battery
# is a fluent of the domain (domains/challenge/domain.pddl) that travel
# drains by the distance, the dock refills at a rate, and no move may leave
# less than the reserve. The planner therefore
# plans the charging, at the dock, as an action of the robot's own.
application: challenge
description: registers, gives a talk, carries messages and guards on a conference floor, charging as planned

# The battery constants are those of the conference robot of
# scenarios/challenge (a 2 Wh battery: 24 W to drive at full speed, 0.3 W
# standing, 40 W at the dock), each taken a little on the safe side. The
# drain per metre is only the figure to start with: plans take the one the
# robot measures once it has driven 5 m (measured_drain, below). Other
# robots may start from their own in the planner settings (drain_per_metre: 0.01).
constants:
  message_seconds: 5     # to get or to give a message, once there
  # Messages on board at once: no limit but this, as without the planner
  # (Rest lets the robot take every message it passes).
  message_capacity: 1000
  register_seconds: 20   # at the desk
  guard_early: 10        # seconds before a Guard's start the robot may take up its position
  talk_early: 30         # seconds before a talk the robot may be in the room
  reserve: 0.3           # state of charge no move may leave less than (Survive's low battery is 0.25)
  floor: 0.27            # what a plan at the robot's limits may leave: a little above Survive's low battery (0.25)
  drain_per_metre: 0.0073  # until measured: 24 W at 0.5 m/s from 2 Wh, and a little
  drain_margin: 1.1        # plans count the drain this much higher, except at the robot's limits
  # Survive asks for a recharge when the battery would barely take the robot
  # to the dock from where it is: the drain to the dock times 1 + its
  # dock_margin (0.5), plus its dock_reserve (0.05). No move of a plan leaves
  # the robot below that, with a little more for what it draws standing.
  dock_factor: 1.5
  dock_reserve: 0.08
  dock_floor: 0.055  # at the robot's limits: just above Survive's dock_reserve
  charge_per_second: 0.005
  top_up_below: 0.7  # the battery under which a plan charges in time it would wait (spare_time)

task_types:
  Register:
    letter: K
    description: register at the desk while it is open, from `opens` to `closes` (Obey)
    params:
      desk: {kind: waypoint, shown: true}
      opens: {kind: time}
      closes: {kind: time}
    recipe:
      - {at: desk, stay: "{register_seconds}", opens: opens, closes: closes}
    planning:
      object: registration
      priority: 5
      facts: ["(desk-at {id} {desk})"]
      window: {holds: "(desk-open {id})", opens: "{opens}", closes: "{closes}"}
      goal: ["(registered {id})"]

  Give-Talk:
    letter: T
    description: give a talk in `room` from `start` for `duration`; late is failed (Obey)
    params:
      room: {kind: waypoint, shown: true}
      start: {kind: time}
      duration: {kind: duration}
    period: {start: start, duration: duration}
    recipe:
      - {at: room, stay: period}
    planning:
      object: talk
      priority: 20
      facts: ["(talk-in {id} {room})"]
      fluents: {"(talk-duration {id})": "{duration}"}
      window: {holds: "(talk-open {id})", opens: "{start} - {talk_early}", closes: "{start} + {duration}"}
      goal: ["(talk-given {id})"]
      under_way:
        opens: "{now}"
        fluents: {"(talk-duration {id})": "max(0.1, {start} + {duration} - {now} - 0.05)"}
      # A Guard in the room during the talk is kept by the same stay.
      combine_overlapping: true

  Guard:
    letter: G
    description: guard an area from a time for a period (Obey)
    params:
      area: {kind: waypoint, shown: true}
      start: {kind: time}
      duration: {kind: duration}
    period: {start: start, duration: duration}
    recipe:
      - {at: area, stay: period}
    planning:
      object: guard
      priority: 10
      facts: ["(guard-at {id} {area})"]
      fluents: {"(guard-duration {id})": "{duration}"}
      window: {holds: "(guard-open {id})", opens: "{start} - {guard_early}", closes: "{start} + {duration}"}
      goal: ["(guarded {id})"]
      under_way:
        opens: "{now}"
        fluents: {"(guard-duration {id})": "max(0.1, {start} + {duration} - {now} - 0.05)"}
      combine_overlapping: true

  Deliver-Message:
    letter: D
    description: get a message at `from` and give it at `to` (Obey)
    params:
      from: {kind: waypoint, shown: true}
      to: {kind: waypoint, shown: true}
    recipe:
      - {stage: get, at: from, stay: "{message_seconds}"}
      - {stage: give, at: to, stay: "{message_seconds}"}
    planning:
      object: message
      priority: 1
      facts: ["(message-for {id} {to})"]
      stages:
        get: {facts: ["(message-at {id} {from})"]}
        # Each message on board adds one to what the robot carries.
        give: {facts: ["(carrying {robot} {id})"], robot_adds: {"(carried {robot})": "1"}}
      goal: ["(delivered {id})"]

planning:
  domain: ../domains/challenge/domain.pddl
  robot: {object: r, type: robot}
  # The dock is a place of the problem, named dock, with its distances.
  # (to-dock ?p): the metres from each place to the dock.
  places: {type: waypoint, distance: distance, dock: true, to_dock: to-dock}
  at: "(at {robot} {place})"
  facts: ["(idle {robot})", "(fresh {robot})", "(dock dock)"]
  fluents:
    "(speed {robot})": "{speed}"
    "(battery {robot})": "{battery}"
    "(reserve)": "{reserve}"
    "(drain-per-metre)": "{drain_per_metre} * {drain_margin}"
    "(dock-factor)": "{dock_factor}"
    "(dock-reserve)": "{dock_reserve}"
    "(charge-rate)": "{charge_per_second}"
    "(message-time)": "{message_seconds}"
    "(carried {robot})": "0"
    "(capacity {robot})": "{message_capacity}"
    "(register-time)": "{register_seconds}"
    "(travelled)": "0"
  # When no plan keeps the reserve, one that goes down to Survive's floor,
  # rather than no plan at all: the robot without the planner would.
  # At its limits the plan counts the battery exactly as Survive does.
  at_limits:
    "(reserve)": "{floor}"
    "(drain-per-metre)": "{drain_per_metre}"
    "(dock-reserve)": "{dock_floor}"
  metric: "minimize (+ (total-time) (* 0.001 (travelled)))"
  # Below top_up_below, a plan that waits somewhere (for a talk, a desk, a
  # Guard) charges in that time if it can without ending later: a Guard
  # asked for after the talk then finds the battery full, as it would
  # without the planner, whose Survive sends it to charge at the threshold.
  spare_time:
    - {goal: ["(charged {robot})"], worth: "{top_up_below} - {battery}"}
  # Once the robot has driven 5 m, drain_per_metre is what it measures, as
  # Survive does, not the figure above: a robot that drains less plans less
  # charging, one that drains more charges in time.
  measured_drain: drain_per_metre
  actions:
    goto: {move: "?to"}
    goto-dock: {move: "?to"}
    charge: {at: "?p"}
    register: {at: "?p", task: "?k"}
    give-talk: {at: "?p", task: "?t", hold: true}
    guard: {at: "?p", task: "?g", hold: true}
    get-message: {at: "?p", task: "?m", until: get}
    give-message: {at: "?p", task: "?m"}
