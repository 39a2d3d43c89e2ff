; image of genome body_limbs: 4582 bytes, source hash 1da1a942
; 11 params, 34 slots (149 broadcast bits), 0 ports, 6 classes, 12 gradients, 4 relays, 1 messages, 65 functions, 2127 code bytes

f0: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:64
  0003  PUSH_SMALL 0                                    ; body_limbs:64
  0005  NE                                              ; body_limbs:64
  0006  KEEP_IF_FALSE +207 -> 0216                      ; body_limbs:64
  0009  LOAD 2                                          ; body_limbs:64
  0012  NFIELD_CURRENT 2                                ; body_limbs:64
  0015  EQ                                              ; body_limbs:64
  0016  KEEP_IF_FALSE +197 -> 0216                      ; body_limbs:64
  0019  LOAD 3                                          ; body_limbs:64
  0022  JUMP_IF_TRUE +6 -> 0031                         ; body_limbs:64
  0025  NFIELD_CURRENT 3                                ; body_limbs:64
  0028  KEEP_IF_FALSE +185 -> 0216                      ; body_limbs:64
  0031  LOAD 3                                          ; body_limbs:64
  0034  JUMP_IF_TRUE +88 -> 0125                        ; body_limbs:64
  0037  LOAD 0                                          ; body_limbs:64
  0040  EQ_SMALL 0                                      ; body_limbs:64
  0042  JUMP_IF_FALSE +56 -> 0101                       ; body_limbs:64
  0045  LOAD 2                                          ; body_limbs:64
  0048  EQ_SMALL 1                                      ; body_limbs:64
  0050  JUMP_IF_FALSE +6 -> 0059                        ; body_limbs:64
  0053  LOAD 11                                         ; body_limbs:64
  0056  JUMP_IF_TRUE +66 -> 0125                        ; body_limbs:64
  0059  LOAD 2                                          ; body_limbs:64
  0062  EQ_SMALL 2                                      ; body_limbs:64
  0064  JUMP_IF_FALSE +6 -> 0073                        ; body_limbs:64
  0067  LOAD 13                                         ; body_limbs:64
  0070  JUMP_IF_TRUE +52 -> 0125                        ; body_limbs:64
  0073  LOAD 2                                          ; body_limbs:64
  0076  EQ_SMALL 3                                      ; body_limbs:64
  0078  JUMP_IF_FALSE +6 -> 0087                        ; body_limbs:64
  0081  LOAD 15                                         ; body_limbs:64
  0084  JUMP_IF_TRUE +38 -> 0125                        ; body_limbs:64
  0087  LOAD 2                                          ; body_limbs:64
  0090  EQ_SMALL 4                                      ; body_limbs:64
  0092  JUMP_IF_FALSE +6 -> 0101                        ; body_limbs:64
  0095  LOAD 17                                         ; body_limbs:64
  0098  JUMP_IF_TRUE +24 -> 0125                        ; body_limbs:64
  0101  LOAD 19                                         ; body_limbs:64
  0104  JUMP_IF_TRUE +18 -> 0125                        ; body_limbs:64
  0107  LOAD 23                                         ; body_limbs:64
  0110  JUMP_IF_TRUE +12 -> 0125                        ; body_limbs:64
  0113  LOAD 27                                         ; body_limbs:64
  0116  JUMP_IF_TRUE +6 -> 0125                         ; body_limbs:64
  0119  LOAD 31                                         ; body_limbs:64
  0122  KEEP_IF_FALSE +91 -> 0216                       ; body_limbs:64
  0125  NFIELD_CURRENT 3                                ; body_limbs:64
  0128  KEEP_IF_TRUE +85 -> 0216                        ; body_limbs:64
  0131  NFIELD_CURRENT 0                                ; body_limbs:64
  0134  EQ_SMALL 0                                      ; body_limbs:64
  0136  JUMP_IF_FALSE +56 -> 0195                       ; body_limbs:64
  0139  NFIELD_CURRENT 2                                ; body_limbs:64
  0142  EQ_SMALL 1                                      ; body_limbs:64
  0144  JUMP_IF_FALSE +6 -> 0153                        ; body_limbs:64
  0147  NFIELD_CURRENT 11                               ; body_limbs:64
  0150  KEEP_IF_TRUE +63 -> 0216                        ; body_limbs:64
  0153  NFIELD_CURRENT 2                                ; body_limbs:64
  0156  EQ_SMALL 2                                      ; body_limbs:64
  0158  JUMP_IF_FALSE +6 -> 0167                        ; body_limbs:64
  0161  NFIELD_CURRENT 13                               ; body_limbs:64
  0164  KEEP_IF_TRUE +49 -> 0216                        ; body_limbs:64
  0167  NFIELD_CURRENT 2                                ; body_limbs:64
  0170  EQ_SMALL 3                                      ; body_limbs:64
  0172  JUMP_IF_FALSE +6 -> 0181                        ; body_limbs:64
  0175  NFIELD_CURRENT 15                               ; body_limbs:64
  0178  KEEP_IF_TRUE +35 -> 0216                        ; body_limbs:64
  0181  NFIELD_CURRENT 2                                ; body_limbs:64
  0184  EQ_SMALL 4                                      ; body_limbs:64
  0186  JUMP_IF_FALSE +6 -> 0195                        ; body_limbs:64
  0189  NFIELD_CURRENT 17                               ; body_limbs:64
  0192  KEEP_IF_TRUE +21 -> 0216                        ; body_limbs:64
  0195  NFIELD_CURRENT 19                               ; body_limbs:64
  0198  KEEP_IF_TRUE +15 -> 0216                        ; body_limbs:64
  0201  NFIELD_CURRENT 23                               ; body_limbs:64
  0204  KEEP_IF_TRUE +9 -> 0216                         ; body_limbs:64
  0207  NFIELD_CURRENT 27                               ; body_limbs:64
  0210  KEEP_IF_TRUE +3 -> 0216                         ; body_limbs:64
  0213  NFIELD_CURRENT 31                               ; body_limbs:64
  0216  RETURN_VALUE                                    ; body_limbs:64

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 19                                         ; body_limbs:69
  0003  JUMP_IF_TRUE +18 -> 0024                        ; body_limbs:69
  0006  LOAD 23                                         ; body_limbs:69
  0009  JUMP_IF_TRUE +12 -> 0024                        ; body_limbs:69
  0012  LOAD 27                                         ; body_limbs:69
  0015  JUMP_IF_TRUE +6 -> 0024                         ; body_limbs:69
  0018  LOAD 31                                         ; body_limbs:69
  0021  JUMP_IF_FALSE +15 -> 0039                       ; body_limbs:69
  0024  NFIELD_CURRENT 0                                ; body_limbs:69
  0027  EQ_SMALL 1                                      ; body_limbs:69
  0029  JUMP_IF_FALSE +7 -> 0039                        ; body_limbs:69
  0032  NFIELD_CURRENT 3                                ; body_limbs:69
  0035  NOT                                             ; body_limbs:69
  0036  KEEP_IF_TRUE +36 -> 0075                        ; body_limbs:69
  0039  NFIELD_CURRENT 19                               ; body_limbs:69
  0042  JUMP_IF_TRUE +18 -> 0063                        ; body_limbs:69
  0045  NFIELD_CURRENT 23                               ; body_limbs:69
  0048  JUMP_IF_TRUE +12 -> 0063                        ; body_limbs:69
  0051  NFIELD_CURRENT 27                               ; body_limbs:69
  0054  JUMP_IF_TRUE +6 -> 0063                         ; body_limbs:69
  0057  NFIELD_CURRENT 31                               ; body_limbs:69
  0060  KEEP_IF_FALSE +12 -> 0075                       ; body_limbs:69
  0063  LOAD 0                                          ; body_limbs:69
  0066  EQ_SMALL 1                                      ; body_limbs:69
  0068  KEEP_IF_FALSE +4 -> 0075                        ; body_limbs:69
  0071  LOAD 3                                          ; body_limbs:69
  0074  NOT                                             ; body_limbs:69
  0075  RETURN_VALUE                                    ; body_limbs:69

