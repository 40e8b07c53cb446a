# The AAAI Robot Challenge day: a robot at a conference registers at the
# desk while it is open, gives a talk in a room at a set time, carries
# messages and guards areas, and keeps its battery up on the way. The
# second application (docs/APPLICATIONS.md walks through it); the paper's
# robot entered this challenge.
#
# Its planning model differs from the paper's in one resource: the battery
# is a fluent of the domain (domains/challenge/domain.pddl) that travel
# drains by the distance and staying by the time, the dock refills at a
# rate, and no action may start below the reserve. The planner therefore
# plans the charging, at the dock, as an action of the robot's own.
application: challenge
description: registers, gives a talk, carries messages and guards on a conference floor, charging as planned

# The battery constants are those of the conference robot of
# scenarios/challenge (a 2 Wh battery: 24 W to drive at full speed, 0.3 W
# standing, 40 W at the dock), each taken a little on the safe side. Other
# robots set their own in the planner settings (drain_per_metre: 0.01).
constants:
  message_seconds: 5     # to get or to give a message, once there
  register_seconds: 20   # at the desk
  guard_early: 10        # seconds before a Guard's start the robot may take up its position
  talk_early: 30         # seconds before a talk the robot may be in the room
  reserve: 0.3           # state of charge no action may leave less than (Survive's low battery is 0.25)
  drain_per_metre: 0.008
  drain_per_second: 0.0001
  charge_per_second: 0.005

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
        give: {facts: ["(carrying {robot} {id})"], robot_not: ["(free {robot})"], one_at_a_time: true}
      goal: ["(delivered {id})"]

planning:
  domain: ../domains/challenge/domain.pddl
  robot: {object: r, type: robot}
  # The dock is a place of the problem, named dock, with its distances.
  places: {type: waypoint, distance: distance, dock: true}
  at: "(at {robot} {place})"
  facts: ["(idle {robot})", "(free {robot})", "(dock dock)"]
  fluents:
    "(speed {robot})": "{speed}"
    "(battery {robot})": "{battery}"
    "(reserve)": "{reserve}"
    "(drain-per-metre)": "{drain_per_metre}"
    "(drain-per-second)": "{drain_per_second}"
    "(charge-rate)": "{charge_per_second}"
    "(message-time)": "{message_seconds}"
    "(register-time)": "{register_seconds}"
    "(travelled)": "0"
  metric: "minimize (+ (total-time) (* 0.001 (travelled)))"
  actions:
    goto: {move: "?to"}
    charge: {at: "?p"}
    register: {at: "?p", task: "?k"}
    give-talk: {at: "?p", task: "?t", hold: true}
    guard: {at: "?p", task: "?g", hold: true}
    get-message: {at: "?p", task: "?m", until: get}
    give-message: {at: "?p", task: "?m"}
