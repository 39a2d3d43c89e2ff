// The devo genome language: the rules every robot of a swarm runs (see docs/language.md).
grammar Genome;

// ---------------------------------------------------------------- file structure

genomeFile : genomeHeader declaration* EOF ;

genomeHeader : 'genome' name=IDENT ';' ;

declaration
    : paramDecl
    | enumDecl
    | stateDecl
    | relayDecl
    | defDecl
    | portDecl
    | gradientDecl
    | classDecl
    | messageDecl
    | phaseDecl
    | roleDecl
    | initBlock
    | ruleDecl
    | handlerDecl
    | enterDecl
    ;

// param x_N : int in 2..64 = 5;     param k_att : real in 0.0..10.0 = 1.0;
paramDecl : 'param' name=IDENT ':' typeSpec '=' value=expr ';' ;

// enum Region { none, north, south }
enumDecl : 'enum' name=IDENT '{' IDENT (',' IDENT)* ','? '}' ;

// broadcast state kind : Region = none;      state recruited : bool = false;
stateDecl : visibility=('broadcast' | 'private')? 'state' name=IDENT ':' typeSpec ('=' init=expr)? ';' ;

// relay QS_N : int in 0..64 = 0 over attraction by max;
relayDecl : 'relay' name=IDENT ':' typeSpec ('=' init=expr)? 'over' classList 'by' combine=('max' | 'min') ';' ;

// def in_structure = defined(x_g) or defined(y_g);
defDecl : 'def' name=IDENT '=' value=expr ';' ;

// port X capacity 1;
portDecl : 'port' name=IDENT ('capacity' capacity=expr)? ';' ;

// gradient N over attraction where region == n.region max 63;    gradient x_g over link X;
gradientDecl
    : 'gradient' name=IDENT 'over' medium ('where' filter=expr)? ('max' limit=expr)? ';'
    ;

medium
    : 'link' port=IDENT        # linkMedium
    | classList                # classMedium
    ;

classList : IDENT (',' IDENT)* ;

// class attraction(n) when super == n.super { spring k_att, L_att; messages; }
classDecl
    : 'class' name=IDENT '(' binder=IDENT ')' 'when' condition=expr '{' classItem* '}'
    ;

classItem
    : 'spring' stiffness=expr ',' length=expr ';'   # springItem
    | 'spring' 'off' ';'                              # noSpringItem
    | 'messages' ';'                                  # messagesItem
    ;

// message recruit(region: Region, quorum: int in 0..64);
messageDecl : 'message' name=IDENT '(' (field (',' field)*)? ')' ';' ;

field : name=IDENT ':' typeSpec ;

// phase body, limbs;   (the first phase is the initial one)
phaseDecl : 'phase' IDENT (',' IDENT)* ';' ;

// role seed, free;
roleDecl : 'role' IDENT (',' IDENT)* ';' ;

// init { ... }   runs once for every agent;   init seed { ... } then runs for agents of role seed
initBlock : 'init' role=IDENT? block ;

// rule grow { ... }    rule recruit in limbs { ... }
ruleDecl : 'rule' name=IDENT ('in' phase=IDENT)? block ;

// on recruit(region, quorum) from sender { ... }
handlerDecl
    : 'on' message=IDENT '(' (IDENT (',' IDENT)*)? ')' ('from' sender=IDENT)? ('in' phase=IDENT)? block
    ;

// on enter limbs { ... }
enterDecl : 'on' 'enter' phase=IDENT block ;

// ---------------------------------------------------------------- types

typeSpec
    : 'int' 'in' low=expr '..' high=expr     # intType
    | 'real' 'in' low=expr '..' high=expr    # realType
    | 'bool'                                 # boolType
    | IDENT                                  # enumType
    ;

// ---------------------------------------------------------------- statements

block : '{' statement* '}' ;

statement
    : 'let' name=IDENT '=' value=expr ';'                                   # letStatement
    | 'if' expr block ('else' 'if' expr block)* ('else' elseBlock=block)?  # ifStatement
    | target=IDENT '=' value=expr ';'                                       # assignStatement
    | 'open' portEnd ';'                                                    # openStatement
    | 'close' portEnd ';'                                                   # closeStatement
    | 'become' 'source' gradient=IDENT ';'                                  # becomeSourceStatement
    | 'stop' 'source' gradient=IDENT ';'                                    # stopSourceStatement
    | 'handover' gradient=IDENT 'to' target=expr ';'                        # handoverStatement
    | 'send' message=IDENT '(' arguments? ')' 'to' target=expr ';'          # sendStatement
    | 'broadcast' message=IDENT '(' arguments? ')' ('over' classList)? ';' # broadcastStatement
    | 'move' motion=(IDENT | 'stop' | 'spring') ';'                                               # moveStatement
    ;

portEnd : port=IDENT '.' end=('in' | 'out') ;

arguments : expr (',' expr)* ;

// ---------------------------------------------------------------- expressions
// ANTLR gives the earlier alternative the tighter binding. From tightest to loosest: postfix
// and primaries, unary -, * / %, + -, is, comparisons, not, and, or.

expr
    : primary                                                              # primaryExpr
    | op='-' operand=expr                                                  # negateExpr
    | left=expr op=('*' | '/' | '%') right=expr                            # mulExpr
    | left=expr op=('+' | '-') right=expr                                  # addExpr
    | subject=expr 'is' className=IDENT                                    # isExpr
    | left=expr op=('==' | '!=' | '<' | '<=' | '>' | '>=') right=expr      # compareExpr
    | op='not' operand=expr                                                # notExpr
    | left=expr op='and' right=expr                                        # andExpr
    | left=expr op='or' right=expr                                         # orExpr
    ;

primary
    : quantifier=('exists' | 'count' | 'min' | 'max' | 'argmin' | 'argmax')
        '(' binder=IDENT ('in' classList)? ('where' filter=expr)? (':' value=expr)? ')'   # queryPrimary
    | callee=(IDENT | 'min' | 'max') '(' arguments? ')'                                   # callPrimary
    | subject=IDENT '.' method=IDENT '(' arguments? ')'                                  # methodPrimary
    | subject=IDENT '.' port=IDENT '.' end=('in' | 'out')                                # portStatePrimary
    | subject=IDENT '.' member=IDENT                                                     # memberPrimary
    | port=IDENT '.' end=('in' | 'out')                                                  # ownPortPrimary
    | INT                                                                                # intPrimary
    | REAL                                                                               # realPrimary
    | value=('true' | 'false')                                                           # boolPrimary
    | value=('undefined' | 'nobody' | 'open' | 'busy' | 'closed')                        # keywordPrimary
    | 'phase'                                                                            # phasePrimary
    | IDENT                                                                              # namePrimary
    | '(' expr ')'                                                                       # parenPrimary
    ;

// ---------------------------------------------------------------- tokens

INT  : [0-9]+ ;
REAL : [0-9]+ '.' [0-9]+ ;
IDENT : [a-zA-Z_] [a-zA-Z_0-9]* ;

LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
WS : [ \t\r\n]+ -> skip ;

// Anything else is reported by the front end as a stray character.
STRAY : . ;
