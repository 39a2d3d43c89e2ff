; image of genome body_limbs: 4840 bytes, source hash 1da1a942
; 11 params, 34 slots (149 broadcast bits), 0 ports, 6 classes, 12 gradients, 4 relays, 1 messages, 65 functions, 2385 code bytes

f0: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:64
  0003  PUSH_SMALL 0                                    ; body_limbs:64
  0005  NE                                              ; body_limbs:64
  0006  KEEP_IF_FALSE +249 -> 0258                      ; body_limbs:64
  0009  LOAD 2                                          ; body_limbs:64
  0012  CURRENT 0                                       ; body_limbs:64
  0014  NFIELD 2                                        ; body_limbs:64
  0017  EQ                                              ; body_limbs:64
  0018  KEEP_IF_FALSE +237 -> 0258                      ; body_limbs:64
  0021  LOAD 3                                          ; body_limbs:64
  0024  JUMP_IF_TRUE +8 -> 0035                         ; body_limbs:64
  0027  CURRENT 0                                       ; body_limbs:64
  0029  NFIELD 3                                        ; body_limbs:64
  0032  KEEP_IF_FALSE +223 -> 0258                      ; body_limbs:64
  0035  LOAD 3                                          ; body_limbs:64
  0038  JUMP_IF_TRUE +93 -> 0134                        ; body_limbs:64
  0041  LOAD 0                                          ; body_limbs:64
  0044  PUSH_SMALL 0                                    ; body_limbs:64
  0046  EQ                                              ; body_limbs:64
  0047  JUMP_IF_FALSE +60 -> 0110                       ; body_limbs:64
  0050  LOAD 2                                          ; body_limbs:64
  0053  PUSH_SMALL 1                                    ; body_limbs:64
  0055  EQ                                              ; body_limbs:64
  0056  JUMP_IF_FALSE +6 -> 0065                        ; body_limbs:64
  0059  LOAD 11                                         ; body_limbs:64
  0062  JUMP_IF_TRUE +69 -> 0134                        ; body_limbs:64
  0065  LOAD 2                                          ; body_limbs:64
  0068  PUSH_SMALL 2                                    ; body_limbs:64
  0070  EQ                                              ; body_limbs:64
  0071  JUMP_IF_FALSE +6 -> 0080                        ; body_limbs:64
  0074  LOAD 13                                         ; body_limbs:64
  0077  JUMP_IF_TRUE +54 -> 0134                        ; body_limbs:64
  0080  LOAD 2                                          ; body_limbs:64
  0083  PUSH_SMALL 3                                    ; body_limbs:64
  0085  EQ                                              ; body_limbs:64
  0086  JUMP_IF_FALSE +6 -> 0095                        ; body_limbs:64
  0089  LOAD 15                                         ; body_limbs:64
  0092  JUMP_IF_TRUE +39 -> 0134                        ; body_limbs:64
  0095  LOAD 2                                          ; body_limbs:64
  0098  PUSH_SMALL 4                                    ; body_limbs:64
  0100  EQ                                              ; body_limbs:64
  0101  JUMP_IF_FALSE +6 -> 0110                        ; body_limbs:64
  0104  LOAD 17                                         ; body_limbs:64
  0107  JUMP_IF_TRUE +24 -> 0134                        ; body_limbs:64
  0110  LOAD 19                                         ; body_limbs:64
  0113  JUMP_IF_TRUE +18 -> 0134                        ; body_limbs:64
  0116  LOAD 23                                         ; body_limbs:64
  0119  JUMP_IF_TRUE +12 -> 0134                        ; body_limbs:64
  0122  LOAD 27                                         ; body_limbs:64
  0125  JUMP_IF_TRUE +6 -> 0134                         ; body_limbs:64
  0128  LOAD 31                                         ; body_limbs:64
  0131  KEEP_IF_FALSE +124 -> 0258                      ; body_limbs:64
  0134  CURRENT 0                                       ; body_limbs:64
  0136  NFIELD 3                                        ; body_limbs:64
  0139  KEEP_IF_TRUE +116 -> 0258                       ; body_limbs:64
  0142  CURRENT 0                                       ; body_limbs:64
  0144  NFIELD 0                                        ; body_limbs:64
  0147  PUSH_SMALL 0                                    ; body_limbs:64
  0149  EQ                                              ; body_limbs:64
  0150  JUMP_IF_FALSE +76 -> 0229                       ; body_limbs:64
  0153  CURRENT 0                                       ; body_limbs:64
  0155  NFIELD 2                                        ; body_limbs:64
  0158  PUSH_SMALL 1                                    ; body_limbs:64
  0160  EQ                                              ; body_limbs:64
  0161  JUMP_IF_FALSE +8 -> 0172                        ; body_limbs:64
  0164  CURRENT 0                                       ; body_limbs:64
  0166  NFIELD 11                                       ; body_limbs:64
  0169  KEEP_IF_TRUE +86 -> 0258                        ; body_limbs:64
  0172  CURRENT 0                                       ; body_limbs:64
  0174  NFIELD 2                                        ; body_limbs:64
  0177  PUSH_SMALL 2                                    ; body_limbs:64
  0179  EQ                                              ; body_limbs:64
  0180  JUMP_IF_FALSE +8 -> 0191                        ; body_limbs:64
  0183  CURRENT 0                                       ; body_limbs:64
  0185  NFIELD 13                                       ; body_limbs:64
  0188  KEEP_IF_TRUE +67 -> 0258                        ; body_limbs:64
  0191  CURRENT 0                                       ; body_limbs:64
  0193  NFIELD 2                                        ; body_limbs:64
  0196  PUSH_SMALL 3                                    ; body_limbs:64
  0198  EQ                                              ; body_limbs:64
  0199  JUMP_IF_FALSE +8 -> 0210                        ; body_limbs:64
  0202  CURRENT 0                                       ; body_limbs:64
  0204  NFIELD 15                                       ; body_limbs:64
  0207  KEEP_IF_TRUE +48 -> 0258                        ; body_limbs:64
  0210  CURRENT 0                                       ; body_limbs:64
  0212  NFIELD 2                                        ; body_limbs:64
  0215  PUSH_SMALL 4                                    ; body_limbs:64
  0217  EQ                                              ; body_limbs:64
  0218  JUMP_IF_FALSE +8 -> 0229                        ; body_limbs:64
  0221  CURRENT 0                                       ; body_limbs:64
  0223  NFIELD 17                                       ; body_limbs:64
  0226  KEEP_IF_TRUE +29 -> 0258                        ; body_limbs:64
  0229  CURRENT 0                                       ; body_limbs:64
  0231  NFIELD 19                                       ; body_limbs:64
  0234  KEEP_IF_TRUE +21 -> 0258                        ; body_limbs:64
  0237  CURRENT 0                                       ; body_limbs:64
  0239  NFIELD 23                                       ; body_limbs:64
  0242  KEEP_IF_TRUE +13 -> 0258                        ; body_limbs:64
  0245  CURRENT 0                                       ; body_limbs:64
  0247  NFIELD 27                                       ; body_limbs:64
  0250  KEEP_IF_TRUE +5 -> 0258                         ; body_limbs:64
  0253  CURRENT 0                                       ; body_limbs:64
  0255  NFIELD 31                                       ; body_limbs:64
  0258  RETURN_VALUE                                    ; body_limbs:64