f2: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:73
  0003  EQ_SMALL 1                                      ; body_limbs:73
  0005  JUMP_IF_FALSE +6 -> 0014                        ; body_limbs:73
  0008  NFIELD_CURRENT 4                                ; body_limbs:73
  0011  KEEP_IF_TRUE +11 -> 0025                        ; body_limbs:73
  0014  LOAD 4                                          ; body_limbs:73
  0017  KEEP_IF_FALSE +5 -> 0025                        ; body_limbs:73
  0020  NFIELD_CURRENT 0                                ; body_limbs:73
  0023  EQ_SMALL 1                                      ; body_limbs:73
  0025  RETURN_VALUE                                    ; body_limbs:73

f3: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:76
  0003  NFIELD_CURRENT 0                                ; body_limbs:76
  0006  EQ                                              ; body_limbs:76
  0007  KEEP_IF_FALSE +9 -> 0019                        ; body_limbs:76
  0010  LOAD 3                                          ; body_limbs:76
  0013  KEEP_IF_TRUE +3 -> 0019                         ; body_limbs:76
  0016  NFIELD_CURRENT 3                                ; body_limbs:76
  0019  RETURN_VALUE                                    ; body_limbs:76

f4: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:79
  0003  NFIELD_CURRENT 0                                ; body_limbs:79
  0006  EQ                                              ; body_limbs:79
  0007  RETURN_VALUE                                    ; body_limbs:79

f5: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:83
  0003  NFIELD_CURRENT 0                                ; body_limbs:83
  0006  NE                                              ; body_limbs:83
  0007  RETURN_VALUE                                    ; body_limbs:83

f6: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:88
  0003  EQ_SMALL 0                                      ; body_limbs:88
  0005  RETURN_VALUE                                    ; body_limbs:88

f7: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:89
  0003  EQ_SMALL 0                                      ; body_limbs:89
  0005  RETURN_VALUE                                    ; body_limbs:89

f8: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:90
  0003  EQ_SMALL 0                                      ; body_limbs:90
  0005  RETURN_VALUE                                    ; body_limbs:90

f9: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:91
  0003  EQ_SMALL 0                                      ; body_limbs:91
  0005  RETURN_VALUE                                    ; body_limbs:91

f10: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:95
  0003  EQ_SMALL 1                                      ; body_limbs:95
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:95
  0008  NFIELD_CURRENT 2                                ; body_limbs:95
  0011  EQ_SMALL 1                                      ; body_limbs:95
  0013  RETURN_VALUE                                    ; body_limbs:95

f11: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:96
  0003  EQ_SMALL 1                                      ; body_limbs:96
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:96
  0008  NFIELD_CURRENT 2                                ; body_limbs:96
  0011  EQ_SMALL 1                                      ; body_limbs:96
  0013  RETURN_VALUE                                    ; body_limbs:96

f12: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:97
  0003  EQ_SMALL 2                                      ; body_limbs:97
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:97
  0008  NFIELD_CURRENT 2                                ; body_limbs:97
  0011  EQ_SMALL 2                                      ; body_limbs:97
  0013  RETURN_VALUE                                    ; body_limbs:97

f13: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:98
  0003  EQ_SMALL 2                                      ; body_limbs:98
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:98
  0008  NFIELD_CURRENT 2                                ; body_limbs:98
  0011  EQ_SMALL 2                                      ; body_limbs:98
  0013  RETURN_VALUE                                    ; body_limbs:98

f14: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:99
  0003  EQ_SMALL 3                                      ; body_limbs:99
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:99
  0008  NFIELD_CURRENT 2                                ; body_limbs:99
  0011  EQ_SMALL 3                                      ; body_limbs:99
  0013  RETURN_VALUE                                    ; body_limbs:99

f15: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:100
  0003  EQ_SMALL 3                                      ; body_limbs:100
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:100
  0008  NFIELD_CURRENT 2                                ; body_limbs:100
  0011  EQ_SMALL 3                                      ; body_limbs:100
  0013  RETURN_VALUE                                    ; body_limbs:100

f16: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:101
  0003  EQ_SMALL 4                                      ; body_limbs:101
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:101
  0008  NFIELD_CURRENT 2                                ; body_limbs:101
  0011  EQ_SMALL 4                                      ; body_limbs:101
  0013  RETURN_VALUE                                    ; body_limbs:101

f17: ; value function, stack 1, queries nested 0
  0000  LOAD 2                                          ; body_limbs:102
  0003  EQ_SMALL 4                                      ; body_limbs:102
  0005  KEEP_IF_FALSE +5 -> 0013                        ; body_limbs:102
  0008  NFIELD_CURRENT 2                                ; body_limbs:102
  0011  EQ_SMALL 4                                      ; body_limbs:102
  0013  RETURN_VALUE                                    ; body_limbs:102

f18: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 0                                    ; body_limbs:115
  0002  STORE 0                                         ; body_limbs:115
  0005  RETURN                                          ; body_limbs:115

f19: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 1                                    ; body_limbs:116
  0002  STORE 0                                         ; body_limbs:116
  0005  RETURN                                          ; body_limbs:116

f20: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 0                                    ; body_limbs:117
  0002  STORE 0                                         ; body_limbs:117
  0005  SOURCE_BECOME 0                                 ; body_limbs:117
  0007  RETURN                                          ; body_limbs:117

f21: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 0                                    ; body_limbs:118
  0002  STORE 0                                         ; body_limbs:118
  0005  SOURCE_BECOME 1                                 ; body_limbs:118
  0007  RETURN                                          ; body_limbs:118

f22: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 0                                    ; body_limbs:119
  0002  STORE 0                                         ; body_limbs:119
  0005  SOURCE_BECOME 2                                 ; body_limbs:119
  0007  RETURN                                          ; body_limbs:119

