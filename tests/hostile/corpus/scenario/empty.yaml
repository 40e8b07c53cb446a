# hostile: empty
# expect: mapping
# at line: -