f1: ; value function, stack 2, queries nested 0
  0000  LOAD 19                                         ; body_limbs:69
  0003  JUMP_IF_TRUE +18 -> 0024                        ; body_limbs:69
  0006  LOAD 23                                         ; body_limbs:69
  0009  JUMP_IF_TRUE +12 -> 0024                        ; body_limbs:69
  0012  LOAD 27                                         ; body_limbs:69
  0015  JUMP_IF_TRUE +6 -> 0024                         ; body_limbs:69
  0018  LOAD 31                                         ; body_limbs:69
  0021  JUMP_IF_FALSE +20 -> 0044                       ; body_limbs:69
  0024  CURRENT 0                                       ; body_limbs:69
  0026  NFIELD 0                                        ; body_limbs:69
  0029  PUSH_SMALL 1                                    ; body_limbs:69
  0031  EQ                                              ; body_limbs:69
  0032  JUMP_IF_FALSE +9 -> 0044                        ; body_limbs:69
  0035  CURRENT 0                                       ; body_limbs:69
  0037  NFIELD 3                                        ; body_limbs:69
  0040  NOT                                             ; body_limbs:69
  0041  KEEP_IF_TRUE +45 -> 0089                        ; body_limbs:69
  0044  CURRENT 0                                       ; body_limbs:69
  0046  NFIELD 19                                       ; body_limbs:69
  0049  JUMP_IF_TRUE +24 -> 0076                        ; body_limbs:69
  0052  CURRENT 0                                       ; body_limbs:69
  0054  NFIELD 23                                       ; body_limbs:69
  0057  JUMP_IF_TRUE +16 -> 0076                        ; body_limbs:69
  0060  CURRENT 0                                       ; body_limbs:69
  0062  NFIELD 27                                       ; body_limbs:69
  0065  JUMP_IF_TRUE +8 -> 0076                         ; body_limbs:69
  0068  CURRENT 0                                       ; body_limbs:69
  0070  NFIELD 31                                       ; body_limbs:69
  0073  KEEP_IF_FALSE +13 -> 0089                       ; body_limbs:69
  0076  LOAD 0                                          ; body_limbs:69
  0079  PUSH_SMALL 1                                    ; body_limbs:69
  0081  EQ                                              ; body_limbs:69
  0082  KEEP_IF_FALSE +4 -> 0089                        ; body_limbs:69
  0085  LOAD 3                                          ; body_limbs:69
  0088  NOT                                             ; body_limbs:69
  0089  RETURN_VALUE                                    ; body_limbs:69

f2: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:73
  0003  PUSH_SMALL 1                                    ; body_limbs:73
  0005  EQ                                              ; body_limbs:73
  0006  JUMP_IF_FALSE +8 -> 0017                        ; body_limbs:73
  0009  CURRENT 0                                       ; body_limbs:73
  0011  NFIELD 4                                        ; body_limbs:73
  0014  KEEP_IF_TRUE +14 -> 0031                        ; body_limbs:73
  0017  LOAD 4                                          ; body_limbs:73
  0020  KEEP_IF_FALSE +8 -> 0031                        ; body_limbs:73
  0023  CURRENT 0                                       ; body_limbs:73
  0025  NFIELD 0                                        ; body_limbs:73
  0028  PUSH_SMALL 1                                    ; body_limbs:73
  0030  EQ                                              ; body_limbs:73
  0031  RETURN_VALUE                                    ; body_limbs:73

f3: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:76
  0003  CURRENT 0                                       ; body_limbs:76
  0005  NFIELD 0                                        ; body_limbs:76
  0008  EQ                                              ; body_limbs:76
  0009  KEEP_IF_FALSE +11 -> 0023                       ; body_limbs:76
  0012  LOAD 3                                          ; body_limbs:76
  0015  KEEP_IF_TRUE +5 -> 0023                         ; body_limbs:76
  0018  CURRENT 0                                       ; body_limbs:76
  0020  NFIELD 3                                        ; body_limbs:76
  0023  RETURN_VALUE                                    ; body_limbs:76

f4: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:79
  0003  CURRENT 0                                       ; body_limbs:79
  0005  NFIELD 0                                        ; body_limbs:79
  0008  EQ                                              ; body_limbs:79
  0009  RETURN_VALUE                                    ; body_limbs:79

f5: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:83
  0003  CURRENT 0                                       ; body_limbs:83
  0005  NFIELD 0                                        ; body_limbs:83
  0008  NE                                              ; body_limbs:83
  0009  RETURN_VALUE                                    ; body_limbs:83

f6: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:88
  0003  PUSH_SMALL 0                                    ; body_limbs:88
  0005  EQ                                              ; body_limbs:88
  0006  RETURN_VALUE                                    ; body_limbs:88

f7: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:89
  0003  PUSH_SMALL 0                                    ; body_limbs:89
  0005  EQ                                              ; body_limbs:89
  0006  RETURN_VALUE                                    ; body_limbs:89

f8: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:90
  0003  PUSH_SMALL 0                                    ; body_limbs:90
  0005  EQ                                              ; body_limbs:90
  0006  RETURN_VALUE                                    ; body_limbs:90

f9: ; value function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:91
  0003  PUSH_SMALL 0                                    ; body_limbs:91
  0005  EQ                                              ; body_limbs:91
  0006  RETURN_VALUE                                    ; body_limbs:91

f10: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:95
  0003  PUSH_SMALL 1                                    ; body_limbs:95
  0005  EQ                                              ; body_limbs:95
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:95
  0009  CURRENT 0                                       ; body_limbs:95
  0011  NFIELD 2                                        ; body_limbs:95
  0014  PUSH_SMALL 1                                    ; body_limbs:95
  0016  EQ                                              ; body_limbs:95
  0017  RETURN_VALUE                                    ; body_limbs:95

f11: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:96
  0003  PUSH_SMALL 1                                    ; body_limbs:96
  0005  EQ                                              ; body_limbs:96
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:96
  0009  CURRENT 0                                       ; body_limbs:96
  0011  NFIELD 2                                        ; body_limbs:96
  0014  PUSH_SMALL 1                                    ; body_limbs:96
  0016  EQ                                              ; body_limbs:96
  0017  RETURN_VALUE                                    ; body_limbs:96

f12: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:97
  0003  PUSH_SMALL 2                                    ; body_limbs:97
  0005  EQ                                              ; body_limbs:97
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:97
  0009  CURRENT 0                                       ; body_limbs:97
  0011  NFIELD 2                                        ; body_limbs:97
  0014  PUSH_SMALL 2                                    ; body_limbs:97
  0016  EQ                                              ; body_limbs:97
  0017  RETURN_VALUE                                    ; body_limbs:97

