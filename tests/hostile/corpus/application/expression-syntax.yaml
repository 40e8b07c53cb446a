# hostile: expression syntax
# expect: expression
# at line: 36
# The paper's application (Beaudry et al., AAAI 2005): a robot asked to guard
# areas at set times and to carry messages between places. Every scenario
# that names no application runs this one. docs/APPLICATIONS.md explains
# each part.
application: paper
description: guards areas at set times and carries messages between places

constants:
  message_seconds: 5  # to get or to give a message, once there
  # Messages on board at once: no limit but this, as without the planner
  # (Rest lets the robot take every message it passes).
  message_capacity: 1000
  guard_early: 10     # seconds before a Guard's start the robot may take up its position

task_types:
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
      # On time means there from the start: it may begin a little early,
      # never late.
      window: {holds: "(guard-open {id})", opens: "{start} - {guard_early}", closes: "{start} + * {duration}"}
      goal: ["(guarded {id})"]
      # The robot holding the Guard: it lasts what remains of its period.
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
  domain: ../../../../domains/mba/domain.pddl
  robot: {object: r, type: robot}
  places: {type: waypoint, distance: distance}
  at: "(at {robot} {place})"
  facts: ["(idle {robot})"]
  fluents:
    "(speed {robot})": "{speed}"
    "(message-time)": "{message_seconds}"
    "(carried {robot})": "0"
    "(capacity {robot})": "{message_capacity}"
    "(travelled)": "0"
  metric: "minimize (+ (total-time) (* 0.001 (travelled)))"
  actions:
    goto: {move: "?to"}
    get-message: {at: "?p", task: "?m", until: get}
    give-message: {at: "?p", task: "?m"}
    guard: {at: "?p", task: "?g", hold: true}
