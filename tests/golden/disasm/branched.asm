; image of genome branched: 1082 bytes, source hash 9b36de17
; 7 params, 12 slots (44 broadcast bits), 2 ports, 5 classes, 4 gradients, 0 relays, 0 messages, 12 functions, 310 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; branched:28
  0002  LINKED 255                                      ; branched:28
  0004  RETURN_VALUE                                    ; branched:28

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; branched:32
  0003  DEFINED                                         ; branched:32
  0004  JUMP_IF_TRUE +7 -> 0014                         ; branched:32
  0007  LOAD 2                                          ; branched:32
  0010  DEFINED                                         ; branched:32
  0011  KEEP_IF_FALSE +15 -> 0029                       ; branched:32
  0014  CURRENT 0                                       ; branched:32
  0016  NFIELD 0                                        ; branched:32
  0019  DEFINED                                         ; branched:32
  0020  KEEP_IF_TRUE +6 -> 0029                         ; branched:32
  0023  CURRENT 0                                       ; branched:32
  0025  NFIELD 2                                        ; branched:32
  0028  DEFINED                                         ; branched:32
  0029  RETURN_VALUE                                    ; branched:32

f2: ; value function, stack 2, queries nested 0
  0000  PARAM 6                                         ; branched:38
  0003  KEEP_IF_FALSE +24 -> 0030                       ; branched:38
  0006  LOAD 0                                          ; branched:38
  0009  DEFINED                                         ; branched:38
  0010  KEEP_IF_TRUE +4 -> 0017                         ; branched:38
  0013  LOAD 2                                          ; branched:38
  0016  DEFINED                                         ; branched:38
  0017  NOT                                             ; branched:38
  0018  KEEP_IF_FALSE +9 -> 0030                        ; branched:38
  0021  CURRENT 0                                       ; branched:38
  0023  NFIELD 6                                        ; branched:38
  0026  LOAD 6                                          ; branched:38
  0029  HLT                                             ; branched:38
  0030  RETURN_VALUE                                    ; branched:38

f3: ; value function, stack 1, queries nested 0
  0000  PARAM 6                                         ; branched:42
  0003  RETURN_VALUE                                    ; branched:42

f4: ; value function, stack 1, queries nested 0
  0000  PUSH_SMALL 1                                    ; branched:46
  0002  RETURN_VALUE                                    ; branched:46

f5: ; body function, stack 0, queries nested 0
  0000  PORT_CLOSE 0                                    ; branched:58
  0002  PORT_OPEN 1                                     ; branched:58
  0004  SOURCE_BECOME 0                                 ; branched:58
  0006  PORT_CLOSE 2                                    ; branched:59
  0008  PORT_CLOSE 3                                    ; branched:59
  0010  SOURCE_BECOME 2                                 ; branched:60
  0012  RETURN                                          ; branched:60

f6: ; body function, stack 0, queries nested 0
  0000  PORT_OPEN 0                                     ; branched:63
  0002  PORT_CLOSE 1                                    ; branched:63
  0004  PORT_OPEN 2                                     ; branched:64
  0006  PORT_CLOSE 3                                    ; branched:64
  0008  RETURN                                          ; branched:64

f7: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:69
  0003  PARAM 0                                         ; branched:69
  0006  PUSH_SMALL 1                                    ; branched:69
  0008  SUB                                             ; branched:69
  0009  EQ                                              ; branched:69
  0010  JUMP_IF_FALSE +3 -> 0016                        ; branched:69
  0013  PORT_CLOSE 1                                    ; branched:70
  0015  RETURN                                          ; branched:70
  0016  LOAD 0                                          ; branched:71
  0019  PUSH_SMALL 0                                    ; branched:71
  0021  HGE                                             ; branched:71
  0022  JUMP_IF_FALSE +11 -> 0036                       ; branched:71
  0025  LOAD 9                                          ; branched:71
  0028  PUSH_SMALL 0                                    ; branched:71
  0030  EQ                                              ; branched:71
  0031  JUMP_IF_FALSE +2 -> 0036                        ; branched:71
  0034  PORT_OPEN 1                                     ; branched:72
  0036  RETURN                                          ; branched:72

