# A closed door: office S4's door (where p3 is) stays shut for the first
# five minutes. The robot tries, sees the door, plans again, fails; the
# delivery goes through once the door opens.
name: closed-door
seed: 5
duration: "20:00"
end_when_idle: true
robot: {start: p4}
requests:
  - {at: "0:10", id: msg1, deliver: {from: p3, to: p8}}
doors:
  - {segment: [22.25, 8.5, 23.25, 8.5], closed: [["0:00", "5:00"]]}