f13: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:98
  0003  PUSH_SMALL 2                                    ; body_limbs:98
  0005  EQ                                              ; body_limbs:98
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:98
  0009  CURRENT 0                                       ; body_limbs:98
  0011  NFIELD 2                                        ; body_limbs:98
  0014  PUSH_SMALL 2                                    ; body_limbs:98
  0016  EQ                                              ; body_limbs:98
  0017  RETURN_VALUE                                    ; body_limbs:98

f14: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:99
  0003  PUSH_SMALL 3                                    ; body_limbs:99
  0005  EQ                                              ; body_limbs:99
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:99
  0009  CURRENT 0                                       ; body_limbs:99
  0011  NFIELD 2                                        ; body_limbs:99
  0014  PUSH_SMALL 3                                    ; body_limbs:99
  0016  EQ                                              ; body_limbs:99
  0017  RETURN_VALUE                                    ; body_limbs:99

f15: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:100
  0003  PUSH_SMALL 3                                    ; body_limbs:100
  0005  EQ                                              ; body_limbs:100
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:100
  0009  CURRENT 0                                       ; body_limbs:100
  0011  NFIELD 2                                        ; body_limbs:100
  0014  PUSH_SMALL 3                                    ; body_limbs:100
  0016  EQ                                              ; body_limbs:100
  0017  RETURN_VALUE                                    ; body_limbs:100

f16: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:101
  0003  PUSH_SMALL 4                                    ; body_limbs:101
  0005  EQ                                              ; body_limbs:101
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:101
  0009  CURRENT 0                                       ; body_limbs:101
  0011  NFIELD 2                                        ; body_limbs:101
  0014  PUSH_SMALL 4                                    ; body_limbs:101
  0016  EQ                                              ; body_limbs:101
  0017  RETURN_VALUE                                    ; body_limbs:101

f17: ; value function, stack 2, queries nested 0
  0000  LOAD 2                                          ; body_limbs:102
  0003  PUSH_SMALL 4                                    ; body_limbs:102
  0005  EQ                                              ; body_limbs:102
  0006  KEEP_IF_FALSE +8 -> 0017                        ; body_limbs:102
  0009  CURRENT 0                                       ; body_limbs:102
  0011  NFIELD 2                                        ; body_limbs:102
  0014  PUSH_SMALL 4                                    ; body_limbs:102
  0016  EQ                                              ; body_limbs:102
  0017  RETURN_VALUE                                    ; body_limbs:102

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
  0000  CURRENT 0                                       ; body_limbs:128
  0002  NFIELD 12                                       ; body_limbs:128
  0005  LOAD 12                                         ; body_limbs:128
  0008  HGT                                             ; body_limbs:128
  0009  KEEP_IF_FALSE +49 -> 0061                       ; body_limbs:128
  0012  CURRENT 0                                       ; body_limbs:128
  0014  NFIELD 14                                       ; body_limbs:128
  0017  CURRENT 0                                       ; body_limbs:128
  0019  NFIELD 16                                       ; body_limbs:128
  0022  HSUB                                            ; body_limbs:128
  0023  HABS                                            ; body_limbs:128
  0024  PARAM 9                                         ; body_limbs:128
  0027  HLE                                             ; body_limbs:128
  0028  KEEP_IF_FALSE +30 -> 0061                       ; body_limbs:128
  0031  CURRENT 0                                       ; body_limbs:128
  0033  NFIELD 11                                       ; body_limbs:128
  0036  KEEP_IF_TRUE +21 -> 0060                        ; body_limbs:128
  0039  CURRENT 0                                       ; body_limbs:128
  0041  NFIELD 13                                       ; body_limbs:128
  0044  KEEP_IF_TRUE +13 -> 0060                        ; body_limbs:128
  0047  CURRENT 0                                       ; body_limbs:128
  0049  NFIELD 15                                       ; body_limbs:128
  0052  KEEP_IF_TRUE +5 -> 0060                         ; body_limbs:128
  0055  CURRENT 0                                       ; body_limbs:128
  0057  NFIELD 17                                       ; body_limbs:128
  0060  NOT                                             ; body_limbs:128
  0061  RETURN_VALUE                                    ; body_limbs:128

f25: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:128
  0002  NFIELD 12                                       ; body_limbs:128
  0005  RETURN_VALUE                                    ; body_limbs:128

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
  0000  CURRENT 0                                       ; body_limbs:135
  0002  NFIELD 10                                       ; body_limbs:135
  0005  LOAD 10                                         ; body_limbs:135
  0008  HGT                                             ; body_limbs:135
  0009  KEEP_IF_FALSE +49 -> 0061                       ; body_limbs:135
  0012  CURRENT 0                                       ; body_limbs:135
  0014  NFIELD 14                                       ; body_limbs:135
  0017  CURRENT 0                                       ; body_limbs:135
  0019  NFIELD 16                                       ; body_limbs:135
  0022  HSUB                                            ; body_limbs:135
  0023  HABS                                            ; body_limbs:135
  0024  PARAM 9                                         ; body_limbs:135
  0027  HLE                                             ; body_limbs:135
  0028  KEEP_IF_FALSE +30 -> 0061                       ; body_limbs:135
  0031  CURRENT 0                                       ; body_limbs:135
  0033  NFIELD 11                                       ; body_limbs:135
  0036  KEEP_IF_TRUE +21 -> 0060                        ; body_limbs:135
  0039  CURRENT 0                                       ; body_limbs:135
  0041  NFIELD 13                                       ; body_limbs:135
  0044  KEEP_IF_TRUE +13 -> 0060                        ; body_limbs:135
  0047  CURRENT 0                                       ; body_limbs:135
  0049  NFIELD 15                                       ; body_limbs:135
  0052  KEEP_IF_TRUE +5 -> 0060                         ; body_limbs:135
  0055  CURRENT 0                                       ; body_limbs:135
  0057  NFIELD 17                                       ; body_limbs:135
  0060  NOT                                             ; body_limbs:135
  0061  RETURN_VALUE                                    ; body_limbs:135

f28: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:135
  0002  NFIELD 10                                       ; body_limbs:135
  0005  RETURN_VALUE                                    ; body_limbs:135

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
  0000  CURRENT 0                                       ; body_limbs:142
  0002  NFIELD 16                                       ; body_limbs:142
  0005  LOAD 16                                         ; body_limbs:142
  0008  HGT                                             ; body_limbs:142
  0009  KEEP_IF_FALSE +49 -> 0061                       ; body_limbs:142
  0012  CURRENT 0                                       ; body_limbs:142
  0014  NFIELD 10                                       ; body_limbs:142
  0017  CURRENT 0                                       ; body_limbs:142
  0019  NFIELD 12                                       ; body_limbs:142
  0022  HSUB                                            ; body_limbs:142
  0023  HABS                                            ; body_limbs:142
  0024  PARAM 9                                         ; body_limbs:142
  0027  HLE                                             ; body_limbs:142
  0028  KEEP_IF_FALSE +30 -> 0061                       ; body_limbs:142
  0031  CURRENT 0                                       ; body_limbs:142
  0033  NFIELD 11                                       ; body_limbs:142
  0036  KEEP_IF_TRUE +21 -> 0060                        ; body_limbs:142
  0039  CURRENT 0                                       ; body_limbs:142
  0041  NFIELD 13                                       ; body_limbs:142
  0044  KEEP_IF_TRUE +13 -> 0060                        ; body_limbs:142
  0047  CURRENT 0                                       ; body_limbs:142
  0049  NFIELD 15                                       ; body_limbs:142
  0052  KEEP_IF_TRUE +5 -> 0060                         ; body_limbs:142
  0055  CURRENT 0                                       ; body_limbs:142
  0057  NFIELD 17                                       ; body_limbs:142
  0060  NOT                                             ; body_limbs:142
  0061  RETURN_VALUE                                    ; body_limbs:142

