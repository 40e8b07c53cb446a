; hostile: empty
; expect: define
; at line: -
