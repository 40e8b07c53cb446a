# hostile: top level scalar
# expect: mapping
# at line: 4
hostile