f31: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:142
  0002  NFIELD 16                                       ; body_limbs:142
  0005  RETURN_VALUE                                    ; body_limbs:142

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
  0000  CURRENT 0                                       ; body_limbs:149
  0002  NFIELD 14                                       ; body_limbs:149
  0005  LOAD 14                                         ; body_limbs:149
  0008  HGT                                             ; body_limbs:149
  0009  KEEP_IF_FALSE +49 -> 0061                       ; body_limbs:149
  0012  CURRENT 0                                       ; body_limbs:149
  0014  NFIELD 10                                       ; body_limbs:149
  0017  CURRENT 0                                       ; body_limbs:149
  0019  NFIELD 12                                       ; body_limbs:149
  0022  HSUB                                            ; body_limbs:149
  0023  HABS                                            ; body_limbs:149
  0024  PARAM 9                                         ; body_limbs:149
  0027  HLE                                             ; body_limbs:149
  0028  KEEP_IF_FALSE +30 -> 0061                       ; body_limbs:149
  0031  CURRENT 0                                       ; body_limbs:149
  0033  NFIELD 11                                       ; body_limbs:149
  0036  KEEP_IF_TRUE +21 -> 0060                        ; body_limbs:149
  0039  CURRENT 0                                       ; body_limbs:149
  0041  NFIELD 13                                       ; body_limbs:149
  0044  KEEP_IF_TRUE +13 -> 0060                        ; body_limbs:149
  0047  CURRENT 0                                       ; body_limbs:149
  0049  NFIELD 15                                       ; body_limbs:149
  0052  KEEP_IF_TRUE +5 -> 0060                         ; body_limbs:149
  0055  CURRENT 0                                       ; body_limbs:149
  0057  NFIELD 17                                       ; body_limbs:149
  0060  NOT                                             ; body_limbs:149
  0061  RETURN_VALUE                                    ; body_limbs:149

f34: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:149
  0002  NFIELD 14                                       ; body_limbs:149
  0005  RETURN_VALUE                                    ; body_limbs:149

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
  0000  LOAD 10                                         ; body_limbs:158
  0003  DEFINED                                         ; body_limbs:158
  0004  JUMP_IF_FALSE +21 -> 0028                       ; body_limbs:158
  0007  LOAD 12                                         ; body_limbs:158
  0010  DEFINED                                         ; body_limbs:158
  0011  JUMP_IF_FALSE +14 -> 0028                       ; body_limbs:158
  0014  LOAD 14                                         ; body_limbs:158
  0017  DEFINED                                         ; body_limbs:158
  0018  JUMP_IF_FALSE +7 -> 0028                        ; body_limbs:158
  0021  LOAD 16                                         ; body_limbs:158
  0024  DEFINED                                         ; body_limbs:158
  0025  JUMP_IF_TRUE +6 -> 0034                         ; body_limbs:158
  0028  PUSH_SMALL 0                                    ; body_limbs:159
  0030  STORE 1                                         ; body_limbs:159
  0033  RETURN                                          ; body_limbs:159
  0034  LOAD 10                                         ; body_limbs:160
  0037  LOAD 12                                         ; body_limbs:160
  0040  HLE                                             ; body_limbs:160
  0041  JUMP_IF_FALSE +26 -> 0070                       ; body_limbs:160
  0044  LOAD 10                                         ; body_limbs:160
  0047  LOAD 14                                         ; body_limbs:160
  0050  HLE                                             ; body_limbs:160
  0051  JUMP_IF_FALSE +16 -> 0070                       ; body_limbs:160
  0054  LOAD 10                                         ; body_limbs:160
  0057  LOAD 16                                         ; body_limbs:160
  0060  HLE                                             ; body_limbs:160
  0061  JUMP_IF_FALSE +6 -> 0070                        ; body_limbs:160
  0064  PUSH_SMALL 1                                    ; body_limbs:161
  0066  STORE 1                                         ; body_limbs:161
  0069  RETURN                                          ; body_limbs:161
  0070  LOAD 12                                         ; body_limbs:162
  0073  LOAD 14                                         ; body_limbs:162
  0076  HLE                                             ; body_limbs:162
  0077  JUMP_IF_FALSE +16 -> 0096                       ; body_limbs:162
  0080  LOAD 12                                         ; body_limbs:162
  0083  LOAD 16                                         ; body_limbs:162
  0086  HLE                                             ; body_limbs:162
  0087  JUMP_IF_FALSE +6 -> 0096                        ; body_limbs:162
  0090  PUSH_SMALL 2                                    ; body_limbs:163
  0092  STORE 1                                         ; body_limbs:163
  0095  RETURN                                          ; body_limbs:163
  0096  LOAD 14                                         ; body_limbs:164
  0099  LOAD 16                                         ; body_limbs:164
  0102  HLE                                             ; body_limbs:164
  0103  JUMP_IF_FALSE +6 -> 0112                        ; body_limbs:164
  0106  PUSH_SMALL 3                                    ; body_limbs:165
  0108  STORE 1                                         ; body_limbs:165
  0111  RETURN                                          ; body_limbs:165
  0112  PUSH_SMALL 4                                    ; body_limbs:167
  0114  STORE 1                                         ; body_limbs:167
  0117  RETURN                                          ; body_limbs:167