f23: ; body function, stack 1, queries nested 0
  0000  PUSH_SMALL 0                                    ; body_limbs:120
  0002  STORE 0                                         ; body_limbs:120
  0005  SOURCE_BECOME 3                                 ; body_limbs:120
  0007  RETURN                                          ; body_limbs:120

f24: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 12                               ; body_limbs:128
  0003  LOAD 12                                         ; body_limbs:128
  0006  HGT                                             ; body_limbs:128
  0007  KEEP_IF_FALSE +37 -> 0047                       ; body_limbs:128
  0010  NFIELD_CURRENT 14                               ; body_limbs:128
  0013  NFIELD_CURRENT 16                               ; body_limbs:128
  0016  HSUB                                            ; body_limbs:128
  0017  HABS                                            ; body_limbs:128
  0018  PARAM 9                                         ; body_limbs:128
  0021  HLE                                             ; body_limbs:128
  0022  KEEP_IF_FALSE +22 -> 0047                       ; body_limbs:128
  0025  NFIELD_CURRENT 11                               ; body_limbs:128
  0028  KEEP_IF_TRUE +15 -> 0046                        ; body_limbs:128
  0031  NFIELD_CURRENT 13                               ; body_limbs:128
  0034  KEEP_IF_TRUE +9 -> 0046                         ; body_limbs:128
  0037  NFIELD_CURRENT 15                               ; body_limbs:128
  0040  KEEP_IF_TRUE +3 -> 0046                         ; body_limbs:128
  0043  NFIELD_CURRENT 17                               ; body_limbs:128
  0046  NOT                                             ; body_limbs:128
  0047  RETURN_VALUE                                    ; body_limbs:128

f25: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 12                               ; body_limbs:128
  0003  RETURN_VALUE                                    ; body_limbs:128

f26: ; body function, stack 2, queries nested 1
  0000  LOAD 11                                         ; body_limbs:126
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:126
  0006  QUERY argmax depth=0 classes=0x10 where=f24 value=f25; body_limbs:127
  0017  LOCAL_SET 0                                     ; body_limbs:127
  0019  LOCAL_GET 0                                     ; body_limbs:129
  0021  PUSH_SMALL -1                                   ; body_limbs:129
  0023  NE                                              ; body_limbs:129
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:129
  0027  LOCAL_GET 0                                     ; body_limbs:129
  0029  HANDOVER 0                                      ; body_limbs:129
  0031  RETURN                                          ; body_limbs:129

f27: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 10                               ; body_limbs:135
  0003  LOAD 10                                         ; body_limbs:135
  0006  HGT                                             ; body_limbs:135
  0007  KEEP_IF_FALSE +37 -> 0047                       ; body_limbs:135
  0010  NFIELD_CURRENT 14                               ; body_limbs:135
  0013  NFIELD_CURRENT 16                               ; body_limbs:135
  0016  HSUB                                            ; body_limbs:135
  0017  HABS                                            ; body_limbs:135
  0018  PARAM 9                                         ; body_limbs:135
  0021  HLE                                             ; body_limbs:135
  0022  KEEP_IF_FALSE +22 -> 0047                       ; body_limbs:135
  0025  NFIELD_CURRENT 11                               ; body_limbs:135
  0028  KEEP_IF_TRUE +15 -> 0046                        ; body_limbs:135
  0031  NFIELD_CURRENT 13                               ; body_limbs:135
  0034  KEEP_IF_TRUE +9 -> 0046                         ; body_limbs:135
  0037  NFIELD_CURRENT 15                               ; body_limbs:135
  0040  KEEP_IF_TRUE +3 -> 0046                         ; body_limbs:135
  0043  NFIELD_CURRENT 17                               ; body_limbs:135
  0046  NOT                                             ; body_limbs:135
  0047  RETURN_VALUE                                    ; body_limbs:135

f28: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 10                               ; body_limbs:135
  0003  RETURN_VALUE                                    ; body_limbs:135

f29: ; body function, stack 2, queries nested 1
  0000  LOAD 13                                         ; body_limbs:133
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:133
  0006  QUERY argmax depth=0 classes=0x10 where=f27 value=f28; body_limbs:134
  0017  LOCAL_SET 0                                     ; body_limbs:134
  0019  LOCAL_GET 0                                     ; body_limbs:136
  0021  PUSH_SMALL -1                                   ; body_limbs:136
  0023  NE                                              ; body_limbs:136
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:136
  0027  LOCAL_GET 0                                     ; body_limbs:136
  0029  HANDOVER 1                                      ; body_limbs:136
  0031  RETURN                                          ; body_limbs:136

f30: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 16                               ; body_limbs:142
  0003  LOAD 16                                         ; body_limbs:142
  0006  HGT                                             ; body_limbs:142
  0007  KEEP_IF_FALSE +37 -> 0047                       ; body_limbs:142
  0010  NFIELD_CURRENT 10                               ; body_limbs:142
  0013  NFIELD_CURRENT 12                               ; body_limbs:142
  0016  HSUB                                            ; body_limbs:142
  0017  HABS                                            ; body_limbs:142
  0018  PARAM 9                                         ; body_limbs:142
  0021  HLE                                             ; body_limbs:142
  0022  KEEP_IF_FALSE +22 -> 0047                       ; body_limbs:142
  0025  NFIELD_CURRENT 11                               ; body_limbs:142
  0028  KEEP_IF_TRUE +15 -> 0046                        ; body_limbs:142
  0031  NFIELD_CURRENT 13                               ; body_limbs:142
  0034  KEEP_IF_TRUE +9 -> 0046                         ; body_limbs:142
  0037  NFIELD_CURRENT 15                               ; body_limbs:142
  0040  KEEP_IF_TRUE +3 -> 0046                         ; body_limbs:142
  0043  NFIELD_CURRENT 17                               ; body_limbs:142
  0046  NOT                                             ; body_limbs:142
  0047  RETURN_VALUE                                    ; body_limbs:142

f31: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 16                               ; body_limbs:142
  0003  RETURN_VALUE                                    ; body_limbs:142

f32: ; body function, stack 2, queries nested 1
  0000  LOAD 15                                         ; body_limbs:140
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:140
  0006  QUERY argmax depth=0 classes=0x10 where=f30 value=f31; body_limbs:141
  0017  LOCAL_SET 0                                     ; body_limbs:141
  0019  LOCAL_GET 0                                     ; body_limbs:143
  0021  PUSH_SMALL -1                                   ; body_limbs:143
  0023  NE                                              ; body_limbs:143
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:143
  0027  LOCAL_GET 0                                     ; body_limbs:143
  0029  HANDOVER 2                                      ; body_limbs:143
  0031  RETURN                                          ; body_limbs:143

