# hostile: top level list
# expect: mapping
# at line: 4
- name: hostile