f37: ; value function, stack 2, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:215
  0002  NFIELD 0                                        ; body_limbs:215
  0005  PUSH_SMALL 0                                    ; body_limbs:215
  0007  EQ                                              ; body_limbs:215
  0008  KEEP_IF_FALSE +73 -> 0084                       ; body_limbs:215
  0011  CURRENT 0                                       ; body_limbs:215
  0013  NFIELD 2                                        ; body_limbs:215
  0016  PUSH_SMALL 1                                    ; body_limbs:215
  0018  EQ                                              ; body_limbs:215
  0019  JUMP_IF_FALSE +8 -> 0030                        ; body_limbs:215
  0022  CURRENT 0                                       ; body_limbs:215
  0024  NFIELD 11                                       ; body_limbs:215
  0027  KEEP_IF_TRUE +54 -> 0084                        ; body_limbs:215
  0030  CURRENT 0                                       ; body_limbs:215
  0032  NFIELD 2                                        ; body_limbs:215
  0035  PUSH_SMALL 2                                    ; body_limbs:215
  0037  EQ                                              ; body_limbs:215
  0038  JUMP_IF_FALSE +8 -> 0049                        ; body_limbs:215
  0041  CURRENT 0                                       ; body_limbs:215
  0043  NFIELD 13                                       ; body_limbs:215
  0046  KEEP_IF_TRUE +35 -> 0084                        ; body_limbs:215
  0049  CURRENT 0                                       ; body_limbs:215
  0051  NFIELD 2                                        ; body_limbs:215
  0054  PUSH_SMALL 3                                    ; body_limbs:215
  0056  EQ                                              ; body_limbs:215
  0057  JUMP_IF_FALSE +8 -> 0068                        ; body_limbs:215
  0060  CURRENT 0                                       ; body_limbs:215
  0062  NFIELD 15                                       ; body_limbs:215
  0065  KEEP_IF_TRUE +16 -> 0084                        ; body_limbs:215
  0068  CURRENT 0                                       ; body_limbs:215
  0070  NFIELD 2                                        ; body_limbs:215
  0073  PUSH_SMALL 4                                    ; body_limbs:215
  0075  EQ                                              ; body_limbs:215
  0076  KEEP_IF_FALSE +5 -> 0084                        ; body_limbs:215
  0079  CURRENT 0                                       ; body_limbs:215
  0081  NFIELD 17                                       ; body_limbs:215
  0084  RETURN_VALUE                                    ; body_limbs:215

f38: ; body function, stack 2, queries nested 1
  0000  LOAD 0                                          ; body_limbs:215
  0003  PUSH_SMALL 0                                    ; body_limbs:215
  0005  EQ                                              ; body_limbs:215
  0006  KEEP_IF_FALSE +81 -> 0090                       ; body_limbs:215
  0009  LOAD 0                                          ; body_limbs:215
  0012  PUSH_SMALL 0                                    ; body_limbs:215
  0014  EQ                                              ; body_limbs:215
  0015  KEEP_IF_FALSE +57 -> 0075                       ; body_limbs:215
  0018  LOAD 2                                          ; body_limbs:215
  0021  PUSH_SMALL 1                                    ; body_limbs:215
  0023  EQ                                              ; body_limbs:215
  0024  JUMP_IF_FALSE +6 -> 0033                        ; body_limbs:215
  0027  LOAD 11                                         ; body_limbs:215
  0030  KEEP_IF_TRUE +42 -> 0075                        ; body_limbs:215
  0033  LOAD 2                                          ; body_limbs:215
  0036  PUSH_SMALL 2                                    ; body_limbs:215
  0038  EQ                                              ; body_limbs:215
  0039  JUMP_IF_FALSE +6 -> 0048                        ; body_limbs:215
  0042  LOAD 13                                         ; body_limbs:215
  0045  KEEP_IF_TRUE +27 -> 0075                        ; body_limbs:215
  0048  LOAD 2                                          ; body_limbs:215
  0051  PUSH_SMALL 3                                    ; body_limbs:215
  0053  EQ                                              ; body_limbs:215
  0054  JUMP_IF_FALSE +6 -> 0063                        ; body_limbs:215
  0057  LOAD 15                                         ; body_limbs:215
  0060  KEEP_IF_TRUE +12 -> 0075                        ; body_limbs:215
  0063  LOAD 2                                          ; body_limbs:215
  0066  PUSH_SMALL 4                                    ; body_limbs:215
  0068  EQ                                              ; body_limbs:215
  0069  KEEP_IF_FALSE +3 -> 0075                        ; body_limbs:215
  0072  LOAD 17                                         ; body_limbs:215
  0075  NOT                                             ; body_limbs:215
  0076  KEEP_IF_FALSE +11 -> 0090                       ; body_limbs:215
  0079  QUERY exists depth=0 classes=0xffffffff where=f37 value=-; body_limbs:215
  0090  STORE 4                                         ; body_limbs:215
  0093  RETURN                                          ; body_limbs:215

f39: ; value function, stack 2, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:223
  0002  NFIELD 20                                       ; body_limbs:223
  0005  LOAD 20                                         ; body_limbs:223
  0008  HGT                                             ; body_limbs:223
  0009  RETURN_VALUE                                    ; body_limbs:223

f40: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:223
  0002  NFIELD 20                                       ; body_limbs:223
  0005  RETURN_VALUE                                    ; body_limbs:223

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
  0000  CURRENT 0                                       ; body_limbs:229
  0002  NFIELD 24                                       ; body_limbs:229
  0005  LOAD 24                                         ; body_limbs:229
  0008  HGT                                             ; body_limbs:229
  0009  RETURN_VALUE                                    ; body_limbs:229

f43: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:229
  0002  NFIELD 24                                       ; body_limbs:229
  0005  RETURN_VALUE                                    ; body_limbs:229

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
  0000  CURRENT 0                                       ; body_limbs:235
  0002  NFIELD 28                                       ; body_limbs:235
  0005  LOAD 28                                         ; body_limbs:235
  0008  HGT                                             ; body_limbs:235
  0009  RETURN_VALUE                                    ; body_limbs:235

f46: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:235
  0002  NFIELD 28                                       ; body_limbs:235
  0005  RETURN_VALUE                                    ; body_limbs:235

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
  0000  CURRENT 0                                       ; body_limbs:241
  0002  NFIELD 32                                       ; body_limbs:241
  0005  LOAD 32                                         ; body_limbs:241
  0008  HGT                                             ; body_limbs:241
  0009  RETURN_VALUE                                    ; body_limbs:241

f49: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:241
  0002  NFIELD 32                                       ; body_limbs:241
  0005  RETURN_VALUE                                    ; body_limbs:241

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
  0003  JUMP_IF_FALSE +55 -> 0061                       ; body_limbs:255
  0006  LOAD 6                                          ; body_limbs:255
  0009  PARAM 0                                         ; body_limbs:255
  0012  LT                                              ; body_limbs:255
  0013  JUMP_IF_FALSE +45 -> 0061                       ; body_limbs:255
  0016  LOAD 5                                          ; body_limbs:255
  0019  PUSH_SMALL 0                                    ; body_limbs:255
  0021  EQ                                              ; body_limbs:255
  0022  JUMP_IF_FALSE +36 -> 0061                       ; body_limbs:255
  0025  QUERY argmin depth=0 classes=0x2 where=- value=f52; body_limbs:256
  0036  LOCAL_SET 0                                     ; body_limbs:256
  0038  LOCAL_GET 0                                     ; body_limbs:257
  0040  PUSH_SMALL -1                                   ; body_limbs:257
  0042  NE                                              ; body_limbs:257
  0043  JUMP_IF_FALSE +15 -> 0061                       ; body_limbs:257
  0046  LOCAL_GET 0                                     ; body_limbs:258
  0048  PUSH_SMALL 1                                    ; body_limbs:258
  0050  LOAD 6                                          ; body_limbs:258
  0053  SEND 0                                          ; body_limbs:258
  0055  PARAM 10                                        ; body_limbs:259
  0058  STORE 5                                         ; body_limbs:259
  0061  RETURN                                          ; body_limbs:259