f33: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 14                               ; body_limbs:149
  0003  LOAD 14                                         ; body_limbs:149
  0006  HGT                                             ; body_limbs:149
  0007  KEEP_IF_FALSE +37 -> 0047                       ; body_limbs:149
  0010  NFIELD_CURRENT 10                               ; body_limbs:149
  0013  NFIELD_CURRENT 12                               ; body_limbs:149
  0016  HSUB                                            ; body_limbs:149
  0017  HABS                                            ; body_limbs:149
  0018  PARAM 9                                         ; body_limbs:149
  0021  HLE                                             ; body_limbs:149
  0022  KEEP_IF_FALSE +22 -> 0047                       ; body_limbs:149
  0025  NFIELD_CURRENT 11                               ; body_limbs:149
  0028  KEEP_IF_TRUE +15 -> 0046                        ; body_limbs:149
  0031  NFIELD_CURRENT 13                               ; body_limbs:149
  0034  KEEP_IF_TRUE +9 -> 0046                         ; body_limbs:149
  0037  NFIELD_CURRENT 15                               ; body_limbs:149
  0040  KEEP_IF_TRUE +3 -> 0046                         ; body_limbs:149
  0043  NFIELD_CURRENT 17                               ; body_limbs:149
  0046  NOT                                             ; body_limbs:149
  0047  RETURN_VALUE                                    ; body_limbs:149

f34: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 14                               ; body_limbs:149
  0003  RETURN_VALUE                                    ; body_limbs:149

f35: ; body function, stack 2, queries nested 1
  0000  LOAD 17                                         ; body_limbs:147
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:147
  0006  QUERY argmax depth=0 classes=0x10 where=f33 value=f34; body_limbs:148
  0017  LOCAL_SET 0                                     ; body_limbs:148
  0019  LOCAL_GET 0                                     ; body_limbs:150
  0021  PUSH_SMALL -1                                   ; body_limbs:150
  0023  NE                                              ; body_limbs:150
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:150
  0027  LOCAL_GET 0                                     ; body_limbs:150
  0029  HANDOVER 3                                      ; body_limbs:150
  0031  RETURN                                          ; body_limbs:150

f36: ; body function, stack 2, queries nested 0
  0000  LOAD_DEFINED 10                                 ; body_limbs:158
  0003  JUMP_IF_FALSE +18 -> 0024                       ; body_limbs:158
  0006  LOAD_DEFINED 12                                 ; body_limbs:158
  0009  JUMP_IF_FALSE +12 -> 0024                       ; body_limbs:158
  0012  LOAD_DEFINED 14                                 ; body_limbs:158
  0015  JUMP_IF_FALSE +6 -> 0024                        ; body_limbs:158
  0018  LOAD_DEFINED 16                                 ; body_limbs:158
  0021  JUMP_IF_TRUE +6 -> 0030                         ; body_limbs:158
  0024  PUSH_SMALL 0                                    ; body_limbs:159
  0026  STORE 1                                         ; body_limbs:159
  0029  RETURN                                          ; body_limbs:159
  0030  LOAD 10                                         ; body_limbs:160
  0033  LOAD 12                                         ; body_limbs:160
  0036  HLE                                             ; body_limbs:160
  0037  JUMP_IF_FALSE +26 -> 0066                       ; body_limbs:160
  0040  LOAD 10                                         ; body_limbs:160
  0043  LOAD 14                                         ; body_limbs:160
  0046  HLE                                             ; body_limbs:160
  0047  JUMP_IF_FALSE +16 -> 0066                       ; body_limbs:160
  0050  LOAD 10                                         ; body_limbs:160
  0053  LOAD 16                                         ; body_limbs:160
  0056  HLE                                             ; body_limbs:160
  0057  JUMP_IF_FALSE +6 -> 0066                        ; body_limbs:160
  0060  PUSH_SMALL 1                                    ; body_limbs:161
  0062  STORE 1                                         ; body_limbs:161
  0065  RETURN                                          ; body_limbs:161
  0066  LOAD 12                                         ; body_limbs:162
  0069  LOAD 14                                         ; body_limbs:162
  0072  HLE                                             ; body_limbs:162
  0073  JUMP_IF_FALSE +16 -> 0092                       ; body_limbs:162
  0076  LOAD 12                                         ; body_limbs:162
  0079  LOAD 16                                         ; body_limbs:162
  0082  HLE                                             ; body_limbs:162
  0083  JUMP_IF_FALSE +6 -> 0092                        ; body_limbs:162
  0086  PUSH_SMALL 2                                    ; body_limbs:163
  0088  STORE 1                                         ; body_limbs:163
  0091  RETURN                                          ; body_limbs:163
  0092  LOAD 14                                         ; body_limbs:164
  0095  LOAD 16                                         ; body_limbs:164
  0098  HLE                                             ; body_limbs:164
  0099  JUMP_IF_FALSE +6 -> 0108                        ; body_limbs:164
  0102  PUSH_SMALL 3                                    ; body_limbs:165
  0104  STORE 1                                         ; body_limbs:165
  0107  RETURN                                          ; body_limbs:165
  0108  PUSH_SMALL 4                                    ; body_limbs:167
  0110  STORE 1                                         ; body_limbs:167
  0113  RETURN                                          ; body_limbs:167

f37: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 0                                ; body_limbs:215
  0003  EQ_SMALL 0                                      ; body_limbs:215
  0005  KEEP_IF_FALSE +53 -> 0061                       ; body_limbs:215
  0008  NFIELD_CURRENT 2                                ; body_limbs:215
  0011  EQ_SMALL 1                                      ; body_limbs:215
  0013  JUMP_IF_FALSE +6 -> 0022                        ; body_limbs:215
  0016  NFIELD_CURRENT 11                               ; body_limbs:215
  0019  KEEP_IF_TRUE +39 -> 0061                        ; body_limbs:215
  0022  NFIELD_CURRENT 2                                ; body_limbs:215
  0025  EQ_SMALL 2                                      ; body_limbs:215
  0027  JUMP_IF_FALSE +6 -> 0036                        ; body_limbs:215
  0030  NFIELD_CURRENT 13                               ; body_limbs:215
  0033  KEEP_IF_TRUE +25 -> 0061                        ; body_limbs:215
  0036  NFIELD_CURRENT 2                                ; body_limbs:215
  0039  EQ_SMALL 3                                      ; body_limbs:215
  0041  JUMP_IF_FALSE +6 -> 0050                        ; body_limbs:215
  0044  NFIELD_CURRENT 15                               ; body_limbs:215
  0047  KEEP_IF_TRUE +11 -> 0061                        ; body_limbs:215
  0050  NFIELD_CURRENT 2                                ; body_limbs:215
  0053  EQ_SMALL 4                                      ; body_limbs:215
  0055  KEEP_IF_FALSE +3 -> 0061                        ; body_limbs:215
  0058  NFIELD_CURRENT 17                               ; body_limbs:215
  0061  RETURN_VALUE                                    ; body_limbs:215

