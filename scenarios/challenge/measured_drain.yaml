# A Challenge day from the decision suite (seed 700210, the conference
# floor), kept for two things the planner once got wrong on it:
# - The robot passes the desk before it opens (5:05). Obey's Register stay
#   held it there while the plan said go; the move timed out and the
#   registration waited until after the talk. Plan now discourages a stay
#   that may not begin yet (the desk's hours, as a Guard's period), and the
#   robot registers once the desk opens, before the talk.
# - Plans counted the application's drain per metre (0.008, set on the safe
#   side for every robot) where this robot drains about 0.0067: after its
#   charge, the plan went back to the dock a second time (82 s) before the
#   last four messages, and the day ended 13 % after planner off. Plans now
#   take the drain the robot measures (the application's measured_drain).
name: challenge-measured-drain
application: ../../applications/challenge.yaml
waypoints: ../../maps/conference.waypoints.yaml
seed: 700210
duration: "60:00"
end_when_idle: true
robot: {start: room_b, max_speed: 0.5, battery: 0.69, battery_wh: 2, standing_w: 0.3, driving_w: 24, charging_w: 40}
planner: {enabled: true}
requests:
  - {at: "00:13", id: talk, type: Give-Talk, params: {room: room_a, start: "08:26", duration: 120}}
  - {at: "00:59", id: register, type: Register, params: {desk: desk, opens: "05:05", closes: "15:46"}}
  - {at: "01:01", id: guard1, guard: {area: room_b, start: "08:55", duration: 114}}
  - {at: "05:34", id: msg4, deliver: {from: room_c, to: desk}}
  - {at: "12:53", id: msg5, deliver: {from: storage, to: lounge}}
  - {at: "13:22", id: msg1, deliver: {from: desk, to: hall}}
  - {at: "14:37", id: msg2, deliver: {from: room_a, to: hall}}
  - {at: "14:48", id: msg3, deliver: {from: storage, to: room_b}}
