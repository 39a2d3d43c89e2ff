; image of genome chain: 655 bytes, source hash ed1a23d4
; 6 params, 6 slots (22 broadcast bits), 1 ports, 4 classes, 2 gradients, 0 relays, 0 messages, 9 functions, 147 code bytes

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

f7: ; value function, stack 1, queries nested 0
  0000  NFIELD_CURRENT 0                                ; chain:70
  0003  DEFINED                                         ; chain:70
  0004  RETURN_VALUE                                    ; chain:70

f8: ; body function, stack 1, queries nested 1
  0000  QUERY count depth=0 classes=0xffffffff where=- value=-; chain:66
  0011  JUMP_IF_NE_SMALL +3 -> 0018 0                   ; chain:66
  0015  MOVE 1                                          ; chain:67
  0017  RETURN                                          ; chain:67
  0018  LOAD_DEFINED 0                                  ; chain:68
  0021  JUMP_IF_FALSE +3 -> 0027                        ; chain:68
  0024  MOVE 0                                          ; chain:69
  0026  RETURN                                          ; chain:69
  0027  LOAD_DEFINED 2                                  ; chain:70
  0030  NOT                                             ; chain:70
  0031  JUMP_IF_FALSE +24 -> 0058                       ; chain:70
  0034  PARAM 5                                         ; chain:70
  0037  JUMP_IF_TRUE +15 -> 0055                        ; chain:70
  0040  QUERY exists depth=0 classes=0xffffffff where=f7 value=-; chain:70
  0051  NOT                                             ; chain:70
  0052  JUMP_IF_FALSE +3 -> 0058                        ; chain:70
  0055  MOVE 1                                          ; chain:71
  0057  RETURN                                          ; chain:71
  0058  PARAM 5                                         ; chain:75
  0061  JUMP_IF_FALSE +3 -> 0067                        ; chain:75
  0064  MOVE 0                                          ; chain:76
  0066  RETURN                                          ; chain:76
  0067  MOVE 3                                          ; chain:78
  0069  RETURN                                          ; chain:78
