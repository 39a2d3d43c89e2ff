; image of genome branched: 1060 bytes, source hash 9b36de17
; 7 params, 12 slots (44 broadcast bits), 2 ports, 5 classes, 4 gradients, 0 relays, 0 messages, 12 functions, 288 code bytes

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
  0022  JUMP_IF_FALSE +10 -> 0035                       ; branched:71
  0025  LOAD 9                                          ; branched:71
  0028  EQ_SMALL 0                                      ; branched:71
  0030  JUMP_IF_FALSE +2 -> 0035                        ; branched:71
  0033  PORT_OPEN 1                                     ; branched:72
  0035  RETURN                                          ; branched:72

f8: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:79
  0003  PUSH_SMALL 2                                    ; branched:79
  0005  HMOD                                            ; branched:79
  0006  EQ_SMALL 1                                      ; branched:79
  0008  JUMP_IF_FALSE +2 -> 0013                        ; branched:79
  0011  SOURCE_BECOME 1                                 ; branched:80
  0013  LOAD 2                                          ; branched:82
  0016  PARAM 1                                         ; branched:82
  0019  PUSH_SMALL 1                                    ; branched:82
  0021  SUB                                             ; branched:82
  0022  EQ                                              ; branched:82
  0023  JUMP_IF_FALSE +3 -> 0029                        ; branched:82
  0026  PORT_CLOSE 3                                    ; branched:83
  0028  RETURN                                          ; branched:83
  0029  LOAD 2                                          ; branched:84
  0032  PUSH_SMALL 0                                    ; branched:84
  0034  HGE                                             ; branched:84
  0035  JUMP_IF_FALSE +11 -> 0049                       ; branched:84
  0038  LOAD 11                                         ; branched:84
  0041  EQ_SMALL 0                                      ; branched:84
  0043  JUMP_IF_FALSE +3 -> 0049                        ; branched:84
  0046  PORT_OPEN 3                                     ; branched:85
  0048  RETURN                                          ; branched:85
  0049  LOAD_DEFINED 2                                  ; branched:86
  0052  JUMP_IF_TRUE +2 -> 0057                         ; branched:86
  0055  PORT_CLOSE 3                                    ; branched:87
  0057  RETURN                                          ; branched:87

f9: ; body function, stack 1, queries nested 0
  0000  PARAM 6                                         ; branched:92
  0003  JUMP_IF_FALSE +19 -> 0025                       ; branched:92
  0006  LOAD 9                                          ; branched:92
  0009  EQ_SMALL 1                                      ; branched:92
  0011  JUMP_IF_TRUE +8 -> 0022                         ; branched:92
  0014  LOAD 11                                         ; branched:92
  0017  EQ_SMALL 1                                      ; branched:92
  0019  JUMP_IF_FALSE +3 -> 0025                        ; branched:92
  0022  SOURCE_BECOME 3                                 ; branched:93
  0024  RETURN                                          ; branched:93
  0025  SOURCE_STOP 3                                   ; branched:95
  0027  RETURN                                          ; branched:95

f10: ; body function, stack 1, queries nested 0
  0000  LOAD 8                                          ; branched:100
  0003  EQ_SMALL 2                                      ; branched:100
  0005  JUMP_IF_FALSE +3 -> 0011                        ; branched:100
  0008  PORT_CLOSE 2                                    ; branched:101
  0010  RETURN                                          ; branched:101
  0011  LOAD 10                                         ; branched:102
  0014  EQ_SMALL 2                                      ; branched:102
  0016  JUMP_IF_FALSE +2 -> 0021                        ; branched:102
  0019  PORT_CLOSE 0                                    ; branched:103
  0021  RETURN                                          ; branched:103

f11: ; body function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; branched:109
  0003  JUMP_IF_TRUE +6 -> 0012                         ; branched:109
  0006  LOAD_DEFINED 2                                  ; branched:109
  0009  JUMP_IF_FALSE +3 -> 0015                        ; branched:109
  0012  MOVE 0                                          ; branched:110
  0014  RETURN                                          ; branched:110
  0015  QUERY count depth=0 classes=0xffffffff where=- value=-; branched:111
  0026  EQ_SMALL 0                                      ; branched:111
  0028  JUMP_IF_TRUE +13 -> 0044                        ; branched:111
  0031  PARAM 6                                         ; branched:111
  0034  JUMP_IF_FALSE +10 -> 0047                       ; branched:111
  0037  LOAD_DEFINED 4                                  ; branched:111
  0040  NOT                                             ; branched:111
  0041  JUMP_IF_FALSE +3 -> 0047                        ; branched:111
  0044  MOVE 1                                          ; branched:112
  0046  RETURN                                          ; branched:112
  0047  PARAM 6                                         ; branched:113
  0050  JUMP_IF_FALSE +3 -> 0056                        ; branched:113
  0053  MOVE 0                                          ; branched:114
  0055  RETURN                                          ; branched:114
  0056  MOVE 3                                          ; branched:116
  0058  RETURN                                          ; branched:116
