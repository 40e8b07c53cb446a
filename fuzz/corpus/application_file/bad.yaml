# An application with a mistake on line 10: a recipe's place that is not a
# waypoint parameter of its task.
application: broken
task_types:
  Wait:
    letter: Q
    params:
      until: {kind: time}
    recipe:
      - {at: until, stay: 5}
