; image of genome branched: 1105 bytes, source hash 75702070
; 7 params, 12 slots (44 broadcast bits), 2 ports, 5 classes, 4 gradients, 0 relays, 0 messages, 13 functions, 310 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; branched:28
  0002  LINKED 255                                      ; branched:28
  0004  RETURN_VALUE                                    ; branched:28

f1: ; value function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; branched:32
  0003  JUMP_IF_TRUE +6 -> 0012                         ; branched:32
  0006  LOAD_DEFINED 2                                  ; branched:32
  0009  KEEP_IF_FALSE +11 -> 0023                       ; branched:32
  0012  NFIELD_CURRENT 0                                ; branched:32
  0015  DEFINED                                         ; branched:32
  0016  KEEP_IF_TRUE +4 -> 0023                         ; branched:32
  0019  NFIELD_CURRENT 2                                ; branched:32
  0022  DEFINED                                         ; branched:32
  0023  RETURN_VALUE                                    ; branched:32

f2: ; value function, stack 2, queries nested 0
  0000  PARAM 6                                         ; branched:38
  0003  KEEP_IF_FALSE +20 -> 0026                       ; branched:38
  0006  LOAD_DEFINED 0                                  ; branched:38
  0009  KEEP_IF_TRUE +3 -> 0015                         ; branched:38
  0012  LOAD_DEFINED 2                                  ; branched:38
  0015  NOT                                             ; branched:38
  0016  KEEP_IF_FALSE +7 -> 0026                        ; branched:38
  0019  NFIELD_CURRENT 6                                ; branched:38
  0022  LOAD 6                                          ; branched:38
  0025  HLT                                             ; branched:38
  0026  RETURN_VALUE                                    ; branched:38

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
  0022  JUMP_IF_FALSE +9 -> 0034                        ; branched:71
  0025  LOAD 9                                          ; branched:71
  0028  JUMP_IF_NE_SMALL +2 -> 0034 0                   ; branched:71
  0032  PORT_OPEN 1                                     ; branched:72
  0034  RETURN                                          ; branched:72

f8: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:79
  0003  PUSH_SMALL 2                                    ; branched:79
  0005  HMOD                                            ; branched:79
  0006  JUMP_IF_NE_SMALL +2 -> 0012 1                   ; branched:79
  0010  SOURCE_BECOME 1                                 ; branched:80
  0012  LOAD 2                                          ; branched:82
  0015  PARAM 1                                         ; branched:82
  0018  PUSH_SMALL 1                                    ; branched:82
  0020  SUB                                             ; branched:82
  0021  EQ                                              ; branched:82
  0022  JUMP_IF_FALSE +3 -> 0028                        ; branched:82
  0025  PORT_CLOSE 3                                    ; branched:83
  0027  RETURN                                          ; branched:83
  0028  LOAD 2                                          ; branched:84
  0031  PUSH_SMALL 0                                    ; branched:84
  0033  HGE                                             ; branched:84
  0034  JUMP_IF_FALSE +10 -> 0047                       ; branched:84
  0037  LOAD 11                                         ; branched:84
  0040  JUMP_IF_NE_SMALL +3 -> 0047 0                   ; branched:84
  0044  PORT_OPEN 3                                     ; branched:85
  0046  RETURN                                          ; branched:85
  0047  LOAD_DEFINED 2                                  ; branched:86
  0050  JUMP_IF_TRUE +2 -> 0055                         ; branched:86
  0053  PORT_CLOSE 3                                    ; branched:87
  0055  RETURN                                          ; branched:87

f9: ; body function, stack 1, queries nested 0
  0000  PARAM 6                                         ; branched:92
  0003  JUMP_IF_FALSE +17 -> 0023                       ; branched:92
  0006  LOAD 9                                          ; branched:92
  0009  JUMP_IF_EQ_SMALL +7 -> 0020 1                   ; branched:92
  0013  LOAD 11                                         ; branched:92
  0016  JUMP_IF_NE_SMALL +3 -> 0023 1                   ; branched:92
  0020  SOURCE_BECOME 3                                 ; branched:93
  0022  RETURN                                          ; branched:93
  0023  SOURCE_STOP 3                                   ; branched:95
  0025  RETURN                                          ; branched:95

f10: ; body function, stack 1, queries nested 0
  0000  LOAD 8                                          ; branched:100
  0003  JUMP_IF_NE_SMALL +3 -> 0010 2                   ; branched:100
  0007  PORT_CLOSE 2                                    ; branched:101
  0009  RETURN                                          ; branched:101
  0010  LOAD 10                                         ; branched:102
  0013  JUMP_IF_NE_SMALL +2 -> 0019 2                   ; branched:102
  0017  PORT_CLOSE 0                                    ; branched:103
  0019  RETURN                                          ; branched:103

f11: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 0                                ; branched:113
  0003  DEFINED                                         ; branched:113
  0004  KEEP_IF_TRUE +4 -> 0011                         ; branched:113
  0007  NFIELD_CURRENT 2                                ; branched:113
  0010  DEFINED                                         ; branched:113
  0011  RETURN_VALUE                                    ; branched:113

f12: ; body function, stack 1, queries nested 1
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; branched:109
  0011  JUMP_IF_NE_SMALL +3 -> 0018 0                   ; branched:109
  0015  MOVE 1                                          ; branched:110
  0017  RETURN                                          ; branched:110
  0018  LOAD_DEFINED 0                                  ; branched:111
  0021  JUMP_IF_TRUE +6 -> 0030                         ; branched:111
  0024  LOAD_DEFINED 2                                  ; branched:111
  0027  JUMP_IF_FALSE +3 -> 0033                        ; branched:111
  0030  MOVE 0                                          ; branched:112
  0032  RETURN                                          ; branched:112
  0033  LOAD_DEFINED 4                                  ; branched:113
  0036  NOT                                             ; branched:113
  0037  JUMP_IF_FALSE +24 -> 0064                       ; branched:113
  0040  PARAM 6                                         ; branched:113
  0043  JUMP_IF_TRUE +15 -> 0061                        ; branched:113
  0046  QUERY exists depth=0 classes=0xffffffff where=f11 value=-; branched:113
  0057  NOT                                             ; branched:113
  0058  JUMP_IF_FALSE +3 -> 0064                        ; branched:113
  0061  MOVE 1                                          ; branched:114
  0063  RETURN                                          ; branched:114
  0064  PARAM 6                                         ; branched:118
  0067  JUMP_IF_FALSE +3 -> 0073                        ; branched:118
  0070  MOVE 0                                          ; branched:119
  0072  RETURN                                          ; branched:119
  0073  MOVE 3                                          ; branched:121
  0075  RETURN                                          ; branched:121
