; image of genome body_limbs: 4540 bytes, source hash 1da1a942
; 11 params, 34 slots (149 broadcast bits), 0 ports, 6 classes, 12 gradients, 4 relays, 1 messages, 65 functions, 2085 code bytes

f0: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:64
  0003  PUSH_SMALL 0                                    ; body_limbs:64
  0005  NE                                              ; body_limbs:64
  0006  KEEP_IF_FALSE +197 -> 0206                      ; body_limbs:64
  0009  LOAD 2                                          ; body_limbs:64
  0012  NFIELD_CURRENT 2                                ; body_limbs:64
  0015  EQ                                              ; body_limbs:64
  0016  KEEP_IF_FALSE +187 -> 0206                      ; body_limbs:64
  0019  LOAD 3                                          ; body_limbs:64
  0022  JUMP_IF_TRUE +6 -> 0031                         ; body_limbs:64
  0025  NFIELD_CURRENT 3                                ; body_limbs:64
  0028  KEEP_IF_FALSE +175 -> 0206                      ; body_limbs:64
  0031  LOAD 3                                          ; body_limbs:64
  0034  JUMP_IF_TRUE +83 -> 0120                        ; body_limbs:64
  0037  LOAD 0                                          ; body_limbs:64
  0040  JUMP_IF_NE_SMALL +52 -> 0096 0                  ; body_limbs:64
  0044  LOAD 2                                          ; body_limbs:64
  0047  JUMP_IF_NE_SMALL +6 -> 0057 1                   ; body_limbs:64
  0051  LOAD 11                                         ; body_limbs:64
  0054  JUMP_IF_TRUE +63 -> 0120                        ; body_limbs:64
  0057  LOAD 2                                          ; body_limbs:64
  0060  JUMP_IF_NE_SMALL +6 -> 0070 2                   ; body_limbs:64
  0064  LOAD 13                                         ; body_limbs:64
  0067  JUMP_IF_TRUE +50 -> 0120                        ; body_limbs:64
  0070  LOAD 2                                          ; body_limbs:64
  0073  JUMP_IF_NE_SMALL +6 -> 0083 3                   ; body_limbs:64
  0077  LOAD 15                                         ; body_limbs:64
  0080  JUMP_IF_TRUE +37 -> 0120                        ; body_limbs:64
  0083  LOAD 2                                          ; body_limbs:64
  0086  JUMP_IF_NE_SMALL +6 -> 0096 4                   ; body_limbs:64
  0090  LOAD 17                                         ; body_limbs:64
  0093  JUMP_IF_TRUE +24 -> 0120                        ; body_limbs:64
  0096  LOAD 19                                         ; body_limbs:64
  0099  JUMP_IF_TRUE +18 -> 0120                        ; body_limbs:64
  0102  LOAD 23                                         ; body_limbs:64
  0105  JUMP_IF_TRUE +12 -> 0120                        ; body_limbs:64
  0108  LOAD 27                                         ; body_limbs:64
  0111  JUMP_IF_TRUE +6 -> 0120                         ; body_limbs:64
  0114  LOAD 31                                         ; body_limbs:64
  0117  KEEP_IF_FALSE +86 -> 0206                       ; body_limbs:64
  0120  NFIELD_CURRENT 3                                ; body_limbs:64
  0123  KEEP_IF_TRUE +80 -> 0206                        ; body_limbs:64
  0126  NFIELD_CURRENT 0                                ; body_limbs:64
  0129  JUMP_IF_NE_SMALL +52 -> 0185 0                  ; body_limbs:64
  0133  NFIELD_CURRENT 2                                ; body_limbs:64
  0136  JUMP_IF_NE_SMALL +6 -> 0146 1                   ; body_limbs:64
  0140  NFIELD_CURRENT 11                               ; body_limbs:64
  0143  KEEP_IF_TRUE +60 -> 0206                        ; body_limbs:64
  0146  NFIELD_CURRENT 2                                ; body_limbs:64
  0149  JUMP_IF_NE_SMALL +6 -> 0159 2                   ; body_limbs:64
  0153  NFIELD_CURRENT 13                               ; body_limbs:64
  0156  KEEP_IF_TRUE +47 -> 0206                        ; body_limbs:64
  0159  NFIELD_CURRENT 2                                ; body_limbs:64
  0162  JUMP_IF_NE_SMALL +6 -> 0172 3                   ; body_limbs:64
  0166  NFIELD_CURRENT 15                               ; body_limbs:64
  0169  KEEP_IF_TRUE +34 -> 0206                        ; body_limbs:64
  0172  NFIELD_CURRENT 2                                ; body_limbs:64
  0175  JUMP_IF_NE_SMALL +6 -> 0185 4                   ; body_limbs:64
  0179  NFIELD_CURRENT 17                               ; body_limbs:64
  0182  KEEP_IF_TRUE +21 -> 0206                        ; body_limbs:64
  0185  NFIELD_CURRENT 19                               ; body_limbs:64
  0188  KEEP_IF_TRUE +15 -> 0206                        ; body_limbs:64
  0191  NFIELD_CURRENT 23                               ; body_limbs:64
  0194  KEEP_IF_TRUE +9 -> 0206                         ; body_limbs:64
  0197  NFIELD_CURRENT 27                               ; body_limbs:64
  0200  KEEP_IF_TRUE +3 -> 0206                         ; body_limbs:64
  0203  NFIELD_CURRENT 31                               ; body_limbs:64
  0206  RETURN_VALUE                                    ; body_limbs:64

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 19                                         ; body_limbs:69
  0003  JUMP_IF_TRUE +18 -> 0024                        ; body_limbs:69
  0006  LOAD 23                                         ; body_limbs:69
  0009  JUMP_IF_TRUE +12 -> 0024                        ; body_limbs:69
  0012  LOAD 27                                         ; body_limbs:69
  0015  JUMP_IF_TRUE +6 -> 0024                         ; body_limbs:69
  0018  LOAD 31                                         ; body_limbs:69
  0021  JUMP_IF_FALSE +14 -> 0038                       ; body_limbs:69
  0024  NFIELD_CURRENT 0                                ; body_limbs:69
  0027  JUMP_IF_NE_SMALL +7 -> 0038 1                   ; body_limbs:69
  0031  NFIELD_CURRENT 3                                ; body_limbs:69
  0034  NOT                                             ; body_limbs:69
  0035  KEEP_IF_TRUE +36 -> 0074                        ; body_limbs:69
  0038  NFIELD_CURRENT 19                               ; body_limbs:69
  0041  JUMP_IF_TRUE +18 -> 0062                        ; body_limbs:69
  0044  NFIELD_CURRENT 23                               ; body_limbs:69
  0047  JUMP_IF_TRUE +12 -> 0062                        ; body_limbs:69
  0050  NFIELD_CURRENT 27                               ; body_limbs:69
  0053  JUMP_IF_TRUE +6 -> 0062                         ; body_limbs:69
  0056  NFIELD_CURRENT 31                               ; body_limbs:69
  0059  KEEP_IF_FALSE +12 -> 0074                       ; body_limbs:69
  0062  LOAD 0                                          ; body_limbs:69
  0065  EQ_SMALL 1                                      ; body_limbs:69
  0067  KEEP_IF_FALSE +4 -> 0074                        ; body_limbs:69
  0070  LOAD 3                                          ; body_limbs:69
  0073  NOT                                             ; body_limbs:69
  0074  RETURN_VALUE                                    ; body_limbs:69

