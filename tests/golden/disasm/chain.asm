; image of genome chain: 626 bytes, source hash d7b081b3
; 6 params, 6 slots (22 broadcast bits), 1 ports, 4 classes, 2 gradients, 0 relays, 0 messages, 8 functions, 141 code bytes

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
  0010  JUMP_IF_FALSE +5 -> 0018                        ; chain:57
  0013  PORT_CLOSE 1                                    ; chain:58
  0015  JUMP +20 -> 0038                                ; chain:58
  0018  LOAD 0                                          ; chain:59
  0021  PUSH_SMALL 0                                    ; chain:59
  0023  HGE                                             ; chain:59
  0024  KEEP_IF_FALSE +6 -> 0033                        ; chain:59
  0027  LOAD 5                                          ; chain:59
  0030  PUSH_SMALL 0                                    ; chain:59
  0032  EQ                                              ; chain:59
  0033  JUMP_IF_FALSE +2 -> 0038                        ; chain:59
  0036  PORT_OPEN 1                                     ; chain:60
  0038  RETURN                                          ; chain:60

f7: ; body function, stack 2, queries nested 0
  0000  LOAD 0                                          ; chain:66
  0003  DEFINED                                         ; chain:66
  0004  JUMP_IF_FALSE +5 -> 0012                        ; chain:66
  0007  MOVE 0                                          ; chain:67
  0009  JUMP +49 -> 0061                                ; chain:67
  0012  QUERY count depth=0 classes=0xffffffff where=- value=-; chain:68
  0023  PUSH_SMALL 0                                    ; chain:68
  0025  EQ                                              ; chain:68
  0026  KEEP_IF_TRUE +11 -> 0040                        ; chain:68
  0029  PARAM 5                                         ; chain:68
  0032  KEEP_IF_FALSE +5 -> 0040                        ; chain:68
  0035  LOAD 2                                          ; chain:68
  0038  DEFINED                                         ; chain:68
  0039  NOT                                             ; chain:68
  0040  JUMP_IF_FALSE +5 -> 0048                        ; chain:68
  0043  MOVE 1                                          ; chain:69
  0045  JUMP +13 -> 0061                                ; chain:69
  0048  PARAM 5                                         ; chain:70
  0051  JUMP_IF_FALSE +5 -> 0059                        ; chain:70
  0054  MOVE 0                                          ; chain:71
  0056  JUMP +2 -> 0061                                 ; chain:71
  0059  MOVE 3                                          ; chain:73
  0061  RETURN                                          ; chain:73
