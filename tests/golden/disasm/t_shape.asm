; image of genome t_shape: 1167 bytes, source hash 0b9af3d7
; 7 params, 14 slots (48 broadcast bits), 3 ports, 4 classes, 4 gradients, 0 relays, 0 messages, 12 functions, 345 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; t_shape:42
  0002  LINKED 255                                      ; t_shape:42
  0004  RETURN_VALUE                                    ; t_shape:42

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; t_shape:46
  0003  DEFINED                                         ; t_shape:46
  0004  KEEP_IF_TRUE +4 -> 0011                         ; t_shape:46
  0007  LOAD 2                                          ; t_shape:46
  0010  DEFINED                                         ; t_shape:46
  0011  KEEP_IF_TRUE +4 -> 0018                         ; t_shape:46
  0014  LOAD 4                                          ; t_shape:46
  0017  DEFINED                                         ; t_shape:46
  0018  KEEP_IF_FALSE +24 -> 0045                       ; t_shape:46
  0021  CURRENT 0                                       ; t_shape:46
  0023  NFIELD 0                                        ; t_shape:46
  0026  DEFINED                                         ; t_shape:46
  0027  KEEP_IF_TRUE +6 -> 0036                         ; t_shape:46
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
  0010  JUMP_IF_FALSE +5 -> 0018                        ; t_shape:77
  0013  PORT_CLOSE 1                                    ; t_shape:78
  0015  JUMP +20 -> 0038                                ; t_shape:78
  0018  LOAD 0                                          ; t_shape:79
  0021  PUSH_SMALL 0                                    ; t_shape:79
  0023  HGE                                             ; t_shape:79
  0024  KEEP_IF_FALSE +6 -> 0033                        ; t_shape:79
  0027  LOAD 9                                          ; t_shape:79
  0030  PUSH_SMALL 0                                    ; t_shape:79
  0032  EQ                                              ; t_shape:79
  0033  JUMP_IF_FALSE +2 -> 0038                        ; t_shape:79
  0036  PORT_OPEN 1                                     ; t_shape:80
  0038  RETURN                                          ; t_shape:80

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
  0010  JUMP_IF_FALSE +5 -> 0018                        ; t_shape:95
  0013  PORT_CLOSE 3                                    ; t_shape:96
  0015  JUMP +20 -> 0038                                ; t_shape:96
  0018  LOAD 2                                          ; t_shape:97
  0021  PUSH_SMALL 0                                    ; t_shape:97
  0023  HGE                                             ; t_shape:97
  0024  KEEP_IF_FALSE +6 -> 0033                        ; t_shape:97
  0027  LOAD 11                                         ; t_shape:97
  0030  PUSH_SMALL 0                                    ; t_shape:97
  0032  EQ                                              ; t_shape:97
  0033  JUMP_IF_FALSE +2 -> 0038                        ; t_shape:97
  0036  PORT_OPEN 3                                     ; t_shape:98
  0038  RETURN                                          ; t_shape:98

f9: ; body function, stack 3, queries nested 0
  0000  LOAD 4                                          ; t_shape:103
  0003  PARAM 1                                         ; t_shape:103
  0006  PUSH_SMALL 1                                    ; t_shape:103
  0008  SUB                                             ; t_shape:103
  0009  EQ                                              ; t_shape:103
  0010  JUMP_IF_FALSE +5 -> 0018                        ; t_shape:103
  0013  PORT_CLOSE 5                                    ; t_shape:104
  0015  JUMP +20 -> 0038                                ; t_shape:104
  0018  LOAD 4                                          ; t_shape:105
  0021  PUSH_SMALL 0                                    ; t_shape:105
  0023  HGE                                             ; t_shape:105
  0024  KEEP_IF_FALSE +6 -> 0033                        ; t_shape:105
  0027  LOAD 13                                         ; t_shape:105
  0030  PUSH_SMALL 0                                    ; t_shape:105
  0032  EQ                                              ; t_shape:105
  0033  JUMP_IF_FALSE +2 -> 0038                        ; t_shape:105
  0036  PORT_OPEN 5                                     ; t_shape:106
  0038  RETURN                                          ; t_shape:106

f10: ; body function, stack 2, queries nested 0
  0000  LOAD 8                                          ; t_shape:113
  0003  PUSH_SMALL 2                                    ; t_shape:113
  0005  EQ                                              ; t_shape:113
  0006  JUMP_IF_FALSE +7 -> 0016                        ; t_shape:113
  0009  PORT_CLOSE 2                                    ; t_shape:114
  0011  PORT_CLOSE 4                                    ; t_shape:115
  0013  JUMP +29 -> 0045                                ; t_shape:115
  0016  LOAD 10                                         ; t_shape:116
  0019  PUSH_SMALL 2                                    ; t_shape:116
  0021  EQ                                              ; t_shape:116
  0022  JUMP_IF_FALSE +7 -> 0032                        ; t_shape:116
  0025  PORT_CLOSE 0                                    ; t_shape:117
  0027  PORT_CLOSE 4                                    ; t_shape:118
  0029  JUMP +13 -> 0045                                ; t_shape:118
  0032  LOAD 12                                         ; t_shape:119
  0035  PUSH_SMALL 2                                    ; t_shape:119
  0037  EQ                                              ; t_shape:119
  0038  JUMP_IF_FALSE +4 -> 0045                        ; t_shape:119
  0041  PORT_CLOSE 0                                    ; t_shape:120
  0043  PORT_CLOSE 2                                    ; t_shape:121
  0045  RETURN                                          ; t_shape:121

f11: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; t_shape:127
  0003  DEFINED                                         ; t_shape:127
  0004  KEEP_IF_TRUE +4 -> 0011                         ; t_shape:127
  0007  LOAD 2                                          ; t_shape:127
  0010  DEFINED                                         ; t_shape:127
  0011  KEEP_IF_TRUE +4 -> 0018                         ; t_shape:127
  0014  LOAD 4                                          ; t_shape:127
  0017  DEFINED                                         ; t_shape:127
  0018  JUMP_IF_FALSE +5 -> 0026                        ; t_shape:127
  0021  MOVE 0                                          ; t_shape:128
  0023  JUMP +49 -> 0075                                ; t_shape:128
  0026  QUERY count depth=0 classes=0xffffffff where=- value=-; t_shape:129
  0037  PUSH_SMALL 0                                    ; t_shape:129
  0039  EQ                                              ; t_shape:129
  0040  KEEP_IF_TRUE +11 -> 0054                        ; t_shape:129
  0043  PARAM 6                                         ; t_shape:129
  0046  KEEP_IF_FALSE +5 -> 0054                        ; t_shape:129
  0049  LOAD 6                                          ; t_shape:129
  0052  DEFINED                                         ; t_shape:129
  0053  NOT                                             ; t_shape:129
  0054  JUMP_IF_FALSE +5 -> 0062                        ; t_shape:129
  0057  MOVE 1                                          ; t_shape:130
  0059  JUMP +13 -> 0075                                ; t_shape:130
  0062  PARAM 6                                         ; t_shape:131
  0065  JUMP_IF_FALSE +5 -> 0073                        ; t_shape:131
  0068  MOVE 0                                          ; t_shape:132
  0070  JUMP +2 -> 0075                                 ; t_shape:132
  0073  MOVE 3                                          ; t_shape:134
  0075  RETURN                                          ; t_shape:134
