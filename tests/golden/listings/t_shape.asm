; image of genome t_shape: 1218 bytes, source hash 7ab9501f
; 7 params, 14 slots (48 broadcast bits), 3 ports, 4 classes, 4 gradients, 0 relays, 0 messages, 13 functions, 357 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; t_shape:42
  0002  LINKED 255                                      ; t_shape:42
  0004  RETURN_VALUE                                    ; t_shape:42

f1: ; value function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; t_shape:46
  0003  JUMP_IF_TRUE +12 -> 0018                        ; t_shape:46
  0006  LOAD_DEFINED 2                                  ; t_shape:46
  0009  JUMP_IF_TRUE +6 -> 0018                         ; t_shape:46
  0012  LOAD_DEFINED 4                                  ; t_shape:46
  0015  KEEP_IF_FALSE +18 -> 0036                       ; t_shape:46
  0018  NFIELD_CURRENT 0                                ; t_shape:46
  0021  DEFINED                                         ; t_shape:46
  0022  KEEP_IF_TRUE +11 -> 0036                        ; t_shape:46
  0025  NFIELD_CURRENT 2                                ; t_shape:46
  0028  DEFINED                                         ; t_shape:46
  0029  KEEP_IF_TRUE +4 -> 0036                         ; t_shape:46
  0032  NFIELD_CURRENT 4                                ; t_shape:46
  0035  DEFINED                                         ; t_shape:46
  0036  RETURN_VALUE                                    ; t_shape:46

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
  0022  JUMP_IF_FALSE +9 -> 0034                        ; t_shape:79
  0025  LOAD 9                                          ; t_shape:79
  0028  JUMP_IF_NE_SMALL +2 -> 0034 0                   ; t_shape:79
  0032  PORT_OPEN 1                                     ; t_shape:80
  0034  RETURN                                          ; t_shape:80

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
  0022  JUMP_IF_FALSE +10 -> 0035                       ; t_shape:97
  0025  LOAD 11                                         ; t_shape:97
  0028  JUMP_IF_NE_SMALL +3 -> 0035 0                   ; t_shape:97
  0032  PORT_OPEN 3                                     ; t_shape:98
  0034  RETURN                                          ; t_shape:98
  0035  LOAD_DEFINED 2                                  ; t_shape:99
  0038  JUMP_IF_TRUE +2 -> 0043                         ; t_shape:99
  0041  PORT_CLOSE 3                                    ; t_shape:100
  0043  RETURN                                          ; t_shape:100

f9: ; body function, stack 3, queries nested 0
  0000  LOAD 4                                          ; t_shape:105
  0003  PARAM 1                                         ; t_shape:105
  0006  PUSH_SMALL 1                                    ; t_shape:105
  0008  SUB                                             ; t_shape:105
  0009  EQ                                              ; t_shape:105
  0010  JUMP_IF_FALSE +3 -> 0016                        ; t_shape:105
  0013  PORT_CLOSE 5                                    ; t_shape:106
  0015  RETURN                                          ; t_shape:106
  0016  LOAD 4                                          ; t_shape:107
  0019  PUSH_SMALL 0                                    ; t_shape:107
  0021  HGE                                             ; t_shape:107
  0022  JUMP_IF_FALSE +10 -> 0035                       ; t_shape:107
  0025  LOAD 13                                         ; t_shape:107
  0028  JUMP_IF_NE_SMALL +3 -> 0035 0                   ; t_shape:107
  0032  PORT_OPEN 5                                     ; t_shape:108
  0034  RETURN                                          ; t_shape:108
  0035  LOAD_DEFINED 4                                  ; t_shape:109
  0038  JUMP_IF_TRUE +2 -> 0043                         ; t_shape:109
  0041  PORT_CLOSE 5                                    ; t_shape:110
  0043  RETURN                                          ; t_shape:110

f10: ; body function, stack 1, queries nested 0
  0000  LOAD 8                                          ; t_shape:117
  0003  JUMP_IF_NE_SMALL +5 -> 0012 2                   ; t_shape:117
  0007  PORT_CLOSE 2                                    ; t_shape:118
  0009  PORT_CLOSE 4                                    ; t_shape:119
  0011  RETURN                                          ; t_shape:119
  0012  LOAD 10                                         ; t_shape:120
  0015  JUMP_IF_NE_SMALL +5 -> 0024 2                   ; t_shape:120
  0019  PORT_CLOSE 0                                    ; t_shape:121
  0021  PORT_CLOSE 4                                    ; t_shape:122
  0023  RETURN                                          ; t_shape:122
  0024  LOAD 12                                         ; t_shape:123
  0027  JUMP_IF_NE_SMALL +4 -> 0035 2                   ; t_shape:123
  0031  PORT_CLOSE 0                                    ; t_shape:124
  0033  PORT_CLOSE 2                                    ; t_shape:125
  0035  RETURN                                          ; t_shape:125

f11: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 0                                ; t_shape:135
  0003  DEFINED                                         ; t_shape:135
  0004  KEEP_IF_TRUE +11 -> 0018                        ; t_shape:135
  0007  NFIELD_CURRENT 2                                ; t_shape:135
  0010  DEFINED                                         ; t_shape:135
  0011  KEEP_IF_TRUE +4 -> 0018                         ; t_shape:135
  0014  NFIELD_CURRENT 4                                ; t_shape:135
  0017  DEFINED                                         ; t_shape:135
  0018  RETURN_VALUE                                    ; t_shape:135

f12: ; body function, stack 1, queries nested 1
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; t_shape:131
  0011  JUMP_IF_NE_SMALL +3 -> 0018 0                   ; t_shape:131
  0015  MOVE 1                                          ; t_shape:132
  0017  RETURN                                          ; t_shape:132
  0018  LOAD_DEFINED 0                                  ; t_shape:133
  0021  JUMP_IF_TRUE +12 -> 0036                        ; t_shape:133
  0024  LOAD_DEFINED 2                                  ; t_shape:133
  0027  JUMP_IF_TRUE +6 -> 0036                         ; t_shape:133
  0030  LOAD_DEFINED 4                                  ; t_shape:133
  0033  JUMP_IF_FALSE +3 -> 0039                        ; t_shape:133
  0036  MOVE 0                                          ; t_shape:134
  0038  RETURN                                          ; t_shape:134
  0039  LOAD_DEFINED 6                                  ; t_shape:135
  0042  NOT                                             ; t_shape:135
  0043  JUMP_IF_FALSE +24 -> 0070                       ; t_shape:135
  0046  PARAM 6                                         ; t_shape:135
  0049  JUMP_IF_TRUE +15 -> 0067                        ; t_shape:135
  0052  QUERY exists depth=0 classes=0xffffffff where=f11 value=-; t_shape:135
  0063  NOT                                             ; t_shape:135
  0064  JUMP_IF_FALSE +3 -> 0070                        ; t_shape:135
  0067  MOVE 1                                          ; t_shape:136
  0069  RETURN                                          ; t_shape:136
  0070  PARAM 6                                         ; t_shape:140
  0073  JUMP_IF_FALSE +3 -> 0079                        ; t_shape:140
  0076  MOVE 0                                          ; t_shape:141
  0078  RETURN                                          ; t_shape:141
  0079  MOVE 3                                          ; t_shape:143
  0081  RETURN                                          ; t_shape:143