f38: ; body function, stack 1, queries nested 1
  0000  LOAD 0                                          ; body_limbs:215
  0003  EQ_SMALL 0                                      ; body_limbs:215
  0005  KEEP_IF_FALSE +76 -> 0084                       ; body_limbs:215
  0008  LOAD 0                                          ; body_limbs:215
  0011  EQ_SMALL 0                                      ; body_limbs:215
  0013  KEEP_IF_FALSE +53 -> 0069                       ; body_limbs:215
  0016  LOAD 2                                          ; body_limbs:215
  0019  EQ_SMALL 1                                      ; body_limbs:215
  0021  JUMP_IF_FALSE +6 -> 0030                        ; body_limbs:215
  0024  LOAD 11                                         ; body_limbs:215
  0027  KEEP_IF_TRUE +39 -> 0069                        ; body_limbs:215
  0030  LOAD 2                                          ; body_limbs:215
  0033  EQ_SMALL 2                                      ; body_limbs:215
  0035  JUMP_IF_FALSE +6 -> 0044                        ; body_limbs:215
  0038  LOAD 13                                         ; body_limbs:215
  0041  KEEP_IF_TRUE +25 -> 0069                        ; body_limbs:215
  0044  LOAD 2                                          ; body_limbs:215
  0047  EQ_SMALL 3                                      ; body_limbs:215
  0049  JUMP_IF_FALSE +6 -> 0058                        ; body_limbs:215
  0052  LOAD 15                                         ; body_limbs:215
  0055  KEEP_IF_TRUE +11 -> 0069                        ; body_limbs:215
  0058  LOAD 2                                          ; body_limbs:215
  0061  EQ_SMALL 4                                      ; body_limbs:215
  0063  KEEP_IF_FALSE +3 -> 0069                        ; body_limbs:215
  0066  LOAD 17                                         ; body_limbs:215
  0069  NOT                                             ; body_limbs:215
  0070  KEEP_IF_FALSE +11 -> 0084                       ; body_limbs:215
  0073  QUERY exists depth=0 classes=0xffffffff where=f37 value=-; body_limbs:215
  0084  STORE 4                                         ; body_limbs:215
  0087  RETURN                                          ; body_limbs:215

f39: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 20                               ; body_limbs:223
  0003  LOAD 20                                         ; body_limbs:223
  0006  HGT                                             ; body_limbs:223
  0007  RETURN_VALUE                                    ; body_limbs:223

f40: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 20                               ; body_limbs:223
  0003  RETURN_VALUE                                    ; body_limbs:223

f41: ; body function, stack 2, queries nested 1
  0000  LOAD 19                                         ; body_limbs:222
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:222
  0006  QUERY argmax depth=0 classes=0x1 where=f39 value=f40; body_limbs:223
  0017  LOCAL_SET 0                                     ; body_limbs:223
  0019  LOCAL_GET 0                                     ; body_limbs:224
  0021  PUSH_SMALL -1                                   ; body_limbs:224
  0023  NE                                              ; body_limbs:224
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:224
  0027  LOCAL_GET 0                                     ; body_limbs:224
  0029  HANDOVER 4                                      ; body_limbs:224
  0031  RETURN                                          ; body_limbs:224

f42: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 24                               ; body_limbs:229
  0003  LOAD 24                                         ; body_limbs:229
  0006  HGT                                             ; body_limbs:229
  0007  RETURN_VALUE                                    ; body_limbs:229

f43: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 24                               ; body_limbs:229
  0003  RETURN_VALUE                                    ; body_limbs:229

f44: ; body function, stack 2, queries nested 1
  0000  LOAD 23                                         ; body_limbs:228
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:228
  0006  QUERY argmax depth=0 classes=0x1 where=f42 value=f43; body_limbs:229
  0017  LOCAL_SET 0                                     ; body_limbs:229
  0019  LOCAL_GET 0                                     ; body_limbs:230
  0021  PUSH_SMALL -1                                   ; body_limbs:230
  0023  NE                                              ; body_limbs:230
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:230
  0027  LOCAL_GET 0                                     ; body_limbs:230
  0029  HANDOVER 6                                      ; body_limbs:230
  0031  RETURN                                          ; body_limbs:230

f45: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 28                               ; body_limbs:235
  0003  LOAD 28                                         ; body_limbs:235
  0006  HGT                                             ; body_limbs:235
  0007  RETURN_VALUE                                    ; body_limbs:235

f46: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 28                               ; body_limbs:235
  0003  RETURN_VALUE                                    ; body_limbs:235

f47: ; body function, stack 2, queries nested 1
  0000  LOAD 27                                         ; body_limbs:234
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:234
  0006  QUERY argmax depth=0 classes=0x1 where=f45 value=f46; body_limbs:235
  0017  LOCAL_SET 0                                     ; body_limbs:235
  0019  LOCAL_GET 0                                     ; body_limbs:236
  0021  PUSH_SMALL -1                                   ; body_limbs:236
  0023  NE                                              ; body_limbs:236
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:236
  0027  LOCAL_GET 0                                     ; body_limbs:236
  0029  HANDOVER 8                                      ; body_limbs:236
  0031  RETURN                                          ; body_limbs:236

f48: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 32                               ; body_limbs:241
  0003  LOAD 32                                         ; body_limbs:241
  0006  HGT                                             ; body_limbs:241
  0007  RETURN_VALUE                                    ; body_limbs:241

f49: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 32                               ; body_limbs:241
  0003  RETURN_VALUE                                    ; body_limbs:241

f50: ; body function, stack 2, queries nested 1
  0000  LOAD 31                                         ; body_limbs:240
  0003  JUMP_IF_FALSE +25 -> 0031                       ; body_limbs:240
  0006  QUERY argmax depth=0 classes=0x1 where=f48 value=f49; body_limbs:241
  0017  LOCAL_SET 0                                     ; body_limbs:241
  0019  LOCAL_GET 0                                     ; body_limbs:242
  0021  PUSH_SMALL -1                                   ; body_limbs:242
  0023  NE                                              ; body_limbs:242
  0024  JUMP_IF_FALSE +4 -> 0031                        ; body_limbs:242
  0027  LOCAL_GET 0                                     ; body_limbs:242
  0029  HANDOVER 10                                     ; body_limbs:242
  0031  RETURN                                          ; body_limbs:242

f51: ; body function, stack 2, queries nested 0
  0000  LOAD 5                                          ; body_limbs:250
  0003  PUSH_SMALL 0                                    ; body_limbs:250
  0005  GT                                              ; body_limbs:250
  0006  JUMP_IF_FALSE +9 -> 0018                        ; body_limbs:250
  0009  LOAD 5                                          ; body_limbs:251
  0012  PUSH_SMALL 1                                    ; body_limbs:251
  0014  SUB                                             ; body_limbs:251
  0015  STORE 5                                         ; body_limbs:251
  0018  RETURN                                          ; body_limbs:251

f52: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:256
  0002  NDIST                                           ; body_limbs:256
  0003  RETURN_VALUE                                    ; body_limbs:256

