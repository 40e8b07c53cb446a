# hostile: empty
# expect: application
# at line: -
