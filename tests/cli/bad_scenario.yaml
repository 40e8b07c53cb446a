name: bad
waypoints: ../../maps/office.waypoints.yaml
requests:
  - {at: "1:00", id: m, deliver: {from: p3, to: p8}}
  - {at: "2:00", guard: {area: p42, start: "8:00", duration: 200}}