f53: ; body function, stack 3, queries nested 1
  0000  LOAD 19                                         ; body_limbs:255
  0003  JUMP_IF_FALSE +54 -> 0060                       ; body_limbs:255
  0006  LOAD 6                                          ; body_limbs:255
  0009  PARAM 0                                         ; body_limbs:255
  0012  LT                                              ; body_limbs:255
  0013  JUMP_IF_FALSE +44 -> 0060                       ; body_limbs:255
  0016  LOAD 5                                          ; body_limbs:255
  0019  EQ_SMALL 0                                      ; body_limbs:255
  0021  JUMP_IF_FALSE +36 -> 0060                       ; body_limbs:255
  0024  QUERY argmin depth=0 classes=0x2 where=- value=f52; body_limbs:256
  0035  LOCAL_SET 0                                     ; body_limbs:256
  0037  LOCAL_GET 0                                     ; body_limbs:257
  0039  PUSH_SMALL -1                                   ; body_limbs:257
  0041  NE                                              ; body_limbs:257
  0042  JUMP_IF_FALSE +15 -> 0060                       ; body_limbs:257
  0045  LOCAL_GET 0                                     ; body_limbs:258
  0047  PUSH_SMALL 1                                    ; body_limbs:258
  0049  LOAD 6                                          ; body_limbs:258
  0052  SEND 0                                          ; body_limbs:258
  0054  PARAM 10                                        ; body_limbs:259
  0057  STORE 5                                         ; body_limbs:259
  0060  RETURN                                          ; body_limbs:259

f54: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:265
  0002  NDIST                                           ; body_limbs:265
  0003  RETURN_VALUE                                    ; body_limbs:265

f55: ; body function, stack 3, queries nested 1
  0000  LOAD 23                                         ; body_limbs:264
  0003  JUMP_IF_FALSE +54 -> 0060                       ; body_limbs:264
  0006  LOAD 7                                          ; body_limbs:264
  0009  PARAM 0                                         ; body_limbs:264
  0012  LT                                              ; body_limbs:264
  0013  JUMP_IF_FALSE +44 -> 0060                       ; body_limbs:264
  0016  LOAD 5                                          ; body_limbs:264
  0019  EQ_SMALL 0                                      ; body_limbs:264
  0021  JUMP_IF_FALSE +36 -> 0060                       ; body_limbs:264
  0024  QUERY argmin depth=0 classes=0x2 where=- value=f54; body_limbs:265
  0035  LOCAL_SET 0                                     ; body_limbs:265
  0037  LOCAL_GET 0                                     ; body_limbs:266
  0039  PUSH_SMALL -1                                   ; body_limbs:266
  0041  NE                                              ; body_limbs:266
  0042  JUMP_IF_FALSE +15 -> 0060                       ; body_limbs:266
  0045  LOCAL_GET 0                                     ; body_limbs:267
  0047  PUSH_SMALL 2                                    ; body_limbs:267
  0049  LOAD 7                                          ; body_limbs:267
  0052  SEND 0                                          ; body_limbs:267
  0054  PARAM 10                                        ; body_limbs:268
  0057  STORE 5                                         ; body_limbs:268
  0060  RETURN                                          ; body_limbs:268

f56: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:274
  0002  NDIST                                           ; body_limbs:274
  0003  RETURN_VALUE                                    ; body_limbs:274

f57: ; body function, stack 3, queries nested 1
  0000  LOAD 27                                         ; body_limbs:273
  0003  JUMP_IF_FALSE +54 -> 0060                       ; body_limbs:273
  0006  LOAD 8                                          ; body_limbs:273
  0009  PARAM 0                                         ; body_limbs:273
  0012  LT                                              ; body_limbs:273
  0013  JUMP_IF_FALSE +44 -> 0060                       ; body_limbs:273
  0016  LOAD 5                                          ; body_limbs:273
  0019  EQ_SMALL 0                                      ; body_limbs:273
  0021  JUMP_IF_FALSE +36 -> 0060                       ; body_limbs:273
  0024  QUERY argmin depth=0 classes=0x2 where=- value=f56; body_limbs:274
  0035  LOCAL_SET 0                                     ; body_limbs:274
  0037  LOCAL_GET 0                                     ; body_limbs:275
  0039  PUSH_SMALL -1                                   ; body_limbs:275
  0041  NE                                              ; body_limbs:275
  0042  JUMP_IF_FALSE +15 -> 0060                       ; body_limbs:275
  0045  LOCAL_GET 0                                     ; body_limbs:276
  0047  PUSH_SMALL 3                                    ; body_limbs:276
  0049  LOAD 8                                          ; body_limbs:276
  0052  SEND 0                                          ; body_limbs:276
  0054  PARAM 10                                        ; body_limbs:277
  0057  STORE 5                                         ; body_limbs:277
  0060  RETURN                                          ; body_limbs:277

f58: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:283
  0002  NDIST                                           ; body_limbs:283
  0003  RETURN_VALUE                                    ; body_limbs:283

f59: ; body function, stack 3, queries nested 1
  0000  LOAD 31                                         ; body_limbs:282
  0003  JUMP_IF_FALSE +54 -> 0060                       ; body_limbs:282
  0006  LOAD 9                                          ; body_limbs:282
  0009  PARAM 0                                         ; body_limbs:282
  0012  LT                                              ; body_limbs:282
  0013  JUMP_IF_FALSE +44 -> 0060                       ; body_limbs:282
  0016  LOAD 5                                          ; body_limbs:282
  0019  EQ_SMALL 0                                      ; body_limbs:282
  0021  JUMP_IF_FALSE +36 -> 0060                       ; body_limbs:282
  0024  QUERY argmin depth=0 classes=0x2 where=- value=f58; body_limbs:283
  0035  LOCAL_SET 0                                     ; body_limbs:283
  0037  LOCAL_GET 0                                     ; body_limbs:284
  0039  PUSH_SMALL -1                                   ; body_limbs:284
  0041  NE                                              ; body_limbs:284
  0042  JUMP_IF_FALSE +15 -> 0060                       ; body_limbs:284
  0045  LOCAL_GET 0                                     ; body_limbs:285
  0047  PUSH_SMALL 4                                    ; body_limbs:285
  0049  LOAD 9                                          ; body_limbs:285
  0052  SEND 0                                          ; body_limbs:285
  0054  PARAM 10                                        ; body_limbs:286
  0057  STORE 5                                         ; body_limbs:286
  0060  RETURN                                          ; body_limbs:286

