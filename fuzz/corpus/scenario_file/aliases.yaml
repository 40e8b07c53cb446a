name: aliases
behaviors:
  Goto: &g {max_speed: 0.4}
  Wander: {speed: 0.3}
motivations:
  a: &a [1, 1, 1]
  b: &b [*a, *a, *a]
  c: [*b, *b, *b, *b]
