; image of genome t_shape: 1151 bytes, source hash 0b9af3d7
; 7 params, 14 slots (48 broadcast bits), 3 ports, 4 classes, 4 gradients, 0 relays, 0 messages, 12 functions, 329 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; t_shape:42
  0002  LINKED 255                                      ; t_shape:42
  0004  RETURN_VALUE                                    ; t_shape:42

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; t_shape:46
  0003  DEFINED                                         ; t_shape:46
  0004  JUMP_IF_TRUE +14 -> 0021                        ; t_shape:46
  0007  LOAD 2                                          ; t_shape:46
  0010  DEFINED                                         ; t_shape:46
  0011  JUMP_IF_TRUE +7 -> 0021                         ; t_shape:46
  0014  LOAD 4                                          ; t_shape:46
  0017  DEFINED                                         ; t_shape:46
  0018  KEEP_IF_FALSE +24 -> 0045                       ; t_shape:46
  0021  CURRENT 0                                       ; t_shape:46
  0023  NFIELD 0                                        ; t_shape:46
  0026  DEFINED                                         ; t_shape:46
  0027  KEEP_IF_TRUE +15 -> 0045                        ; t_shape:46
  0030  CURRENT 0                                       ; t_shape:46
  0032  NFIELD 2                                        ; t_shape:46
  0035  DEFINED                                         ; t_shape:46
  0036  KEEP_IF_TRUE +6 -> 0045                         ; t_shape:46
  0039  CURRENT 0                                       ; t_shape:46
  0041  NFIELD 4                                        ; t_shape:46
  0044  DEFINED                                         ; t_shape:46
  0045  RETURN_VALUE                                    ; t_shape:46

f2: ; value function, stack 1, queries nested 0
  0000  PARAM 6                                         ; t_shape:50
  0003  RETURN_VALUE                                    ; t_shape:50

f3: ; value function, stack 1, queries nested 0
  0000  PUSH_SMALL 1                                    ; t_shape:54
  0002  RETURN_VALUE                                    ; t_shape:54

f4: ; body function, stack 0, queries nested 0
  0000  PORT_CLOSE 0                                    ; t_shape:64
  0002  PORT_OPEN 1                                     ; t_shape:64
  0004  SOURCE_BECOME 0                                 ; t_shape:64
  0006  PORT_CLOSE 2                                    ; t_shape:65
  0008  PORT_CLOSE 3                                    ; t_shape:65
  0010  PORT_CLOSE 4                                    ; t_shape:66
  0012  PORT_CLOSE 5                                    ; t_shape:66
  0014  SOURCE_BECOME 3                                 ; t_shape:67
  0016  RETURN                                          ; t_shape:67

f5: ; body function, stack 0, queries nested 0
  0000  PORT_OPEN 0                                     ; t_shape:70
  0002  PORT_CLOSE 1                                    ; t_shape:70
  0004  PORT_OPEN 2                                     ; t_shape:71
  0006  PORT_CLOSE 3                                    ; t_shape:71
  0008  PORT_OPEN 4                                     ; t_shape:72
  0010  PORT_CLOSE 5                                    ; t_shape:72
  0012  RETURN                                          ; t_shape:72

f6: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; t_shape:77
  0003  PARAM 0                                         ; t_shape:77
  0006  PUSH_SMALL 1                                    ; t_shape:77
  0008  SUB                                             ; t_shape:77
  0009  EQ                                              ; t_shape:77
  0010  JUMP_IF_FALSE +3 -> 0016                        ; t_shape:77
  0013  PORT_CLOSE 1                                    ; t_shape:78
  0015  RETURN                                          ; t_shape:78
  0016  LOAD 0                                          ; t_shape:79
  0019  PUSH_SMALL 0                                    ; t_shape:79
  0021  HGE                                             ; t_shape:79
  0022  JUMP_IF_FALSE +11 -> 0036                       ; t_shape:79
  0025  LOAD 9                                          ; t_shape:79
  0028  PUSH_SMALL 0                                    ; t_shape:79
  0030  EQ                                              ; t_shape:79
  0031  JUMP_IF_FALSE +2 -> 0036                        ; t_shape:79
  0034  PORT_OPEN 1                                     ; t_shape:80
  0036  RETURN                                          ; t_shape:80

f7: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; t_shape:88
  0003  PARAM 0                                         ; t_shape:88
  0006  PUSH_SMALL 1                                    ; t_shape:88
  0008  SUB                                             ; t_shape:88
  0009  EQ                                              ; t_shape:88
  0010  JUMP_IF_FALSE +4 -> 0017                        ; t_shape:88
  0013  SOURCE_BECOME 1                                 ; t_shape:89
  0015  SOURCE_BECOME 2                                 ; t_shape:90
  0017  RETURN                                          ; t_shape:90