f2: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:73
  0003  JUMP_IF_NE_SMALL +6 -> 0013 1                   ; body_limbs:73
  0007  NFIELD_CURRENT 4                                ; body_limbs:73
  0010  KEEP_IF_TRUE +11 -> 0024                        ; body_limbs:73
  0013  LOAD 4                                          ; body_limbs:73
  0016  KEEP_IF_FALSE +5 -> 0024                        ; body_limbs:73
  0019  NFIELD_CURRENT 0                                ; body_limbs:73
  0022  EQ_SMALL 1                                      ; body_limbs:73
  0024  RETURN_VALUE                                    ; body_limbs:73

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
  0005  KEEP_IF_FALSE +50 -> 0058                       ; body_limbs:215
  0008  NFIELD_CURRENT 2                                ; body_limbs:215
  0011  JUMP_IF_NE_SMALL +6 -> 0021 1                   ; body_limbs:215
  0015  NFIELD_CURRENT 11                               ; body_limbs:215
  0018  KEEP_IF_TRUE +37 -> 0058                        ; body_limbs:215
  0021  NFIELD_CURRENT 2                                ; body_limbs:215
  0024  JUMP_IF_NE_SMALL +6 -> 0034 2                   ; body_limbs:215
  0028  NFIELD_CURRENT 13                               ; body_limbs:215
  0031  KEEP_IF_TRUE +24 -> 0058                        ; body_limbs:215
  0034  NFIELD_CURRENT 2                                ; body_limbs:215
  0037  JUMP_IF_NE_SMALL +6 -> 0047 3                   ; body_limbs:215
  0041  NFIELD_CURRENT 15                               ; body_limbs:215
  0044  KEEP_IF_TRUE +11 -> 0058                        ; body_limbs:215
  0047  NFIELD_CURRENT 2                                ; body_limbs:215
  0050  EQ_SMALL 4                                      ; body_limbs:215
  0052  KEEP_IF_FALSE +3 -> 0058                        ; body_limbs:215
  0055  NFIELD_CURRENT 17                               ; body_limbs:215
  0058  RETURN_VALUE                                    ; body_limbs:215