f8: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:79
  0003  PUSH_SMALL 2                                    ; branched:79
  0005  HMOD                                            ; branched:79
  0006  PUSH_SMALL 1                                    ; branched:79
  0008  EQ                                              ; branched:79
  0009  JUMP_IF_FALSE +2 -> 0014                        ; branched:79
  0012  SOURCE_BECOME 1                                 ; branched:80
  0014  LOAD 2                                          ; branched:82
  0017  PARAM 1                                         ; branched:82
  0020  PUSH_SMALL 1                                    ; branched:82
  0022  SUB                                             ; branched:82
  0023  EQ                                              ; branched:82
  0024  JUMP_IF_FALSE +3 -> 0030                        ; branched:82
  0027  PORT_CLOSE 3                                    ; branched:83
  0029  RETURN                                          ; branched:83
  0030  LOAD 2                                          ; branched:84
  0033  PUSH_SMALL 0                                    ; branched:84
  0035  HGE                                             ; branched:84
  0036  JUMP_IF_FALSE +12 -> 0051                       ; branched:84
  0039  LOAD 11                                         ; branched:84
  0042  PUSH_SMALL 0                                    ; branched:84
  0044  EQ                                              ; branched:84
  0045  JUMP_IF_FALSE +3 -> 0051                        ; branched:84
  0048  PORT_OPEN 3                                     ; branched:85
  0050  RETURN                                          ; branched:85
  0051  LOAD 2                                          ; branched:86
  0054  DEFINED                                         ; branched:86
  0055  JUMP_IF_TRUE +2 -> 0060                         ; branched:86
  0058  PORT_CLOSE 3                                    ; branched:87
  0060  RETURN                                          ; branched:87

f9: ; body function, stack 2, queries nested 0
  0000  PARAM 6                                         ; branched:92
  0003  JUMP_IF_FALSE +21 -> 0027                       ; branched:92
  0006  LOAD 9                                          ; branched:92
  0009  PUSH_SMALL 1                                    ; branched:92
  0011  EQ                                              ; branched:92
  0012  JUMP_IF_TRUE +9 -> 0024                         ; branched:92
  0015  LOAD 11                                         ; branched:92
  0018  PUSH_SMALL 1                                    ; branched:92
  0020  EQ                                              ; branched:92
  0021  JUMP_IF_FALSE +3 -> 0027                        ; branched:92
  0024  SOURCE_BECOME 3                                 ; branched:93
  0026  RETURN                                          ; branched:93
  0027  SOURCE_STOP 3                                   ; branched:95
  0029  RETURN                                          ; branched:95

f10: ; body function, stack 2, queries nested 0
  0000  LOAD 8                                          ; branched:100
  0003  PUSH_SMALL 2                                    ; branched:100
  0005  EQ                                              ; branched:100
  0006  JUMP_IF_FALSE +3 -> 0012                        ; branched:100
  0009  PORT_CLOSE 2                                    ; branched:101
  0011  RETURN                                          ; branched:101
  0012  LOAD 10                                         ; branched:102
  0015  PUSH_SMALL 2                                    ; branched:102
  0017  EQ                                              ; branched:102
  0018  JUMP_IF_FALSE +2 -> 0023                        ; branched:102
  0021  PORT_CLOSE 0                                    ; branched:103
  0023  RETURN                                          ; branched:103

f11: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; branched:109
  0003  DEFINED                                         ; branched:109
  0004  JUMP_IF_TRUE +7 -> 0014                         ; branched:109
  0007  LOAD 2                                          ; branched:109
  0010  DEFINED                                         ; branched:109
  0011  JUMP_IF_FALSE +3 -> 0017                        ; branched:109
  0014  MOVE 0                                          ; branched:110
  0016  RETURN                                          ; branched:110
  0017  QUERY count depth=0 classes=0xffffffff where=- value=-; branched:111
  0028  PUSH_SMALL 0                                    ; branched:111
  0030  EQ                                              ; branched:111
  0031  JUMP_IF_TRUE +14 -> 0048                        ; branched:111
  0034  PARAM 6                                         ; branched:111
  0037  JUMP_IF_FALSE +11 -> 0051                       ; branched:111
  0040  LOAD 4                                          ; branched:111
  0043  DEFINED                                         ; branched:111
  0044  NOT                                             ; branched:111
  0045  JUMP_IF_FALSE +3 -> 0051                        ; branched:111
  0048  MOVE 1                                          ; branched:112
  0050  RETURN                                          ; branched:112
  0051  PARAM 6                                         ; branched:113
  0054  JUMP_IF_FALSE +3 -> 0060                        ; branched:113
  0057  MOVE 0                                          ; branched:114
  0059  RETURN                                          ; branched:114
  0060  MOVE 3                                          ; branched:116
  0062  RETURN                                          ; branched:116
