; image of genome chain: 611 bytes, source hash d7b081b3
; 6 params, 6 slots (22 broadcast bits), 1 ports, 4 classes, 2 gradients, 0 relays, 0 messages, 8 functions, 126 code bytes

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
  0022  JUMP_IF_FALSE +10 -> 0035                       ; chain:59
  0025  LOAD 5                                          ; chain:59
  0028  EQ_SMALL 0                                      ; chain:59
  0030  JUMP_IF_FALSE +2 -> 0035                        ; chain:59
  0033  PORT_OPEN 1                                     ; chain:60
  0035  RETURN                                          ; chain:60

f7: ; body function, stack 1, queries nested 0
  0000  LOAD_DEFINED 0                                  ; chain:66
  0003  JUMP_IF_FALSE +3 -> 0009                        ; chain:66
  0006  MOVE 0                                          ; chain:67
  0008  RETURN                                          ; chain:67
  0009  QUERY count depth=0 classes=0xffffffff where=- value=-; chain:68
  0020  EQ_SMALL 0                                      ; chain:68
  0022  JUMP_IF_TRUE +13 -> 0038                        ; chain:68
  0025  PARAM 5                                         ; chain:68
  0028  JUMP_IF_FALSE +10 -> 0041                       ; chain:68
  0031  LOAD_DEFINED 2                                  ; chain:68
  0034  NOT                                             ; chain:68
  0035  JUMP_IF_FALSE +3 -> 0041                        ; chain:68
  0038  MOVE 1                                          ; chain:69
  0040  RETURN                                          ; chain:69
  0041  PARAM 5                                         ; chain:70
  0044  JUMP_IF_FALSE +3 -> 0050                        ; chain:70
  0047  MOVE 0                                          ; chain:71
  0049  RETURN                                          ; chain:71
  0050  MOVE 3                                          ; chain:73
  0052  RETURN                                          ; chain:73