f60: ; body function, stack 1, queries nested 0
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; body_limbs:315
  0011  EQ_SMALL 0                                      ; body_limbs:315
  0013  JUMP_IF_FALSE +3 -> 0019                        ; body_limbs:315
  0016  MOVE 1                                          ; body_limbs:316
  0018  RETURN                                          ; body_limbs:316
  0019  LOAD 0                                          ; body_limbs:318
  0022  EQ_SMALL 0                                      ; body_limbs:318
  0024  JUMP_IF_FALSE +28 -> 0055                       ; body_limbs:318
  0027  LOAD_DEFINED 10                                 ; body_limbs:318
  0030  KEEP_IF_FALSE +15 -> 0048                       ; body_limbs:318
  0033  LOAD_DEFINED 12                                 ; body_limbs:318
  0036  KEEP_IF_FALSE +9 -> 0048                        ; body_limbs:318
  0039  LOAD_DEFINED 14                                 ; body_limbs:318
  0042  KEEP_IF_FALSE +3 -> 0048                        ; body_limbs:318
  0045  LOAD_DEFINED 16                                 ; body_limbs:318
  0048  NOT                                             ; body_limbs:318
  0049  JUMP_IF_FALSE +3 -> 0055                        ; body_limbs:318
  0052  MOVE 1                                          ; body_limbs:319
  0054  RETURN                                          ; body_limbs:319
  0055  MOVE 0                                          ; body_limbs:321
  0057  RETURN                                          ; body_limbs:321

f61: ; body function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:326
  0003  EQ_SMALL 1                                      ; body_limbs:326
  0005  JUMP_IF_FALSE +10 -> 0018                       ; body_limbs:326
  0008  LOAD 3                                          ; body_limbs:326
  0011  NOT                                             ; body_limbs:326
  0012  JUMP_IF_FALSE +3 -> 0018                        ; body_limbs:326
  0015  MOVE 2                                          ; body_limbs:327
  0017  RETURN                                          ; body_limbs:327
  0018  MOVE 0                                          ; body_limbs:329
  0020  RETURN                                          ; body_limbs:329

f62: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:294
  0003  EQ_SMALL 1                                      ; body_limbs:294
  0005  JUMP_IF_FALSE +86 -> 0094                       ; body_limbs:294
  0008  LOAD 3                                          ; body_limbs:294
  0011  NOT                                             ; body_limbs:294
  0012  JUMP_IF_FALSE +79 -> 0094                       ; body_limbs:294
  0015  FIELD 0                                         ; body_limbs:295
  0017  STORE 2                                         ; body_limbs:295
  0020  FIELD 0                                         ; body_limbs:296
  0022  EQ_SMALL 1                                      ; body_limbs:296
  0024  JUMP_IF_FALSE +11 -> 0038                       ; body_limbs:296
  0027  FIELD 1                                         ; body_limbs:297
  0029  PUSH_SMALL 1                                    ; body_limbs:297
  0031  ADD                                             ; body_limbs:297
  0032  STORE 6                                         ; body_limbs:297
  0035  JUMP +51 -> 0089                                ; body_limbs:297
  0038  FIELD 0                                         ; body_limbs:298
  0040  EQ_SMALL 2                                      ; body_limbs:298
  0042  JUMP_IF_FALSE +11 -> 0056                       ; body_limbs:298
  0045  FIELD 1                                         ; body_limbs:299
  0047  PUSH_SMALL 1                                    ; body_limbs:299
  0049  ADD                                             ; body_limbs:299
  0050  STORE 7                                         ; body_limbs:299
  0053  JUMP +33 -> 0089                                ; body_limbs:299
  0056  FIELD 0                                         ; body_limbs:300
  0058  EQ_SMALL 3                                      ; body_limbs:300
  0060  JUMP_IF_FALSE +11 -> 0074                       ; body_limbs:300
  0063  FIELD 1                                         ; body_limbs:301
  0065  PUSH_SMALL 1                                    ; body_limbs:301
  0067  ADD                                             ; body_limbs:301
  0068  STORE 8                                         ; body_limbs:301
  0071  JUMP +15 -> 0089                                ; body_limbs:301
  0074  FIELD 0                                         ; body_limbs:302
  0076  EQ_SMALL 4                                      ; body_limbs:302
  0078  JUMP_IF_FALSE +8 -> 0089                        ; body_limbs:302
  0081  FIELD 1                                         ; body_limbs:303
  0083  PUSH_SMALL 1                                    ; body_limbs:303
  0085  ADD                                             ; body_limbs:303
  0086  STORE 9                                         ; body_limbs:303
  0089  PUSH_SMALL 1                                    ; body_limbs:305
  0091  STORE 3                                         ; body_limbs:305
  0094  RETURN                                          ; body_limbs:305

f63: ; value function, stack 2, queries nested 0
  0000  NFIELD_CURRENT 0                                ; body_limbs:187
  0003  EQ_SMALL 0                                      ; body_limbs:187
  0005  KEEP_IF_FALSE +16 -> 0024                       ; body_limbs:187
  0008  NFIELD_CURRENT 1                                ; body_limbs:187
  0011  PUSH_SMALL 0                                    ; body_limbs:187
  0013  NE                                              ; body_limbs:187
  0014  KEEP_IF_FALSE +7 -> 0024                        ; body_limbs:187
  0017  NFIELD_CURRENT 1                                ; body_limbs:187
  0020  LOAD 1                                          ; body_limbs:187
  0023  NE                                              ; body_limbs:187
  0024  RETURN_VALUE                                    ; body_limbs:187