f38: ; body function, stack 1, queries nested 1
  0000  LOAD 0                                          ; body_limbs:215
  0003  EQ_SMALL 0                                      ; body_limbs:215
  0005  KEEP_IF_FALSE +73 -> 0081                       ; body_limbs:215
  0008  LOAD 0                                          ; body_limbs:215
  0011  EQ_SMALL 0                                      ; body_limbs:215
  0013  KEEP_IF_FALSE +50 -> 0066                       ; body_limbs:215
  0016  LOAD 2                                          ; body_limbs:215
  0019  JUMP_IF_NE_SMALL +6 -> 0029 1                   ; body_limbs:215
  0023  LOAD 11                                         ; body_limbs:215
  0026  KEEP_IF_TRUE +37 -> 0066                        ; body_limbs:215
  0029  LOAD 2                                          ; body_limbs:215
  0032  JUMP_IF_NE_SMALL +6 -> 0042 2                   ; body_limbs:215
  0036  LOAD 13                                         ; body_limbs:215
  0039  KEEP_IF_TRUE +24 -> 0066                        ; body_limbs:215
  0042  LOAD 2                                          ; body_limbs:215
  0045  JUMP_IF_NE_SMALL +6 -> 0055 3                   ; body_limbs:215
  0049  LOAD 15                                         ; body_limbs:215
  0052  KEEP_IF_TRUE +11 -> 0066                        ; body_limbs:215
  0055  LOAD 2                                          ; body_limbs:215
  0058  EQ_SMALL 4                                      ; body_limbs:215
  0060  KEEP_IF_FALSE +3 -> 0066                        ; body_limbs:215
  0063  LOAD 17                                         ; body_limbs:215
  0066  NOT                                             ; body_limbs:215
  0067  KEEP_IF_FALSE +11 -> 0081                       ; body_limbs:215
  0070  QUERY exists depth=0 classes=0xffffffff where=f37 value=-; body_limbs:215
  0081  STORE 4                                         ; body_limbs:215
  0084  RETURN                                          ; body_limbs:215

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
  0003  JUMP_IF_FALSE +53 -> 0059                       ; body_limbs:255
  0006  LOAD 6                                          ; body_limbs:255
  0009  PARAM 0                                         ; body_limbs:255
  0012  LT                                              ; body_limbs:255
  0013  JUMP_IF_FALSE +43 -> 0059                       ; body_limbs:255
  0016  LOAD 5                                          ; body_limbs:255
  0019  JUMP_IF_NE_SMALL +36 -> 0059 0                  ; body_limbs:255
  0023  QUERY argmin depth=0 classes=0x2 where=- value=f52; body_limbs:256
  0034  LOCAL_SET 0                                     ; body_limbs:256
  0036  LOCAL_GET 0                                     ; body_limbs:257
  0038  PUSH_SMALL -1                                   ; body_limbs:257
  0040  NE                                              ; body_limbs:257
  0041  JUMP_IF_FALSE +15 -> 0059                       ; body_limbs:257
  0044  LOCAL_GET 0                                     ; body_limbs:258
  0046  PUSH_SMALL 1                                    ; body_limbs:258
  0048  LOAD 6                                          ; body_limbs:258
  0051  SEND 0                                          ; body_limbs:258
  0053  PARAM 10                                        ; body_limbs:259
  0056  STORE 5                                         ; body_limbs:259
  0059  RETURN                                          ; body_limbs:259