f54: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:265
  0002  NDIST                                           ; body_limbs:265
  0003  RETURN_VALUE                                    ; body_limbs:265

f55: ; body function, stack 3, queries nested 1
  0000  LOAD 23                                         ; body_limbs:264
  0003  JUMP_IF_FALSE +55 -> 0061                       ; body_limbs:264
  0006  LOAD 7                                          ; body_limbs:264
  0009  PARAM 0                                         ; body_limbs:264
  0012  LT                                              ; body_limbs:264
  0013  JUMP_IF_FALSE +45 -> 0061                       ; body_limbs:264
  0016  LOAD 5                                          ; body_limbs:264
  0019  PUSH_SMALL 0                                    ; body_limbs:264
  0021  EQ                                              ; body_limbs:264
  0022  JUMP_IF_FALSE +36 -> 0061                       ; body_limbs:264
  0025  QUERY argmin depth=0 classes=0x2 where=- value=f54; body_limbs:265
  0036  LOCAL_SET 0                                     ; body_limbs:265
  0038  LOCAL_GET 0                                     ; body_limbs:266
  0040  PUSH_SMALL -1                                   ; body_limbs:266
  0042  NE                                              ; body_limbs:266
  0043  JUMP_IF_FALSE +15 -> 0061                       ; body_limbs:266
  0046  LOCAL_GET 0                                     ; body_limbs:267
  0048  PUSH_SMALL 2                                    ; body_limbs:267
  0050  LOAD 7                                          ; body_limbs:267
  0053  SEND 0                                          ; body_limbs:267
  0055  PARAM 10                                        ; body_limbs:268
  0058  STORE 5                                         ; body_limbs:268
  0061  RETURN                                          ; body_limbs:268

f56: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:274
  0002  NDIST                                           ; body_limbs:274
  0003  RETURN_VALUE                                    ; body_limbs:274

f57: ; body function, stack 3, queries nested 1
  0000  LOAD 27                                         ; body_limbs:273
  0003  JUMP_IF_FALSE +55 -> 0061                       ; body_limbs:273
  0006  LOAD 8                                          ; body_limbs:273
  0009  PARAM 0                                         ; body_limbs:273
  0012  LT                                              ; body_limbs:273
  0013  JUMP_IF_FALSE +45 -> 0061                       ; body_limbs:273
  0016  LOAD 5                                          ; body_limbs:273
  0019  PUSH_SMALL 0                                    ; body_limbs:273
  0021  EQ                                              ; body_limbs:273
  0022  JUMP_IF_FALSE +36 -> 0061                       ; body_limbs:273
  0025  QUERY argmin depth=0 classes=0x2 where=- value=f56; body_limbs:274
  0036  LOCAL_SET 0                                     ; body_limbs:274
  0038  LOCAL_GET 0                                     ; body_limbs:275
  0040  PUSH_SMALL -1                                   ; body_limbs:275
  0042  NE                                              ; body_limbs:275
  0043  JUMP_IF_FALSE +15 -> 0061                       ; body_limbs:275
  0046  LOCAL_GET 0                                     ; body_limbs:276
  0048  PUSH_SMALL 3                                    ; body_limbs:276
  0050  LOAD 8                                          ; body_limbs:276
  0053  SEND 0                                          ; body_limbs:276
  0055  PARAM 10                                        ; body_limbs:277
  0058  STORE 5                                         ; body_limbs:277
  0061  RETURN                                          ; body_limbs:277

f58: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:283
  0002  NDIST                                           ; body_limbs:283
  0003  RETURN_VALUE                                    ; body_limbs:283

f59: ; body function, stack 3, queries nested 1
  0000  LOAD 31                                         ; body_limbs:282
  0003  JUMP_IF_FALSE +55 -> 0061                       ; body_limbs:282
  0006  LOAD 9                                          ; body_limbs:282
  0009  PARAM 0                                         ; body_limbs:282
  0012  LT                                              ; body_limbs:282
  0013  JUMP_IF_FALSE +45 -> 0061                       ; body_limbs:282
  0016  LOAD 5                                          ; body_limbs:282
  0019  PUSH_SMALL 0                                    ; body_limbs:282
  0021  EQ                                              ; body_limbs:282
  0022  JUMP_IF_FALSE +36 -> 0061                       ; body_limbs:282
  0025  QUERY argmin depth=0 classes=0x2 where=- value=f58; body_limbs:283
  0036  LOCAL_SET 0                                     ; body_limbs:283
  0038  LOCAL_GET 0                                     ; body_limbs:284
  0040  PUSH_SMALL -1                                   ; body_limbs:284
  0042  NE                                              ; body_limbs:284
  0043  JUMP_IF_FALSE +15 -> 0061                       ; body_limbs:284
  0046  LOCAL_GET 0                                     ; body_limbs:285
  0048  PUSH_SMALL 4                                    ; body_limbs:285
  0050  LOAD 9                                          ; body_limbs:285
  0053  SEND 0                                          ; body_limbs:285
  0055  PARAM 10                                        ; body_limbs:286
  0058  STORE 5                                         ; body_limbs:286
  0061  RETURN                                          ; body_limbs:286

f60: ; body function, stack 2, queries nested 0
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; body_limbs:315
  0011  PUSH_SMALL 0                                    ; body_limbs:315
  0013  EQ                                              ; body_limbs:315
  0014  JUMP_IF_FALSE +3 -> 0020                        ; body_limbs:315
  0017  MOVE 1                                          ; body_limbs:316
  0019  RETURN                                          ; body_limbs:316
  0020  LOAD 0                                          ; body_limbs:318
  0023  PUSH_SMALL 0                                    ; body_limbs:318
  0025  EQ                                              ; body_limbs:318
  0026  JUMP_IF_FALSE +32 -> 0061                       ; body_limbs:318
  0029  LOAD 10                                         ; body_limbs:318
  0032  DEFINED                                         ; body_limbs:318
  0033  KEEP_IF_FALSE +18 -> 0054                       ; body_limbs:318
  0036  LOAD 12                                         ; body_limbs:318
  0039  DEFINED                                         ; body_limbs:318
  0040  KEEP_IF_FALSE +11 -> 0054                       ; body_limbs:318
  0043  LOAD 14                                         ; body_limbs:318
  0046  DEFINED                                         ; body_limbs:318
  0047  KEEP_IF_FALSE +4 -> 0054                        ; body_limbs:318
  0050  LOAD 16                                         ; body_limbs:318
  0053  DEFINED                                         ; body_limbs:318
  0054  NOT                                             ; body_limbs:318
  0055  JUMP_IF_FALSE +3 -> 0061                        ; body_limbs:318
  0058  MOVE 1                                          ; body_limbs:319
  0060  RETURN                                          ; body_limbs:319
  0061  MOVE 0                                          ; body_limbs:321
  0063  RETURN                                          ; body_limbs:321

