// The genome AST: what the parser builds from the parse tree and the checker annotates.
#pragma once

#include "compiler/operators.h"
#include "support/source.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace devo::ast {

struct Identifier {
    std::string text;
    Location location;
};

// ---------------------------------------------------------------- types seen by the checker

enum class TypeKind {
    Error, // already reported; silences follow-on errors
    Int,   // bounded integer
    Real,  // fixed-point parameter value
    Bool,
    Enum,      // index into Genome::enums
    Hops,      // gradient value: 0..max or undefined
    PortState, // open / busy / closed
    Neighbour, // a current neighbour or nobody
    Phase,
};

struct Type {
    TypeKind kind = TypeKind::Error;
    int enum_index = -1;

    static Type of(TypeKind kind) { return {kind, -1}; }
    static Type enumeration(int index) { return {TypeKind::Enum, index}; }
    friend bool operator==(const Type&, const Type&) = default;
};

// ---------------------------------------------------------------- expressions

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

// BinaryOp: compiler/operators.h, the table of the binary operators.
enum class UnaryOp { Not, Negate };
enum class Quantifier { Exists, Count, Min, Max, ArgMin, ArgMax };
enum class PortEnd { In, Out };
enum class Keyword { Undefined, Nobody, Open, Busy, Closed };

struct IntLiteral {
    std::int64_t value; // literals beyond 32 bits are refused by the checker
};
struct RealLiteral {
    std::int64_t thousandths; // fixed point, 1/1000
};
struct BoolLiteral {
    bool value;
};
struct KeywordLiteral {
    Keyword keyword;
};
struct PhaseValue {};
struct Name {
    Identifier name;
};
struct Member { // n.x, n.dist
    Identifier subject;
    Identifier member;
};
struct PortStateRef { // X.in (own) or n.X.in (a neighbour's)
    std::optional<Identifier> subject;
    Identifier port;
    PortEnd end;
};
struct Call { // abs(e), min(a, b), defined(g), linked(n, X), ...
    Identifier callee;
    std::vector<ExprPtr> arguments;
};
struct MethodCall { // n.is_source(G)
    Identifier subject;
    Identifier method;
    std::vector<ExprPtr> arguments;
};
struct Query { // exists(n in attraction where n.x > 0), argmax(n where ... : n.S)
    Quantifier quantifier;
    Identifier binder;
    std::vector<Identifier> classes; // empty: every current neighbour
    ExprPtr filter;                  // may be null
    ExprPtr value;                   // may be null
};
struct Unary {
    UnaryOp op;
    ExprPtr operand;
};
struct Binary {
    BinaryOp op;
    ExprPtr left;
    ExprPtr right;
};
struct IsClass { // n is repulsion
    ExprPtr subject;
    Identifier class_name;
};

struct Expr {
    Location location;
    std::variant<IntLiteral, RealLiteral, BoolLiteral, KeywordLiteral, PhaseValue, Name, Member,
                 PortStateRef, Call, MethodCall, Query, Unary, Binary, IsClass>
        node;
    Type type; // set by the checker
};

// ---------------------------------------------------------------- statements

struct Stmt;
using Block = std::vector<Stmt>;

struct Let {
    Identifier name;
    ExprPtr value;
};
struct IfBranch {
    ExprPtr condition;
    Block body;
};
struct If {
    std::vector<IfBranch> branches; // if, else if, ...
    std::optional<Block> otherwise;
};
struct Assign {
    Identifier target;
    ExprPtr value;
};
struct SetPort {
    bool open; // open or close
    Identifier port;
    PortEnd end;
};
struct SetSource {
    bool become; // become or stop
    Identifier gradient;
};
struct Handover {
    Identifier gradient;
    ExprPtr target;
};
struct Send {
    Identifier message;
    std::vector<ExprPtr> arguments;
    ExprPtr target;
};
struct Broadcast {
    Identifier message;
    std::vector<ExprPtr> arguments;
    std::vector<Identifier> classes; // empty: every neighbour in a class with messages
};
struct Move {
    Identifier motion;
};

struct Stmt {
    Location location;
    std::variant<Let, If, Assign, SetPort, SetSource, Handover, Send, Broadcast, Move> node;
};

// ---------------------------------------------------------------- declarations

struct TypeSpec {
    enum class Kind { Int, Real, Bool, Named } kind;
    Location location;
    ExprPtr low;     // Int, Real
    ExprPtr high;    // Int, Real
    Identifier name; // Named
};

struct Param {
    Identifier name;
    TypeSpec type;
    ExprPtr value;
};
struct Enum {
    Identifier name;
    std::vector<Identifier> members;
};
struct State {
    Identifier name;
    TypeSpec type;
    ExprPtr init; // may be null
    bool broadcast;
};
struct Relay {
    Identifier name;
    TypeSpec type;
    ExprPtr init; // may be null
    std::vector<Identifier> classes;
    bool by_max;
};
struct Def {
    Identifier name;
    ExprPtr value;
};
struct Port {
    Identifier name;
    ExprPtr capacity; // may be null: 1
};
struct Gradient {
    Identifier name;
    std::optional<Identifier> link_port; // over link P
    std::vector<Identifier> classes;     // over C, D
    ExprPtr filter;                      // may be null
    ExprPtr limit;                       // may be null: 254
};
struct Spring {
    Location location;
    ExprPtr stiffness; // both null: spring off
    ExprPtr length;
};
struct NeighbourClass {
    Identifier name;
    Identifier binder;
    ExprPtr condition;
    std::vector<Spring> springs;    // exactly one is valid
    std::vector<Location> messages; // at most one is valid
};
struct Field {
    Identifier name;
    TypeSpec type;
};
struct Message {
    Identifier name;
    std::vector<Field> fields;
};
struct Init {
    Location location;
    std::optional<Identifier> role; // none: every agent
    Block body;
};
struct Rule {
    Identifier name;
    std::optional<Identifier> phase;
    Block body;
};
struct Handler {
    Location location;
    Identifier message;
    std::vector<Identifier> parameters;
    std::optional<Identifier> sender;
    std::optional<Identifier> phase;
    Block body;
};
struct Enter {
    Location location;
    Identifier phase;
    Block body;
};

// Declarations grouped by kind, each list in source order (class order is class priority).
struct Genome {
    Identifier name;
    std::vector<Param> params;
    std::vector<Enum> enums;
    std::vector<State> states;
    std::vector<Relay> relays;
    std::vector<Def> defs;
    std::vector<Port> ports;
    std::vector<Gradient> gradients;
    std::vector<NeighbourClass> classes;
    std::vector<Message> messages;
    std::vector<Identifier> phases;
    std::vector<Identifier> roles;
    std::vector<Init> inits;
    std::vector<Rule> rules;
    std::vector<Handler> handlers;
    std::vector<Enter> enters;
};

} // namespace devo::ast
