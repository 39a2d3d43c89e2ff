; image of genome branched: 1099 bytes, source hash 9b36de17
; 7 params, 12 slots (44 broadcast bits), 2 ports, 5 classes, 4 gradients, 0 relays, 0 messages, 12 functions, 327 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; branched:28
  0002  LINKED 255                                      ; branched:28
  0004  RETURN_VALUE                                    ; branched:28

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; branched:32
  0003  DEFINED                                         ; branched:32
  0004  KEEP_IF_TRUE +4 -> 0011                         ; branched:32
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
  0003  KEEP_IF_FALSE +12 -> 0018                       ; branched:38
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
  0010  JUMP_IF_FALSE +5 -> 0018                        ; branched:69
  0013  PORT_CLOSE 1                                    ; branched:70
  0015  JUMP +20 -> 0038                                ; branched:70
  0018  LOAD 0                                          ; branched:71
  0021  PUSH_SMALL 0                                    ; branched:71
  0023  HGE                                             ; branched:71
  0024  KEEP_IF_FALSE +6 -> 0033                        ; branched:71
  0027  LOAD 9                                          ; branched:71
  0030  PUSH_SMALL 0                                    ; branched:71
  0032  EQ                                              ; branched:71
  0033  JUMP_IF_FALSE +2 -> 0038                        ; branched:71
  0036  PORT_OPEN 1                                     ; branched:72
  0038  RETURN                                          ; branched:72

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
  0024  JUMP_IF_FALSE +5 -> 0032                        ; branched:82
  0027  PORT_CLOSE 3                                    ; branched:83
  0029  JUMP +33 -> 0065                                ; branched:83
  0032  LOAD 2                                          ; branched:84
  0035  PUSH_SMALL 0                                    ; branched:84
  0037  HGE                                             ; branched:84
  0038  KEEP_IF_FALSE +6 -> 0047                        ; branched:84
  0041  LOAD 11                                         ; branched:84
  0044  PUSH_SMALL 0                                    ; branched:84
  0046  EQ                                              ; branched:84
  0047  JUMP_IF_FALSE +5 -> 0055                        ; branched:84
  0050  PORT_OPEN 3                                     ; branched:85
  0052  JUMP +10 -> 0065                                ; branched:85
  0055  LOAD 2                                          ; branched:86
  0058  DEFINED                                         ; branched:86
  0059  NOT                                             ; branched:86
  0060  JUMP_IF_FALSE +2 -> 0065                        ; branched:86
  0063  PORT_CLOSE 3                                    ; branched:87
  0065  RETURN                                          ; branched:87

f9: ; body function, stack 2, queries nested 0
  0000  PARAM 6                                         ; branched:92
  0003  KEEP_IF_FALSE +15 -> 0021                       ; branched:92
  0006  LOAD 9                                          ; branched:92
  0009  PUSH_SMALL 1                                    ; branched:92
  0011  EQ                                              ; branched:92
  0012  KEEP_IF_TRUE +6 -> 0021                         ; branched:92
  0015  LOAD 11                                         ; branched:92
  0018  PUSH_SMALL 1                                    ; branched:92
  0020  EQ                                              ; branched:92
  0021  JUMP_IF_FALSE +5 -> 0029                        ; branched:92
  0024  SOURCE_BECOME 3                                 ; branched:93
  0026  JUMP +2 -> 0031                                 ; branched:93
  0029  SOURCE_STOP 3                                   ; branched:95
  0031  RETURN                                          ; branched:95

f10: ; body function, stack 2, queries nested 0
  0000  LOAD 8                                          ; branched:100
  0003  PUSH_SMALL 2                                    ; branched:100
  0005  EQ                                              ; branched:100
  0006  JUMP_IF_FALSE +5 -> 0014                        ; branched:100
  0009  PORT_CLOSE 2                                    ; branched:101
  0011  JUMP +11 -> 0025                                ; branched:101
  0014  LOAD 10                                         ; branched:102
  0017  PUSH_SMALL 2                                    ; branched:102
  0019  EQ                                              ; branched:102
  0020  JUMP_IF_FALSE +2 -> 0025                        ; branched:102
  0023  PORT_CLOSE 0                                    ; branched:103
  0025  RETURN                                          ; branched:103

f11: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; branched:109
  0003  DEFINED                                         ; branched:109
  0004  KEEP_IF_TRUE +4 -> 0011                         ; branched:109
  0007  LOAD 2                                          ; branched:109
  0010  DEFINED                                         ; branched:109
  0011  JUMP_IF_FALSE +5 -> 0019                        ; branched:109
  0014  MOVE 0                                          ; branched:110
  0016  JUMP +49 -> 0068                                ; branched:110
  0019  QUERY count depth=0 classes=0xffffffff where=- value=-; branched:111
  0030  PUSH_SMALL 0                                    ; branched:111
  0032  EQ                                              ; branched:111
  0033  KEEP_IF_TRUE +11 -> 0047                        ; branched:111
  0036  PARAM 6                                         ; branched:111
  0039  KEEP_IF_FALSE +5 -> 0047                        ; branched:111
  0042  LOAD 4                                          ; branched:111
  0045  DEFINED                                         ; branched:111
  0046  NOT                                             ; branched:111
  0047  JUMP_IF_FALSE +5 -> 0055                        ; branched:111
  0050  MOVE 1                                          ; branched:112
  0052  JUMP +13 -> 0068                                ; branched:112
  0055  PARAM 6                                         ; branched:113
  0058  JUMP_IF_FALSE +5 -> 0066                        ; branched:113
  0061  MOVE 0                                          ; branched:114
  0063  JUMP +2 -> 0068                                 ; branched:114
  0066  MOVE 3                                          ; branched:116
  0068  RETURN                                          ; branched:116