f54: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:265
  0002  NDIST                                           ; body_limbs:265
  0003  RETURN_VALUE                                    ; body_limbs:265

f55: ; body function, stack 3, queries nested 1
  0000  LOAD 23                                         ; body_limbs:264
  0003  JUMP_IF_FALSE +53 -> 0059                       ; body_limbs:264
  0006  LOAD 7                                          ; body_limbs:264
  0009  PARAM 0                                         ; body_limbs:264
  0012  LT                                              ; body_limbs:264
  0013  JUMP_IF_FALSE +43 -> 0059                       ; body_limbs:264
  0016  LOAD 5                                          ; body_limbs:264
  0019  JUMP_IF_NE_SMALL +36 -> 0059 0                  ; body_limbs:264
  0023  QUERY argmin depth=0 classes=0x2 where=- value=f54; body_limbs:265
  0034  LOCAL_SET 0                                     ; body_limbs:265
  0036  LOCAL_GET 0                                     ; body_limbs:266
  0038  PUSH_SMALL -1                                   ; body_limbs:266
  0040  NE                                              ; body_limbs:266
  0041  JUMP_IF_FALSE +15 -> 0059                       ; body_limbs:266
  0044  LOCAL_GET 0                                     ; body_limbs:267
  0046  PUSH_SMALL 2                                    ; body_limbs:267
  0048  LOAD 7                                          ; body_limbs:267
  0051  SEND 0                                          ; body_limbs:267
  0053  PARAM 10                                        ; body_limbs:268
  0056  STORE 5                                         ; body_limbs:268
  0059  RETURN                                          ; body_limbs:268

f56: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:274
  0002  NDIST                                           ; body_limbs:274
  0003  RETURN_VALUE                                    ; body_limbs:274

f57: ; body function, stack 3, queries nested 1
  0000  LOAD 27                                         ; body_limbs:273
  0003  JUMP_IF_FALSE +53 -> 0059                       ; body_limbs:273
  0006  LOAD 8                                          ; body_limbs:273
  0009  PARAM 0                                         ; body_limbs:273
  0012  LT                                              ; body_limbs:273
  0013  JUMP_IF_FALSE +43 -> 0059                       ; body_limbs:273
  0016  LOAD 5                                          ; body_limbs:273
  0019  JUMP_IF_NE_SMALL +36 -> 0059 0                  ; body_limbs:273
  0023  QUERY argmin depth=0 classes=0x2 where=- value=f56; body_limbs:274
  0034  LOCAL_SET 0                                     ; body_limbs:274
  0036  LOCAL_GET 0                                     ; body_limbs:275
  0038  PUSH_SMALL -1                                   ; body_limbs:275
  0040  NE                                              ; body_limbs:275
  0041  JUMP_IF_FALSE +15 -> 0059                       ; body_limbs:275
  0044  LOCAL_GET 0                                     ; body_limbs:276
  0046  PUSH_SMALL 3                                    ; body_limbs:276
  0048  LOAD 8                                          ; body_limbs:276
  0051  SEND 0                                          ; body_limbs:276
  0053  PARAM 10                                        ; body_limbs:277
  0056  STORE 5                                         ; body_limbs:277
  0059  RETURN                                          ; body_limbs:277

f58: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:283
  0002  NDIST                                           ; body_limbs:283
  0003  RETURN_VALUE                                    ; body_limbs:283