f61: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:326
  0003  PUSH_SMALL 1                                    ; body_limbs:326
  0005  EQ                                              ; body_limbs:326
  0006  JUMP_IF_FALSE +10 -> 0019                       ; body_limbs:326
  0009  LOAD 3                                          ; body_limbs:326
  0012  NOT                                             ; body_limbs:326
  0013  JUMP_IF_FALSE +3 -> 0019                        ; body_limbs:326
  0016  MOVE 2                                          ; body_limbs:327
  0018  RETURN                                          ; body_limbs:327
  0019  MOVE 0                                          ; body_limbs:329
  0021  RETURN                                          ; body_limbs:329

f62: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; body_limbs:294
  0003  PUSH_SMALL 1                                    ; body_limbs:294
  0005  EQ                                              ; body_limbs:294
  0006  JUMP_IF_FALSE +90 -> 0099                       ; body_limbs:294
  0009  LOAD 3                                          ; body_limbs:294
  0012  NOT                                             ; body_limbs:294
  0013  JUMP_IF_FALSE +83 -> 0099                       ; body_limbs:294
  0016  FIELD 0                                         ; body_limbs:295
  0018  STORE 2                                         ; body_limbs:295
  0021  FIELD 0                                         ; body_limbs:296
  0023  PUSH_SMALL 1                                    ; body_limbs:296
  0025  EQ                                              ; body_limbs:296
  0026  JUMP_IF_FALSE +11 -> 0040                       ; body_limbs:296
  0029  FIELD 1                                         ; body_limbs:297
  0031  PUSH_SMALL 1                                    ; body_limbs:297
  0033  ADD                                             ; body_limbs:297
  0034  STORE 6                                         ; body_limbs:297
  0037  JUMP +54 -> 0094                                ; body_limbs:297
  0040  FIELD 0                                         ; body_limbs:298
  0042  PUSH_SMALL 2                                    ; body_limbs:298
  0044  EQ                                              ; body_limbs:298
  0045  JUMP_IF_FALSE +11 -> 0059                       ; body_limbs:298
  0048  FIELD 1                                         ; body_limbs:299
  0050  PUSH_SMALL 1                                    ; body_limbs:299
  0052  ADD                                             ; body_limbs:299
  0053  STORE 7                                         ; body_limbs:299
  0056  JUMP +35 -> 0094                                ; body_limbs:299
  0059  FIELD 0                                         ; body_limbs:300
  0061  PUSH_SMALL 3                                    ; body_limbs:300
  0063  EQ                                              ; body_limbs:300
  0064  JUMP_IF_FALSE +11 -> 0078                       ; body_limbs:300
  0067  FIELD 1                                         ; body_limbs:301
  0069  PUSH_SMALL 1                                    ; body_limbs:301
  0071  ADD                                             ; body_limbs:301
  0072  STORE 8                                         ; body_limbs:301
  0075  JUMP +16 -> 0094                                ; body_limbs:301
  0078  FIELD 0                                         ; body_limbs:302
  0080  PUSH_SMALL 4                                    ; body_limbs:302
  0082  EQ                                              ; body_limbs:302
  0083  JUMP_IF_FALSE +8 -> 0094                        ; body_limbs:302
  0086  FIELD 1                                         ; body_limbs:303
  0088  PUSH_SMALL 1                                    ; body_limbs:303
  0090  ADD                                             ; body_limbs:303
  0091  STORE 9                                         ; body_limbs:303
  0094  PUSH_SMALL 1                                    ; body_limbs:305
  0096  STORE 3                                         ; body_limbs:305
  0099  RETURN                                          ; body_limbs:305

f63: ; value function, stack 2, queries nested 0
  0000  CURRENT 0                                       ; body_limbs:187
  0002  NFIELD 0                                        ; body_limbs:187
  0005  PUSH_SMALL 0                                    ; body_limbs:187
  0007  EQ                                              ; body_limbs:187
  0008  KEEP_IF_FALSE +20 -> 0031                       ; body_limbs:187
  0011  CURRENT 0                                       ; body_limbs:187
  0013  NFIELD 1                                        ; body_limbs:187
  0016  PUSH_SMALL 0                                    ; body_limbs:187
  0018  NE                                              ; body_limbs:187
  0019  KEEP_IF_FALSE +9 -> 0031                        ; body_limbs:187
  0022  CURRENT 0                                       ; body_limbs:187
  0024  NFIELD 1                                        ; body_limbs:187
  0027  LOAD 1                                          ; body_limbs:187
  0030  NE                                              ; body_limbs:187
  0031  RETURN_VALUE                                    ; body_limbs:187

