; hostile: only comment
; expect: define
; at line: -
; nothing here
