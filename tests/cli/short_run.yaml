name: short-run
waypoints: ../../maps/office.waypoints.yaml
duration: "0:02"
end_when_idle: false
robot: {start: p4}
