; image of genome chain: 609 bytes, source hash d7b081b3
; 6 params, 6 slots (22 broadcast bits), 1 ports, 4 classes, 2 gradients, 0 relays, 0 messages, 8 functions, 124 code bytes

f0: ; value function, stack 1, queries nested 0
  0000  CURRENT 0                                       ; chain:25
  0002  LINKED 255                                      ; chain:25
  0004  RETURN_VALUE                                    ; chain:25

f1: ; value function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; chain:29
  0003  KEEP_IF_FALSE +4 -> 0010                        ; chain:29
  0006  NFIELD_CURRENT 0                                ; chain:29
  0009  DEFINED                                         ; chain:29
  0010  RETURN_VALUE                                    ; chain:29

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
  0022  JUMP_IF_FALSE +9 -> 0034                        ; chain:59
  0025  LOAD 5                                          ; chain:59
  0028  JUMP_IF_NE_SMALL +2 -> 0034 0                   ; chain:59
  0032  PORT_OPEN 1                                     ; chain:60
  0034  RETURN                                          ; chain:60

f7: ; body function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; chain:66
  0003  JUMP_IF_FALSE +3 -> 0009                        ; chain:66
  0006  MOVE 0                                          ; chain:67
  0008  RETURN                                          ; chain:67
  0009  QUERY count depth=0 classes=0xffffffff where=- value=-; chain:68
  0020  JUMP_IF_EQ_SMALL +13 -> 0037 0                  ; chain:68
  0024  PARAM 5                                         ; chain:68
  0027  JUMP_IF_FALSE +10 -> 0040                       ; chain:68
  0030  LOAD_DEFINED 2                                  ; chain:68
  0033  NOT                                             ; chain:68
  0034  JUMP_IF_FALSE +3 -> 0040                        ; chain:68
  0037  MOVE 1                                          ; chain:69
  0039  RETURN                                          ; chain:69
  0040  PARAM 5                                         ; chain:70
  0043  JUMP_IF_FALSE +3 -> 0049                        ; chain:70
  0046  MOVE 0                                          ; chain:71
  0048  RETURN                                          ; chain:71
  0049  MOVE 3                                          ; chain:73
  0051  RETURN                                          ; chain:73