f8: ; body function, stack 3, queries nested 0
  0000  LOAD 2                                          ; t_shape:95
  0003  PARAM 1                                         ; t_shape:95
  0006  PUSH_SMALL 1                                    ; t_shape:95
  0008  SUB                                             ; t_shape:95
  0009  EQ                                              ; t_shape:95
  0010  JUMP_IF_FALSE +3 -> 0016                        ; t_shape:95
  0013  PORT_CLOSE 3                                    ; t_shape:96
  0015  RETURN                                          ; t_shape:96
  0016  LOAD 2                                          ; t_shape:97
  0019  PUSH_SMALL 0                                    ; t_shape:97
  0021  HGE                                             ; t_shape:97
  0022  JUMP_IF_FALSE +11 -> 0036                       ; t_shape:97
  0025  LOAD 11                                         ; t_shape:97
  0028  PUSH_SMALL 0                                    ; t_shape:97
  0030  EQ                                              ; t_shape:97
  0031  JUMP_IF_FALSE +2 -> 0036                        ; t_shape:97
  0034  PORT_OPEN 3                                     ; t_shape:98
  0036  RETURN                                          ; t_shape:98

f9: ; body function, stack 3, queries nested 0
  0000  LOAD 4                                          ; t_shape:103
  0003  PARAM 1                                         ; t_shape:103
  0006  PUSH_SMALL 1                                    ; t_shape:103
  0008  SUB                                             ; t_shape:103
  0009  EQ                                              ; t_shape:103
  0010  JUMP_IF_FALSE +3 -> 0016                        ; t_shape:103
  0013  PORT_CLOSE 5                                    ; t_shape:104
  0015  RETURN                                          ; t_shape:104
  0016  LOAD 4                                          ; t_shape:105
  0019  PUSH_SMALL 0                                    ; t_shape:105
  0021  HGE                                             ; t_shape:105
  0022  JUMP_IF_FALSE +11 -> 0036                       ; t_shape:105
  0025  LOAD 13                                         ; t_shape:105
  0028  PUSH_SMALL 0                                    ; t_shape:105
  0030  EQ                                              ; t_shape:105
  0031  JUMP_IF_FALSE +2 -> 0036                        ; t_shape:105
  0034  PORT_OPEN 5                                     ; t_shape:106
  0036  RETURN                                          ; t_shape:106

f10: ; body function, stack 2, queries nested 0
  0000  LOAD 8                                          ; t_shape:113
  0003  PUSH_SMALL 2                                    ; t_shape:113
  0005  EQ                                              ; t_shape:113
  0006  JUMP_IF_FALSE +5 -> 0014                        ; t_shape:113
  0009  PORT_CLOSE 2                                    ; t_shape:114
  0011  PORT_CLOSE 4                                    ; t_shape:115
  0013  RETURN                                          ; t_shape:115
  0014  LOAD 10                                         ; t_shape:116
  0017  PUSH_SMALL 2                                    ; t_shape:116
  0019  EQ                                              ; t_shape:116
  0020  JUMP_IF_FALSE +5 -> 0028                        ; t_shape:116
  0023  PORT_CLOSE 0                                    ; t_shape:117
  0025  PORT_CLOSE 4                                    ; t_shape:118
  0027  RETURN                                          ; t_shape:118
  0028  LOAD 12                                         ; t_shape:119
  0031  PUSH_SMALL 2                                    ; t_shape:119
  0033  EQ                                              ; t_shape:119
  0034  JUMP_IF_FALSE +4 -> 0041                        ; t_shape:119
  0037  PORT_CLOSE 0                                    ; t_shape:120
  0039  PORT_CLOSE 2                                    ; t_shape:121
  0041  RETURN                                          ; t_shape:121

f11: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; t_shape:127
  0003  DEFINED                                         ; t_shape:127
  0004  JUMP_IF_TRUE +14 -> 0021                        ; t_shape:127
  0007  LOAD 2                                          ; t_shape:127
  0010  DEFINED                                         ; t_shape:127
  0011  JUMP_IF_TRUE +7 -> 0021                         ; t_shape:127
  0014  LOAD 4                                          ; t_shape:127
  0017  DEFINED                                         ; t_shape:127
  0018  JUMP_IF_FALSE +3 -> 0024                        ; t_shape:127
  0021  MOVE 0                                          ; t_shape:128
  0023  RETURN                                          ; t_shape:128
  0024  QUERY count depth=0 classes=0xffffffff where=- value=-; t_shape:129
  0035  PUSH_SMALL 0                                    ; t_shape:129
  0037  EQ                                              ; t_shape:129
  0038  JUMP_IF_TRUE +14 -> 0055                        ; t_shape:129
  0041  PARAM 6                                         ; t_shape:129
  0044  JUMP_IF_FALSE +11 -> 0058                       ; t_shape:129
  0047  LOAD 6                                          ; t_shape:129
  0050  DEFINED                                         ; t_shape:129
  0051  NOT                                             ; t_shape:129
  0052  JUMP_IF_FALSE +3 -> 0058                        ; t_shape:129
  0055  MOVE 1                                          ; t_shape:130
  0057  RETURN                                          ; t_shape:130
  0058  PARAM 6                                         ; t_shape:131
  0061  JUMP_IF_FALSE +3 -> 0067                        ; t_shape:131
  0064  MOVE 0                                          ; t_shape:132
  0066  RETURN                                          ; t_shape:132
  0067  MOVE 3                                          ; t_shape:134
  0069  RETURN                                          ; t_shape:134