f64: ; body function, stack 2, queries nested 1
  0000  LOAD 10                                         ; body_limbs:173
  0003  DEFINED                                         ; body_limbs:173
  0004  KEEP_IF_FALSE +35 -> 0042                       ; body_limbs:173
  0007  LOAD 12                                         ; body_limbs:173
  0010  DEFINED                                         ; body_limbs:173
  0011  KEEP_IF_FALSE +28 -> 0042                       ; body_limbs:173
  0014  LOAD 14                                         ; body_limbs:173
  0017  DEFINED                                         ; body_limbs:173
  0018  KEEP_IF_FALSE +21 -> 0042                       ; body_limbs:173
  0021  LOAD 16                                         ; body_limbs:173
  0024  DEFINED                                         ; body_limbs:173
  0025  KEEP_IF_FALSE +14 -> 0042                       ; body_limbs:173
  0028  QUERY count depth=0 classes=0xffffffff where=- value=-; body_limbs:173
  0039  PUSH_SMALL 1                                    ; body_limbs:173
  0041  GE                                              ; body_limbs:173
  0042  LOCAL_SET 0                                     ; body_limbs:173
  0044  LOCAL_GET 0                                     ; body_limbs:174
  0046  JUMP_IF_FALSE +242 -> 0291                      ; body_limbs:174
  0049  PUSH_SMALL 0                                    ; body_limbs:175
  0051  STORE 0                                         ; body_limbs:175
  0054  LOAD 1                                          ; body_limbs:177
  0057  PUSH_SMALL 1                                    ; body_limbs:177
  0059  EQ                                              ; body_limbs:177
  0060  JUMP_IF_FALSE +14 -> 0077                       ; body_limbs:177
  0063  PARAM 1                                         ; body_limbs:177
  0066  JUMP_IF_FALSE +8 -> 0077                        ; body_limbs:177
  0069  PUSH_SMALL 1                                    ; body_limbs:178
  0071  STORE 2                                         ; body_limbs:178
  0074  JUMP +66 -> 0143                                ; body_limbs:178
  0077  LOAD 1                                          ; body_limbs:179
  0080  PUSH_SMALL 2                                    ; body_limbs:179
  0082  EQ                                              ; body_limbs:179
  0083  JUMP_IF_FALSE +14 -> 0100                       ; body_limbs:179
  0086  PARAM 2                                         ; body_limbs:179
  0089  JUMP_IF_FALSE +8 -> 0100                        ; body_limbs:179
  0092  PUSH_SMALL 2                                    ; body_limbs:180
  0094  STORE 2                                         ; body_limbs:180
  0097  JUMP +43 -> 0143                                ; body_limbs:180
  0100  LOAD 1                                          ; body_limbs:181
  0103  PUSH_SMALL 3                                    ; body_limbs:181
  0105  EQ                                              ; body_limbs:181
  0106  JUMP_IF_FALSE +14 -> 0123                       ; body_limbs:181
  0109  PARAM 3                                         ; body_limbs:181
  0112  JUMP_IF_FALSE +8 -> 0123                        ; body_limbs:181
  0115  PUSH_SMALL 3                                    ; body_limbs:182
  0117  STORE 2                                         ; body_limbs:182
  0120  JUMP +20 -> 0143                                ; body_limbs:182
  0123  LOAD 1                                          ; body_limbs:183
  0126  PUSH_SMALL 4                                    ; body_limbs:183
  0128  EQ                                              ; body_limbs:183
  0129  JUMP_IF_FALSE +11 -> 0143                       ; body_limbs:183
  0132  PARAM 4                                         ; body_limbs:183
  0135  JUMP_IF_FALSE +5 -> 0143                        ; body_limbs:183
  0138  PUSH_SMALL 4                                    ; body_limbs:184
  0140  STORE 2                                         ; body_limbs:184
  0143  QUERY exists depth=0 classes=0xffffffff where=f63 value=-; body_limbs:187
  0154  LOCAL_SET 1                                     ; body_limbs:187
  0156  LOAD 2                                          ; body_limbs:188
  0159  PUSH_SMALL 1                                    ; body_limbs:188
  0161  EQ                                              ; body_limbs:188
  0162  JUMP_IF_FALSE +7 -> 0172                        ; body_limbs:188
  0165  LOCAL_GET 1                                     ; body_limbs:188
  0167  JUMP_IF_FALSE +2 -> 0172                        ; body_limbs:188
  0170  SOURCE_BECOME 5                                 ; body_limbs:188
  0172  LOAD 2                                          ; body_limbs:189
  0175  PUSH_SMALL 2                                    ; body_limbs:189
  0177  EQ                                              ; body_limbs:189
  0178  JUMP_IF_FALSE +7 -> 0188                        ; body_limbs:189
  0181  LOCAL_GET 1                                     ; body_limbs:189
  0183  JUMP_IF_FALSE +2 -> 0188                        ; body_limbs:189
  0186  SOURCE_BECOME 7                                 ; body_limbs:189
  0188  LOAD 2                                          ; body_limbs:190
  0191  PUSH_SMALL 3                                    ; body_limbs:190
  0193  EQ                                              ; body_limbs:190
  0194  JUMP_IF_FALSE +7 -> 0204                        ; body_limbs:190
  0197  LOCAL_GET 1                                     ; body_limbs:190
  0199  JUMP_IF_FALSE +2 -> 0204                        ; body_limbs:190
  0202  SOURCE_BECOME 9                                 ; body_limbs:190
  0204  LOAD 2                                          ; body_limbs:191
  0207  PUSH_SMALL 4                                    ; body_limbs:191
  0209  EQ                                              ; body_limbs:191
  0210  JUMP_IF_FALSE +7 -> 0220                        ; body_limbs:191
  0213  LOCAL_GET 1                                     ; body_limbs:191
  0215  JUMP_IF_FALSE +2 -> 0220                        ; body_limbs:191
  0218  SOURCE_BECOME 11                                ; body_limbs:191
  0220  LOAD 2                                          ; body_limbs:193
  0223  PUSH_SMALL 1                                    ; body_limbs:193
  0225  EQ                                              ; body_limbs:193
  0226  JUMP_IF_FALSE +8 -> 0237                        ; body_limbs:193
  0229  LOAD 11                                         ; body_limbs:193
  0232  JUMP_IF_FALSE +2 -> 0237                        ; body_limbs:193
  0235  SOURCE_BECOME 4                                 ; body_limbs:193
  0237  LOAD 2                                          ; body_limbs:194
  0240  PUSH_SMALL 2                                    ; body_limbs:194
  0242  EQ                                              ; body_limbs:194
  0243  JUMP_IF_FALSE +8 -> 0254                        ; body_limbs:194
  0246  LOAD 13                                         ; body_limbs:194
  0249  JUMP_IF_FALSE +2 -> 0254                        ; body_limbs:194
  0252  SOURCE_BECOME 6                                 ; body_limbs:194
  0254  LOAD 2                                          ; body_limbs:195
  0257  PUSH_SMALL 3                                    ; body_limbs:195
  0259  EQ                                              ; body_limbs:195
  0260  JUMP_IF_FALSE +8 -> 0271                        ; body_limbs:195
  0263  LOAD 15                                         ; body_limbs:195
  0266  JUMP_IF_FALSE +2 -> 0271                        ; body_limbs:195
  0269  SOURCE_BECOME 8                                 ; body_limbs:195
  0271  LOAD 2                                          ; body_limbs:196
  0274  PUSH_SMALL 4                                    ; body_limbs:196
  0276  EQ                                              ; body_limbs:196
  0277  JUMP_IF_FALSE +53 -> 0333                       ; body_limbs:196
  0280  LOAD 17                                         ; body_limbs:196
  0283  JUMP_IF_FALSE +47 -> 0333                       ; body_limbs:196
  0286  SOURCE_BECOME 10                                ; body_limbs:196
  0288  JUMP +42 -> 0333                                ; body_limbs:196
  0291  PUSH_SMALL 1                                    ; body_limbs:199
  0293  STORE 0                                         ; body_limbs:199
  0296  PUSH_SMALL 0                                    ; body_limbs:200
  0298  STORE 1                                         ; body_limbs:200
  0301  LOAD 11                                         ; body_limbs:201
  0304  JUMP_IF_FALSE +2 -> 0309                        ; body_limbs:201
  0307  SOURCE_STOP 0                                   ; body_limbs:201
  0309  LOAD 13                                         ; body_limbs:202
  0312  JUMP_IF_FALSE +2 -> 0317                        ; body_limbs:202
  0315  SOURCE_STOP 1                                   ; body_limbs:202
  0317  LOAD 15                                         ; body_limbs:203
  0320  JUMP_IF_FALSE +2 -> 0325                        ; body_limbs:203
  0323  SOURCE_STOP 2                                   ; body_limbs:203
  0325  LOAD 17                                         ; body_limbs:204
  0328  JUMP_IF_FALSE +2 -> 0333                        ; body_limbs:204
  0331  SOURCE_STOP 3                                   ; body_limbs:204
  0333  PUSH_SMALL 0                                    ; body_limbs:207
  0335  STORE 6                                         ; body_limbs:207
  0338  PUSH_SMALL 0                                    ; body_limbs:208
  0340  STORE 7                                         ; body_limbs:208
  0343  PUSH_SMALL 0                                    ; body_limbs:209
  0345  STORE 8                                         ; body_limbs:209
  0348  PUSH_SMALL 0                                    ; body_limbs:210
  0350  STORE 9                                         ; body_limbs:210
  0353  RETURN                                          ; body_limbs:210