f59: ; body function, stack 3, queries nested 1
  0000  LOAD 31                                         ; body_limbs:282
  0003  JUMP_IF_FALSE +53 -> 0059                       ; body_limbs:282
  0006  LOAD 9                                          ; body_limbs:282
  0009  PARAM 0                                         ; body_limbs:282
  0012  LT                                              ; body_limbs:282
  0013  JUMP_IF_FALSE +43 -> 0059                       ; body_limbs:282
  0016  LOAD 5                                          ; body_limbs:282
  0019  JUMP_IF_NE_SMALL +36 -> 0059 0                  ; body_limbs:282
  0023  QUERY argmin depth=0 classes=0x2 where=- value=f58; body_limbs:283
  0034  LOCAL_SET 0                                     ; body_limbs:283
  0036  LOCAL_GET 0                                     ; body_limbs:284
  0038  PUSH_SMALL -1                                   ; body_limbs:284
  0040  NE                                              ; body_limbs:284
  0041  JUMP_IF_FALSE +15 -> 0059                       ; body_limbs:284
  0044  LOCAL_GET 0                                     ; body_limbs:285
  0046  PUSH_SMALL 4                                    ; body_limbs:285
  0048  LOAD 9                                          ; body_limbs:285
  0051  SEND 0                                          ; body_limbs:285
  0053  PARAM 10                                        ; body_limbs:286
  0056  STORE 5                                         ; body_limbs:286
  0059  RETURN                                          ; body_limbs:286

f60: ; body function, stack 1, queries nested 0
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; body_limbs:315
  0011  JUMP_IF_NE_SMALL +3 -> 0018 0                   ; body_limbs:315
  0015  MOVE 1                                          ; body_limbs:316
  0017  RETURN                                          ; body_limbs:316
  0018  LOAD 0                                          ; body_limbs:318
  0021  JUMP_IF_NE_SMALL +28 -> 0053 0                  ; body_limbs:318
  0025  LOAD_DEFINED 10                                 ; body_limbs:318
  0028  KEEP_IF_FALSE +15 -> 0046                       ; body_limbs:318
  0031  LOAD_DEFINED 12                                 ; body_limbs:318
  0034  KEEP_IF_FALSE +9 -> 0046                        ; body_limbs:318
  0037  LOAD_DEFINED 14                                 ; body_limbs:318
  0040  KEEP_IF_FALSE +3 -> 0046                        ; body_limbs:318
  0043  LOAD_DEFINED 16                                 ; body_limbs:318
  0046  NOT                                             ; body_limbs:318
  0047  JUMP_IF_FALSE +3 -> 0053                        ; body_limbs:318
  0050  MOVE 1                                          ; body_limbs:319
  0052  RETURN                                          ; body_limbs:319
  0053  MOVE 0                                          ; body_limbs:321
  0055  RETURN                                          ; body_limbs:321

f61: ; body function, stack 1, queries nested 0
  0000  LOAD 0                                          ; body_limbs:326
  0003  JUMP_IF_NE_SMALL +10 -> 0017 1                  ; body_limbs:326
  0007  LOAD 3                                          ; body_limbs:326
  0010  NOT                                             ; body_limbs:326
  0011  JUMP_IF_FALSE +3 -> 0017                        ; body_limbs:326
  0014  MOVE 2                                          ; body_limbs:327
  0016  RETURN                                          ; body_limbs:327
  0017  MOVE 0                                          ; body_limbs:329
  0019  RETURN                                          ; body_limbs:329

