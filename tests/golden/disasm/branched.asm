; image of genome branched: 934 bytes, source hash 09992641
; 7 params, 10 slots (35 broadcast bits), 2 ports, 4 classes, 3 gradients, 0 relays, 0 messages, 10 functions, 264 code bytes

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

f2: ; value function, stack 1, queries nested 0
  0000  PARAM 6                                         ; branched:36
  0003  RETURN_VALUE                                    ; branched:36

f3: ; value function, stack 1, queries nested 0
  0000  PUSH_SMALL 1                                    ; branched:40
  0002  RETURN_VALUE                                    ; branched:40

f4: ; body function, stack 0, queries nested 0
  0000  PORT_CLOSE 0                                    ; branched:50
  0002  PORT_OPEN 1                                     ; branched:50
  0004  SOURCE_BECOME 0                                 ; branched:50
  0006  PORT_CLOSE 2                                    ; branched:51
  0008  PORT_CLOSE 3                                    ; branched:51
  0010  SOURCE_BECOME 2                                 ; branched:52
  0012  RETURN                                          ; branched:52

f5: ; body function, stack 0, queries nested 0
  0000  PORT_OPEN 0                                     ; branched:55
  0002  PORT_CLOSE 1                                    ; branched:55
  0004  PORT_OPEN 2                                     ; branched:56
  0006  PORT_CLOSE 3                                    ; branched:56
  0008  RETURN                                          ; branched:56

f6: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:61
  0003  PARAM 0                                         ; branched:61
  0006  PUSH_SMALL 1                                    ; branched:61
  0008  SUB                                             ; branched:61
  0009  EQ                                              ; branched:61
  0010  JUMP_IF_FALSE +5 -> 0018                        ; branched:61
  0013  PORT_CLOSE 1                                    ; branched:62
  0015  JUMP +20 -> 0038                                ; branched:62
  0018  LOAD 0                                          ; branched:63
  0021  PUSH_SMALL 0                                    ; branched:63
  0023  HGE                                             ; branched:63
  0024  KEEP_IF_FALSE +6 -> 0033                        ; branched:63
  0027  LOAD 7                                          ; branched:63
  0030  PUSH_SMALL 0                                    ; branched:63
  0032  EQ                                              ; branched:63
  0033  JUMP_IF_FALSE +2 -> 0038                        ; branched:63
  0036  PORT_OPEN 1                                     ; branched:64
  0038  RETURN                                          ; branched:64

f7: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; branched:71
  0003  PUSH_SMALL 2                                    ; branched:71
  0005  HMOD                                            ; branched:71
  0006  PUSH_SMALL 1                                    ; branched:71
  0008  EQ                                              ; branched:71
  0009  JUMP_IF_FALSE +2 -> 0014                        ; branched:71
  0012  SOURCE_BECOME 1                                 ; branched:72
  0014  LOAD 2                                          ; branched:74
  0017  PARAM 1                                         ; branched:74
  0020  PUSH_SMALL 1                                    ; branched:74
  0022  SUB                                             ; branched:74
  0023  EQ                                              ; branched:74
  0024  JUMP_IF_FALSE +5 -> 0032                        ; branched:74
  0027  PORT_CLOSE 3                                    ; branched:75
  0029  JUMP +33 -> 0065                                ; branched:75
  0032  LOAD 2                                          ; branched:76
  0035  PUSH_SMALL 0                                    ; branched:76
  0037  HGE                                             ; branched:76
  0038  KEEP_IF_FALSE +6 -> 0047                        ; branched:76
  0041  LOAD 9                                          ; branched:76
  0044  PUSH_SMALL 0                                    ; branched:76
  0046  EQ                                              ; branched:76
  0047  JUMP_IF_FALSE +5 -> 0055                        ; branched:76
  0050  PORT_OPEN 3                                     ; branched:77
  0052  JUMP +10 -> 0065                                ; branched:77
  0055  LOAD 2                                          ; branched:78
  0058  DEFINED                                         ; branched:78
  0059  NOT                                             ; branched:78
  0060  JUMP_IF_FALSE +2 -> 0065                        ; branched:78
  0063  PORT_CLOSE 3                                    ; branched:79
  0065  RETURN                                          ; branched:79

f8: ; body function, stack 2, queries nested 0
  0000  LOAD 6                                          ; branched:85
  0003  PUSH_SMALL 2                                    ; branched:85
  0005  EQ                                              ; branched:85
  0006  JUMP_IF_FALSE +5 -> 0014                        ; branched:85
  0009  PORT_CLOSE 2                                    ; branched:86
  0011  JUMP +11 -> 0025                                ; branched:86
  0014  LOAD 8                                          ; branched:87
  0017  PUSH_SMALL 2                                    ; branched:87
  0019  EQ                                              ; branched:87
  0020  JUMP_IF_FALSE +2 -> 0025                        ; branched:87
  0023  PORT_CLOSE 0                                    ; branched:88
  0025  RETURN                                          ; branched:88

f9: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; branched:94
  0003  DEFINED                                         ; branched:94
  0004  KEEP_IF_TRUE +4 -> 0011                         ; branched:94
  0007  LOAD 2                                          ; branched:94
  0010  DEFINED                                         ; branched:94
  0011  JUMP_IF_FALSE +5 -> 0019                        ; branched:94
  0014  MOVE 0                                          ; branched:95
  0016  JUMP +49 -> 0068                                ; branched:95
  0019  QUERY count depth=0 classes=0xffffffff where=- value=-; branched:96
  0030  PUSH_SMALL 0                                    ; branched:96
  0032  EQ                                              ; branched:96
  0033  KEEP_IF_TRUE +11 -> 0047                        ; branched:96
  0036  PARAM 6                                         ; branched:96
  0039  KEEP_IF_FALSE +5 -> 0047                        ; branched:96
  0042  LOAD 4                                          ; branched:96
  0045  DEFINED                                         ; branched:96
  0046  NOT                                             ; branched:96
  0047  JUMP_IF_FALSE +5 -> 0055                        ; branched:96
  0050  MOVE 1                                          ; branched:97
  0052  JUMP +13 -> 0068                                ; branched:97
  0055  PARAM 6                                         ; branched:98
  0058  JUMP_IF_FALSE +5 -> 0066                        ; branched:98
  0061  MOVE 0                                          ; branched:99
  0063  JUMP +2 -> 0068                                 ; branched:99
  0066  MOVE 3                                          ; branched:101
  0068  RETURN                                          ; branched:101