f64: ; body function, stack 2, queries nested 1
  0000  LOAD_DEFINED 10                                 ; body_limbs:173
  0003  KEEP_IF_FALSE +32 -> 0038                       ; body_limbs:173
  0006  LOAD_DEFINED 12                                 ; body_limbs:173
  0009  KEEP_IF_FALSE +26 -> 0038                       ; body_limbs:173
  0012  LOAD_DEFINED 14                                 ; body_limbs:173
  0015  KEEP_IF_FALSE +20 -> 0038                       ; body_limbs:173
  0018  LOAD_DEFINED 16                                 ; body_limbs:173
  0021  KEEP_IF_FALSE +14 -> 0038                       ; body_limbs:173
  0024  QUERY count depth=0 classes=0xffffffff where=- value=-; body_limbs:173
  0035  PUSH_SMALL 1                                    ; body_limbs:173
  0037  GE                                              ; body_limbs:173
  0038  LOCAL_SET 0                                     ; body_limbs:173
  0040  LOCAL_GET 0                                     ; body_limbs:174
  0042  JUMP_IF_FALSE +230 -> 0275                      ; body_limbs:174
  0045  PUSH_SMALL 0                                    ; body_limbs:175
  0047  STORE 0                                         ; body_limbs:175
  0050  LOAD 1                                          ; body_limbs:177
  0053  EQ_SMALL 1                                      ; body_limbs:177
  0055  JUMP_IF_FALSE +14 -> 0072                       ; body_limbs:177
  0058  PARAM 1                                         ; body_limbs:177
  0061  JUMP_IF_FALSE +8 -> 0072                        ; body_limbs:177
  0064  PUSH_SMALL 1                                    ; body_limbs:178
  0066  STORE 2                                         ; body_limbs:178
  0069  JUMP +63 -> 0135                                ; body_limbs:178
  0072  LOAD 1                                          ; body_limbs:179
  0075  EQ_SMALL 2                                      ; body_limbs:179
  0077  JUMP_IF_FALSE +14 -> 0094                       ; body_limbs:179
  0080  PARAM 2                                         ; body_limbs:179
  0083  JUMP_IF_FALSE +8 -> 0094                        ; body_limbs:179
  0086  PUSH_SMALL 2                                    ; body_limbs:180
  0088  STORE 2                                         ; body_limbs:180
  0091  JUMP +41 -> 0135                                ; body_limbs:180
  0094  LOAD 1                                          ; body_limbs:181
  0097  EQ_SMALL 3                                      ; body_limbs:181
  0099  JUMP_IF_FALSE +14 -> 0116                       ; body_limbs:181
  0102  PARAM 3                                         ; body_limbs:181
  0105  JUMP_IF_FALSE +8 -> 0116                        ; body_limbs:181
  0108  PUSH_SMALL 3                                    ; body_limbs:182
  0110  STORE 2                                         ; body_limbs:182
  0113  JUMP +19 -> 0135                                ; body_limbs:182
  0116  LOAD 1                                          ; body_limbs:183
  0119  EQ_SMALL 4                                      ; body_limbs:183
  0121  JUMP_IF_FALSE +11 -> 0135                       ; body_limbs:183
  0124  PARAM 4                                         ; body_limbs:183
  0127  JUMP_IF_FALSE +5 -> 0135                        ; body_limbs:183
  0130  PUSH_SMALL 4                                    ; body_limbs:184
  0132  STORE 2                                         ; body_limbs:184
  0135  QUERY exists depth=0 classes=0xffffffff where=f63 value=-; body_limbs:187
  0146  LOCAL_SET 1                                     ; body_limbs:187
  0148  LOAD 2                                          ; body_limbs:188
  0151  EQ_SMALL 1                                      ; body_limbs:188
  0153  JUMP_IF_FALSE +7 -> 0163                        ; body_limbs:188
  0156  LOCAL_GET 1                                     ; body_limbs:188
  0158  JUMP_IF_FALSE +2 -> 0163                        ; body_limbs:188
  0161  SOURCE_BECOME 5                                 ; body_limbs:188
  0163  LOAD 2                                          ; body_limbs:189
  0166  EQ_SMALL 2                                      ; body_limbs:189
  0168  JUMP_IF_FALSE +7 -> 0178                        ; body_limbs:189
  0171  LOCAL_GET 1                                     ; body_limbs:189
  0173  JUMP_IF_FALSE +2 -> 0178                        ; body_limbs:189
  0176  SOURCE_BECOME 7                                 ; body_limbs:189
  0178  LOAD 2                                          ; body_limbs:190
  0181  EQ_SMALL 3                                      ; body_limbs:190
  0183  JUMP_IF_FALSE +7 -> 0193                        ; body_limbs:190
  0186  LOCAL_GET 1                                     ; body_limbs:190
  0188  JUMP_IF_FALSE +2 -> 0193                        ; body_limbs:190
  0191  SOURCE_BECOME 9                                 ; body_limbs:190
  0193  LOAD 2                                          ; body_limbs:191
  0196  EQ_SMALL 4                                      ; body_limbs:191
  0198  JUMP_IF_FALSE +7 -> 0208                        ; body_limbs:191
  0201  LOCAL_GET 1                                     ; body_limbs:191
  0203  JUMP_IF_FALSE +2 -> 0208                        ; body_limbs:191
  0206  SOURCE_BECOME 11                                ; body_limbs:191
  0208  LOAD 2                                          ; body_limbs:193
  0211  EQ_SMALL 1                                      ; body_limbs:193
  0213  JUMP_IF_FALSE +8 -> 0224                        ; body_limbs:193
  0216  LOAD 11                                         ; body_limbs:193
  0219  JUMP_IF_FALSE +2 -> 0224                        ; body_limbs:193
  0222  SOURCE_BECOME 4                                 ; body_limbs:193
  0224  LOAD 2                                          ; body_limbs:194
  0227  EQ_SMALL 2                                      ; body_limbs:194
  0229  JUMP_IF_FALSE +8 -> 0240                        ; body_limbs:194
  0232  LOAD 13                                         ; body_limbs:194
  0235  JUMP_IF_FALSE +2 -> 0240                        ; body_limbs:194
  0238  SOURCE_BECOME 6                                 ; body_limbs:194
  0240  LOAD 2                                          ; body_limbs:195
  0243  EQ_SMALL 3                                      ; body_limbs:195
  0245  JUMP_IF_FALSE +8 -> 0256                        ; body_limbs:195
  0248  LOAD 15                                         ; body_limbs:195
  0251  JUMP_IF_FALSE +2 -> 0256                        ; body_limbs:195
  0254  SOURCE_BECOME 8                                 ; body_limbs:195
  0256  LOAD 2                                          ; body_limbs:196
  0259  EQ_SMALL 4                                      ; body_limbs:196
  0261  JUMP_IF_FALSE +53 -> 0317                       ; body_limbs:196
  0264  LOAD 17                                         ; body_limbs:196
  0267  JUMP_IF_FALSE +47 -> 0317                       ; body_limbs:196
  0270  SOURCE_BECOME 10                                ; body_limbs:196
  0272  JUMP +42 -> 0317                                ; body_limbs:196
  0275  PUSH_SMALL 1                                    ; body_limbs:199
  0277  STORE 0                                         ; body_limbs:199
  0280  PUSH_SMALL 0                                    ; body_limbs:200
  0282  STORE 1                                         ; body_limbs:200
  0285  LOAD 11                                         ; body_limbs:201
  0288  JUMP_IF_FALSE +2 -> 0293                        ; body_limbs:201
  0291  SOURCE_STOP 0                                   ; body_limbs:201
  0293  LOAD 13                                         ; body_limbs:202
  0296  JUMP_IF_FALSE +2 -> 0301                        ; body_limbs:202
  0299  SOURCE_STOP 1                                   ; body_limbs:202
  0301  LOAD 15                                         ; body_limbs:203
  0304  JUMP_IF_FALSE +2 -> 0309                        ; body_limbs:203
  0307  SOURCE_STOP 2                                   ; body_limbs:203
  0309  LOAD 17                                         ; body_limbs:204
  0312  JUMP_IF_FALSE +2 -> 0317                        ; body_limbs:204
  0315  SOURCE_STOP 3                                   ; body_limbs:204
  0317  PUSH_SMALL 0                                    ; body_limbs:207
  0319  STORE 6                                         ; body_limbs:207
  0322  PUSH_SMALL 0                                    ; body_limbs:208
  0324  STORE 7                                         ; body_limbs:208
  0327  PUSH_SMALL 0                                    ; body_limbs:209
  0329  STORE 8                                         ; body_limbs:209
  0332  PUSH_SMALL 0                                    ; body_limbs:210
  0334  STORE 9                                         ; body_limbs:210
  0337  RETURN                                          ; body_limbs:210