f62: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:294
  0003  JUMP_IF_NE_SMALL +82 -> 0089 1                  ; body_limbs:294
  0007  LOAD 3                                          ; body_limbs:294
  0010  NOT                                             ; body_limbs:294
  0011  JUMP_IF_FALSE +75 -> 0089                       ; body_limbs:294
  0014  FIELD 0                                         ; body_limbs:295
  0016  STORE 2                                         ; body_limbs:295
  0019  FIELD 0                                         ; body_limbs:296
  0021  JUMP_IF_NE_SMALL +11 -> 0036 1                  ; body_limbs:296
  0025  FIELD 1                                         ; body_limbs:297
  0027  PUSH_SMALL 1                                    ; body_limbs:297
  0029  ADD                                             ; body_limbs:297
  0030  STORE 6                                         ; body_limbs:297
  0033  JUMP +48 -> 0084                                ; body_limbs:297
  0036  FIELD 0                                         ; body_limbs:298
  0038  JUMP_IF_NE_SMALL +11 -> 0053 2                  ; body_limbs:298
  0042  FIELD 1                                         ; body_limbs:299
  0044  PUSH_SMALL 1                                    ; body_limbs:299
  0046  ADD                                             ; body_limbs:299
  0047  STORE 7                                         ; body_limbs:299
  0050  JUMP +31 -> 0084                                ; body_limbs:299
  0053  FIELD 0                                         ; body_limbs:300
  0055  JUMP_IF_NE_SMALL +11 -> 0070 3                  ; body_limbs:300
  0059  FIELD 1                                         ; body_limbs:301
  0061  PUSH_SMALL 1                                    ; body_limbs:301
  0063  ADD                                             ; body_limbs:301
  0064  STORE 8                                         ; body_limbs:301
  0067  JUMP +14 -> 0084                                ; body_limbs:301
  0070  FIELD 0                                         ; body_limbs:302
  0072  JUMP_IF_NE_SMALL +8 -> 0084 4                   ; body_limbs:302
  0076  FIELD 1                                         ; body_limbs:303
  0078  PUSH_SMALL 1                                    ; body_limbs:303
  0080  ADD                                             ; body_limbs:303
  0081  STORE 9                                         ; body_limbs:303
  0084  PUSH_SMALL 1                                    ; body_limbs:305
  0086  STORE 3                                         ; body_limbs:305
  0089  RETURN                                          ; body_limbs:305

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
  0042  JUMP_IF_FALSE +218 -> 0263                      ; body_limbs:174
  0045  PUSH_SMALL 0                                    ; body_limbs:175
  0047  STORE 0                                         ; body_limbs:175
  0050  LOAD 1                                          ; body_limbs:177
  0053  JUMP_IF_NE_SMALL +14 -> 0071 1                  ; body_limbs:177
  0057  PARAM 1                                         ; body_limbs:177
  0060  JUMP_IF_FALSE +8 -> 0071                        ; body_limbs:177
  0063  PUSH_SMALL 1                                    ; body_limbs:178
  0065  STORE 2                                         ; body_limbs:178
  0068  JUMP +60 -> 0131                                ; body_limbs:178
  0071  LOAD 1                                          ; body_limbs:179
  0074  JUMP_IF_NE_SMALL +14 -> 0092 2                  ; body_limbs:179
  0078  PARAM 2                                         ; body_limbs:179
  0081  JUMP_IF_FALSE +8 -> 0092                        ; body_limbs:179
  0084  PUSH_SMALL 2                                    ; body_limbs:180
  0086  STORE 2                                         ; body_limbs:180
  0089  JUMP +39 -> 0131                                ; body_limbs:180
  0092  LOAD 1                                          ; body_limbs:181
  0095  JUMP_IF_NE_SMALL +14 -> 0113 3                  ; body_limbs:181
  0099  PARAM 3                                         ; body_limbs:181
  0102  JUMP_IF_FALSE +8 -> 0113                        ; body_limbs:181
  0105  PUSH_SMALL 3                                    ; body_limbs:182
  0107  STORE 2                                         ; body_limbs:182
  0110  JUMP +18 -> 0131                                ; body_limbs:182
  0113  LOAD 1                                          ; body_limbs:183
  0116  JUMP_IF_NE_SMALL +11 -> 0131 4                  ; body_limbs:183
  0120  PARAM 4                                         ; body_limbs:183
  0123  JUMP_IF_FALSE +5 -> 0131                        ; body_limbs:183
  0126  PUSH_SMALL 4                                    ; body_limbs:184
  0128  STORE 2                                         ; body_limbs:184
  0131  QUERY exists depth=0 classes=0xffffffff where=f63 value=-; body_limbs:187
  0142  LOCAL_SET 1                                     ; body_limbs:187
  0144  LOAD 2                                          ; body_limbs:188
  0147  JUMP_IF_NE_SMALL +7 -> 0158 1                   ; body_limbs:188
  0151  LOCAL_GET 1                                     ; body_limbs:188
  0153  JUMP_IF_FALSE +2 -> 0158                        ; body_limbs:188
  0156  SOURCE_BECOME 5                                 ; body_limbs:188
  0158  LOAD 2                                          ; body_limbs:189
  0161  JUMP_IF_NE_SMALL +7 -> 0172 2                   ; body_limbs:189
  0165  LOCAL_GET 1                                     ; body_limbs:189
  0167  JUMP_IF_FALSE +2 -> 0172                        ; body_limbs:189
  0170  SOURCE_BECOME 7                                 ; body_limbs:189
  0172  LOAD 2                                          ; body_limbs:190
  0175  JUMP_IF_NE_SMALL +7 -> 0186 3                   ; body_limbs:190
  0179  LOCAL_GET 1                                     ; body_limbs:190
  0181  JUMP_IF_FALSE +2 -> 0186                        ; body_limbs:190
  0184  SOURCE_BECOME 9                                 ; body_limbs:190
  0186  LOAD 2                                          ; body_limbs:191
  0189  JUMP_IF_NE_SMALL +7 -> 0200 4                   ; body_limbs:191
  0193  LOCAL_GET 1                                     ; body_limbs:191
  0195  JUMP_IF_FALSE +2 -> 0200                        ; body_limbs:191
  0198  SOURCE_BECOME 11                                ; body_limbs:191
  0200  LOAD 2                                          ; body_limbs:193
  0203  JUMP_IF_NE_SMALL +8 -> 0215 1                   ; body_limbs:193
  0207  LOAD 11                                         ; body_limbs:193
  0210  JUMP_IF_FALSE +2 -> 0215                        ; body_limbs:193
  0213  SOURCE_BECOME 4                                 ; body_limbs:193
  0215  LOAD 2                                          ; body_limbs:194
  0218  JUMP_IF_NE_SMALL +8 -> 0230 2                   ; body_limbs:194
  0222  LOAD 13                                         ; body_limbs:194
  0225  JUMP_IF_FALSE +2 -> 0230                        ; body_limbs:194
  0228  SOURCE_BECOME 6                                 ; body_limbs:194
  0230  LOAD 2                                          ; body_limbs:195
  0233  JUMP_IF_NE_SMALL +8 -> 0245 3                   ; body_limbs:195
  0237  LOAD 15                                         ; body_limbs:195
  0240  JUMP_IF_FALSE +2 -> 0245                        ; body_limbs:195
  0243  SOURCE_BECOME 8                                 ; body_limbs:195
  0245  LOAD 2                                          ; body_limbs:196
  0248  JUMP_IF_NE_SMALL +53 -> 0305 4                  ; body_limbs:196
  0252  LOAD 17                                         ; body_limbs:196
  0255  JUMP_IF_FALSE +47 -> 0305                       ; body_limbs:196
  0258  SOURCE_BECOME 10                                ; body_limbs:196
  0260  JUMP +42 -> 0305                                ; body_limbs:196
  0263  PUSH_SMALL 1                                    ; body_limbs:199
  0265  STORE 0                                         ; body_limbs:199
  0268  PUSH_SMALL 0                                    ; body_limbs:200
  0270  STORE 1                                         ; body_limbs:200
  0273  LOAD 11                                         ; body_limbs:201
  0276  JUMP_IF_FALSE +2 -> 0281                        ; body_limbs:201
  0279  SOURCE_STOP 0                                   ; body_limbs:201
  0281  LOAD 13                                         ; body_limbs:202
  0284  JUMP_IF_FALSE +2 -> 0289                        ; body_limbs:202
  0287  SOURCE_STOP 1                                   ; body_limbs:202
  0289  LOAD 15                                         ; body_limbs:203
  0292  JUMP_IF_FALSE +2 -> 0297                        ; body_limbs:203
  0295  SOURCE_STOP 2                                   ; body_limbs:203
  0297  LOAD 17                                         ; body_limbs:204
  0300  JUMP_IF_FALSE +2 -> 0305                        ; body_limbs:204
  0303  SOURCE_STOP 3                                   ; body_limbs:204
  0305  PUSH_SMALL 0                                    ; body_limbs:207
  0307  STORE 6                                         ; body_limbs:207
  0310  PUSH_SMALL 0                                    ; body_limbs:208
  0312  STORE 7                                         ; body_limbs:208
  0315  PUSH_SMALL 0                                    ; body_limbs:209
  0317  STORE 8                                         ; body_limbs:209
  0320  PUSH_SMALL 0                                    ; body_limbs:210
  0322  STORE 9                                         ; body_limbs:210
  0325  RETURN                                          ; body_limbs:210
