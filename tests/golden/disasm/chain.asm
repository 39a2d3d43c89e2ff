; image of genome chain: 618 bytes, source hash d7b081b3
; 6 params, 6 slots (22 broadcast bits), 1 ports, 4 classes, 2 gradients, 0 relays, 0 messages, 8 functions, 133 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; chain:25
  0002  LINKED 255                                      ; chain:25
  0004  RETURN_VALUE                                    ; chain:25

f1: ; value function, stack 1, queries nested 0
  0000  LOAD 0                                          ; chain:29
  0003  DEFINED                                         ; chain:29
  0004  KEEP_IF_FALSE +6 -> 0013                        ; chain:29
  0007  CURRENT 0                                       ; chain:29
  0009  NFIELD 0                                        ; chain:29
  0012  DEFINED                                         ; chain:29
  0013  RETURN_VALUE                                    ; chain:29

f2: ; value function, stack 1, queries nested 0
  0000  PARAM 5                                         ; chain:33
  0003  RETURN_VALUE                                    ; chain:33

f3: ; value function, stack 1, queries nested 0
  0000  PUSH_SMALL 1                                    ; chain:37
  0002  RETURN_VALUE                                    ; chain:37

f4: ; body function, stack 0, queries nested 0
  0000  PORT_CLOSE 0                                    ; chain:48
  0002  PORT_OPEN 1                                     ; chain:48
  0004  SOURCE_BECOME 0                                 ; chain:48
  0006  SOURCE_BECOME 1                                 ; chain:49
  0008  RETURN                                          ; chain:49

f5: ; body function, stack 0, queries nested 0
  0000  PORT_OPEN 0                                     ; chain:52
  0002  PORT_CLOSE 1                                    ; chain:52
  0004  RETURN                                          ; chain:52

f6: ; body function, stack 3, queries nested 0
  0000  LOAD 0                                          ; chain:57
  0003  PARAM 0                                         ; chain:57
  0006  PUSH_SMALL 1                                    ; chain:57
  0008  SUB                                             ; chain:57
  0009  EQ                                              ; chain:57
  0010  JUMP_IF_FALSE +3 -> 0016                        ; chain:57
  0013  PORT_CLOSE 1                                    ; chain:58
  0015  RETURN                                          ; chain:58
  0016  LOAD 0                                          ; chain:59
  0019  PUSH_SMALL 0                                    ; chain:59
  0021  HGE                                             ; chain:59
  0022  JUMP_IF_FALSE +11 -> 0036                       ; chain:59
  0025  LOAD 5                                          ; chain:59
  0028  PUSH_SMALL 0                                    ; chain:59
  0030  EQ                                              ; chain:59
  0031  JUMP_IF_FALSE +2 -> 0036                        ; chain:59
  0034  PORT_OPEN 1                                     ; chain:60
  0036  RETURN                                          ; chain:60

f7: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; chain:66
  0003  DEFINED                                         ; chain:66
  0004  JUMP_IF_FALSE +3 -> 0010                        ; chain:66
  0007  MOVE 0                                          ; chain:67
  0009  RETURN                                          ; chain:67
  0010  QUERY count depth=0 classes=0xffffffff where=- value=-; chain:68
  0021  PUSH_SMALL 0                                    ; chain:68
  0023  EQ                                              ; chain:68
  0024  JUMP_IF_TRUE +14 -> 0041                        ; chain:68
  0027  PARAM 5                                         ; chain:68
  0030  JUMP_IF_FALSE +11 -> 0044                       ; chain:68
  0033  LOAD 2                                          ; chain:68
  0036  DEFINED                                         ; chain:68
  0037  NOT                                             ; chain:68
  0038  JUMP_IF_FALSE +3 -> 0044                        ; chain:68
  0041  MOVE 1                                          ; chain:69
  0043  RETURN                                          ; chain:69
  0044  PARAM 5                                         ; chain:70
  0047  JUMP_IF_FALSE +3 -> 0053                        ; chain:70
  0050  MOVE 0                                          ; chain:71
  0052  RETURN                                          ; chain:71
  0053  MOVE 3                                          ; chain:73
  0055  RETURN                                          ; chain:73
