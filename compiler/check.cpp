// Name resolution, type checking, range checks and warnings over a parsed genome.
#include "compiler/check.h"

#include "support/suggest.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <set>

namespace devo {

std::string_view symbol_kind_name(SymbolKind kind) {
    switch (kind) {
    case SymbolKind::Param:
        return "parameter";
    case SymbolKind::EnumType:
        return "enum";
    case SymbolKind::EnumMember:
        return "enum member";
    case SymbolKind::State:
        return "state";
    case SymbolKind::Relay:
        return "relay";
    case SymbolKind::Def:
        return "def";
    case SymbolKind::Port:
        return "port";
    case SymbolKind::Gradient:
        return "gradient";
    case SymbolKind::Class:
        return "class";
    case SymbolKind::Message:
        return "message";
    case SymbolKind::Phase:
        return "phase";
    case SymbolKind::Role:
        return "role";
    }
    return "name";
}

namespace {

using ast::Type;
using ast::TypeKind;

constexpr std::int64_t int32_min = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t int32_max = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t neighbour_capacity_bound = 255; // count() is at most this
constexpr std::int64_t default_gradient_limit = 254;
constexpr std::int64_t largest_gradient_limit = 32767;
constexpr int largest_port_capacity = 8;

const std::vector<std::string> motion_names = {"springs", "search", "random_walk", "explore",
                                               "halt"};
const std::vector<std::string> function_names = {"abs",        "min",       "max",    "defined",
                                                 "defined_or", "is_source", "linked", "random"};

enum class Truth { Unknown, True, False };

Truth negate(Truth t) {
    return t == Truth::True ? Truth::False : t == Truth::False ? Truth::True : Truth::Unknown;
}

// What the checker knows of an expression besides its type.
struct Info {
    Type type;
    Range range{int32_min, int32_max}; // Int, Hops, Real (thousandths)
    Truth truth = Truth::Unknown;      // Bool
    bool constant = false;             // literal-only: known when the genome is compiled
    bool agent_dependent = false;      // reads agent state, neighbours or randomness
    bool neighbour_readable = true;    // could be evaluated from a neighbour's broadcast
    bool queries = false;              // queries neighbours or tests classes (not per-neighbour)

    static Info error() { return {}; }
    static Info of(Type type) { return {type}; }
    bool ok() const { return type.kind != TypeKind::Error; }
    bool is(TypeKind kind) const { return type.kind == kind; }
    bool known_value() const { return constant && range.low == range.high; }
};

// Merges what an operand contributes to the knowledge of an expression built from it.
void merge_flags(Info& into, const Info& from) {
    into.agent_dependent = into.agent_dependent || from.agent_dependent;
    into.neighbour_readable = into.neighbour_readable && from.neighbour_readable;
    into.queries = into.queries || from.queries;
}

Range clamp_to_int32(std::int64_t low, std::int64_t high) {
    if (low < int32_min || high > int32_max) {
        return {int32_min, int32_max};
    }
    return {low, high};
}

std::string with_article(std::string_view noun) {
    bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
    return fmt::format("{} {}", vowel ? "an" : "a", noun);
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        out += (i == 0 ? "" : ", ") + names[i];
    }
    return out;
}

class Checker {
  public:
    Checker(ast::Genome& genome, Diagnostics& diagnostics) : g_(genome), d_(diagnostics) {}

    CheckedGenome run();

  private:
    // ---- names
    struct Local {
        std::string name;
        Info info; // type Neighbour for neighbour bindings
        Location location;
        bool shadows_global = false; // already reported; assignments go to the global
    };
    struct Context {
        bool class_condition = false; // inside a class condition or gradient filter
        std::string where;            // what is being checked, for messages
    };

    void declare(const ast::Identifier& name, SymbolKind kind, int index, int member = -1);
    void declare_all();
    const Symbol* global(const std::string& name) const;
    const Local* local(const std::string& name) const;
    std::vector<std::string> names_for_did_you_mean() const;
    void unknown_name(const ast::Identifier& name, std::string_view what);
    const Symbol* expect(const ast::Identifier& name, SymbolKind kind);
    bool bind_local(const ast::Identifier& name, Info info);

    // ---- declarations
    std::optional<std::int64_t> constant_int(const ast::ExprPtr& e, const char* what);
    std::optional<std::int64_t> constant_real(const ast::ExprPtr& e, const char* what);
    Info resolve_type(const ast::TypeSpec& spec, bool allow_real, Range& range);
    Range range_of(const Info& type_info, const Range& declared) const;
    void check_initial(const ast::ExprPtr& init, const Info& type, const Range& range,
                       const ast::Identifier& name);
    void declare_types();
    void check_params();
    void check_states();
    void check_relays();
    void check_ports();
    void check_gradient_limits();
    void check_gradients();
    void check_classes();
    void check_messages();
    void check_defs();
    void check_bodies();
    void warn_unused();

    // ---- statements
    void block(ast::Block& body);
    void statement(ast::Stmt& s);
    void if_statement(ast::If& s);
    void assign(ast::Assign& s);
    void message_arguments(const ast::Identifier& message, std::vector<ast::ExprPtr>& args);
    void expect_neighbour(ast::ExprPtr& e, const char* role);
    void expect_classes(const std::vector<ast::Identifier>& classes);

    // ---- expressions
    Info expr(ast::ExprPtr& e);
    Info expr_node(ast::Expr& e);
    Info condition(ast::ExprPtr& e, const char* what);
    Info name(const ast::Identifier& id);
    Info global_value(const Symbol& symbol, const ast::Identifier& id);
    Info def_value(int index, const ast::Identifier& use);
    Info member(ast::Member& m);
    Info port_state(ast::PortStateRef& p);
    Info call(ast::Call& c, Location at);
    Info method(ast::MethodCall& m, Location at);
    Info query(ast::Query& q, Location at);
    Info unary(ast::Unary& u, Location at);
    Info binary(ast::Binary& b, Location at);
    Info compare(ast::BinaryOp op, const Info& left, const Info& right, Location at);
    Info arithmetic(ast::BinaryOp op, const Info& left, const Info& right, Location at);
    Info is_class(ast::IsClass& c);
    Info gradient_argument(ast::ExprPtr& e, const char* function);
    bool assignable(const Info& value, const Info& target, const Range& range, Location at,
                    std::string_view what);
    std::string type_name(const Type& type) const;
    std::string a(const Type& type) const;
    void mark_read(const std::string& name) { read_.insert(name); }

    ast::Genome& g_;
    Diagnostics& d_;
    CheckedGenome out_;
    std::vector<Local> locals_;
    Context context_;
    std::set<std::string> read_;
    std::set<std::string> sent_;
    std::set<std::string> handled_;
    std::vector<Info> param_info_;
    std::vector<Info> state_info_;
    std::vector<Info> relay_info_;
    std::vector<Info> def_info_;
    std::vector<int> def_state_; // 0 unchecked, 1 in progress, 2 done
    std::vector<int> def_stack_; // defs being checked, outermost first
    std::vector<std::vector<Info>> field_info_;
    std::vector<std::vector<Range>> field_ranges_;
};

// ---------------------------------------------------------------- names

void Checker::declare(const ast::Identifier& name, SymbolKind kind, int index, int member) {
    auto [it, inserted] =
        out_.symbols.emplace(name.text, Symbol{kind, index, member, name.location});
    if (!inserted) {
        d_.error(name.location, "duplicate-name", "'{}' is already declared as {} at line {}",
                 name.text, with_article(symbol_kind_name(it->second.kind)),
                 it->second.location.line);
    }
}

void Checker::declare_all() {
    auto each = [&](auto& list, SymbolKind kind) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            declare(list[i].name, kind, static_cast<int>(i));
        }
    };
    each(g_.params, SymbolKind::Param);
    each(g_.enums, SymbolKind::EnumType);
    for (std::size_t e = 0; e < g_.enums.size(); ++e) {
        for (std::size_t m = 0; m < g_.enums[e].members.size(); ++m) {
            declare(g_.enums[e].members[m], SymbolKind::EnumMember, static_cast<int>(e),
                    static_cast<int>(m));
        }
    }
    each(g_.states, SymbolKind::State);
    each(g_.relays, SymbolKind::Relay);
    each(g_.defs, SymbolKind::Def);
    each(g_.ports, SymbolKind::Port);
    each(g_.gradients, SymbolKind::Gradient);
    each(g_.classes, SymbolKind::Class);
    each(g_.messages, SymbolKind::Message);
    for (std::size_t i = 0; i < g_.phases.size(); ++i) {
        declare(g_.phases[i], SymbolKind::Phase, static_cast<int>(i));
    }
    for (std::size_t i = 0; i < g_.roles.size(); ++i) {
        declare(g_.roles[i], SymbolKind::Role, static_cast<int>(i));
    }
}

const Symbol* Checker::global(const std::string& name) const {
    auto it = out_.symbols.find(name);
    return it == out_.symbols.end() ? nullptr : &it->second;
}

const Checker::Local* Checker::local(const std::string& name) const {
    for (auto it = locals_.rbegin(); it != locals_.rend(); ++it) {
        if (it->name == name) {
            return &*it;
        }
    }
    return nullptr;
}

std::vector<std::string> Checker::names_for_did_you_mean() const {
    std::vector<std::string> names;
    for (const auto& [name, symbol] : out_.symbols) {
        names.push_back(name);
    }
    for (const Local& l : locals_) {
        names.push_back(l.name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

void Checker::unknown_name(const ast::Identifier& name, std::string_view what) {
    d_.error(name.location, "unknown-name", "unknown {} '{}'{}", what, name.text,
             did_you_mean(name.text, names_for_did_you_mean()));
}

// Resolves a name that must be of one kind; reports a missing or wrong one.
const Symbol* Checker::expect(const ast::Identifier& name, SymbolKind kind) {
    const Symbol* symbol = global(name.text);
    if (!symbol) {
        std::vector<std::string> same_kind;
        for (const auto& [text, s] : out_.symbols) {
            if (s.kind == kind) {
                same_kind.push_back(text);
            }
        }
        std::sort(same_kind.begin(), same_kind.end());
        d_.error(name.location, "unknown-name", "unknown {} '{}'{}", symbol_kind_name(kind),
                 name.text, did_you_mean(name.text, same_kind));
        return nullptr;
    }
    if (symbol->kind != kind) {
        d_.error(name.location, "wrong-kind", "'{}' is {}, not {}", name.text,
                 with_article(symbol_kind_name(symbol->kind)),
                 with_article(symbol_kind_name(kind)));
        return nullptr;
    }
    return symbol;
}

bool Checker::bind_local(const ast::Identifier& name, Info info) {
    if (const Symbol* symbol = global(name.text)) {
        d_.error(name.location, "shadowed-name",
                 "'{}' already names {} (line {}); choose "
                 "another name",
                 name.text, with_article(symbol_kind_name(symbol->kind)), symbol->location.line);
        // Bound anyway, so that its uses do not cascade; assignments still reach the global.
        locals_.push_back({name.text, info, name.location, true});
        return false;
    }
    if (const Local* other = local(name.text)) {
        d_.error(name.location, "shadowed-name", "'{}' is already bound at line {}", name.text,
                 other->location.line);
        return false; // the first binding stays
    }
    locals_.push_back({name.text, info, name.location});
    return true;
}

// ---------------------------------------------------------------- declarations

// Where an expression starts in the text (a binary operator's node sits at the operator).
Location start_of(const ast::Expr& e) {
    if (auto* b = std::get_if<ast::Binary>(&e.node)) {
        return start_of(*b->left);
    }
    if (auto* c = std::get_if<ast::IsClass>(&e.node)) {
        return start_of(*c->subject);
    }
    return e.location;
}

// The type's name with its article: "an int", "a bool".
std::string Checker::a(const Type& type) const {
    return with_article(type_name(type));
}

std::string Checker::type_name(const Type& type) const {
    switch (type.kind) {
    case TypeKind::Error:
        return "<error>";
    case TypeKind::Int:
        return "int";
    case TypeKind::Real:
        return "real";
    case TypeKind::Bool:
        return "bool";
    case TypeKind::Enum:
        return type.enum_index >= 0 ? g_.enums[type.enum_index].name.text : "enum";
    case TypeKind::Hops:
        return "gradient value";
    case TypeKind::PortState:
        return "port state";
    case TypeKind::Neighbour:
        return "neighbour";
    case TypeKind::Phase:
        return "phase";
    }
    return "?";
}

// A compile-time integer: literals and negation only, within 32 bits.
std::optional<std::int64_t> Checker::constant_int(const ast::ExprPtr& e, const char* what) {
    const ast::Expr* x = e.get();
    bool negative = false;
    while (auto* u = std::get_if<ast::Unary>(&x->node)) {
        if (u->op != ast::UnaryOp::Negate) {
            break;
        }
        negative = !negative;
        x = u->operand.get();
    }
    if (auto* literal = std::get_if<ast::IntLiteral>(&x->node)) {
        std::int64_t value = negative ? -literal->value : literal->value;
        if (value < int32_min || value > int32_max) {
            d_.error(e->location, "literal-too-large", "{} {} does not fit in 32 bits", what,
                     value);
            return std::nullopt;
        }
        return value;
    }
    d_.error(e->location, "not-constant", "{} must be an integer literal", what);
    return std::nullopt;
}

// A compile-time real in thousandths: a real or integer literal, possibly negated.
std::optional<std::int64_t> Checker::constant_real(const ast::ExprPtr& e, const char* what) {
    const ast::Expr* x = e.get();
    bool negative = false;
    if (auto* u = std::get_if<ast::Unary>(&x->node); u && u->op == ast::UnaryOp::Negate) {
        negative = true;
        x = u->operand.get();
    }
    std::optional<std::int64_t> value;
    if (auto* real = std::get_if<ast::RealLiteral>(&x->node)) {
        value = real->thousandths;
    } else if (auto* integer = std::get_if<ast::IntLiteral>(&x->node)) {
        value = integer->value <= int32_max ? integer->value * 1000 : int32_max * 1000LL;
    }
    if (!value) {
        d_.error(e->location, "not-constant", "{} must be a number literal", what);
        return std::nullopt;
    }
    if (*value > int32_max * 1000LL) {
        d_.error(e->location, "literal-too-large", "{} is too large", what);
        return std::nullopt;
    }
    return negative ? -*value : *value;
}

// Resolves a declared type; `range` receives its value range (0..1 for bool, members for enum).
Info Checker::resolve_type(const ast::TypeSpec& spec, bool allow_real, Range& range) {
    using Kind = ast::TypeSpec::Kind;
    switch (spec.kind) {
    case Kind::Int:
    case Kind::Real: {
        bool real = spec.kind == Kind::Real;
        if (real && !allow_real) {
            d_.error(spec.location, "real-not-allowed",
                     "only parameters may be real; agent values are integers");
            return Info::error();
        }
        auto low = real ? constant_real(spec.low, "a range bound")
                        : constant_int(spec.low, "a range bound");
        auto high = real ? constant_real(spec.high, "a range bound")
                         : constant_int(spec.high, "a range bound");
        if (!low || !high) {
            return Info::error();
        }
        if (*low > *high) {
            d_.error(spec.location, "empty-range", "empty range: the low bound is above the high");
            return Info::error();
        }
        range = {*low, *high};
        Info info = Info::of(Type::of(real ? TypeKind::Real : TypeKind::Int));
        info.range = range;
        return info;
    }
    case Kind::Bool:
        range = {0, 1};
        return Info::of(Type::of(TypeKind::Bool));
    case Kind::Named: {
        const Symbol* symbol = expect(spec.name, SymbolKind::EnumType);
        if (!symbol) {
            return Info::error();
        }
        range = {0, static_cast<std::int64_t>(g_.enums[symbol->index].members.size()) - 1};
        return Info::of(Type::enumeration(symbol->index));
    }
    }
    return Info::error();
}

void Checker::check_initial(const ast::ExprPtr& init, const Info& type, const Range& range,
                            const ast::Identifier& name) {
    if (!init || !type.ok()) {
        return;
    }
    Info value = expr(const_cast<ast::ExprPtr&>(init));
    if (!value.ok()) {
        return;
    }
    if (!value.constant) {
        d_.error(init->location, "not-constant",
                 "the initial value of '{}' must be a literal or an enum member", name.text);
        return;
    }
    assignable(value, type, range, init->location, fmt::format("'{}'", name.text));
}

// The declared types and ranges of every parameter, state and relay, before any initial value
// is checked: an initial value may name any of them, wherever it is declared (and is then
// refused as not constant).
void Checker::declare_types() {
    for (auto& p : g_.params) {
        Range range{0, 0};
        Info type = resolve_type(p.type, true, range);
        out_.param_ranges.push_back(range);
        type.range = range;
        type.constant = false; // overridable by experiments: known only at set-up
        param_info_.push_back(type);
    }
    for (auto& s : g_.states) {
        Range range{0, 0};
        Info type = resolve_type(s.type, false, range);
        out_.state_ranges.push_back(range);
        type.range = range;
        state_info_.push_back(type);
    }
    for (auto& r : g_.relays) {
        Range range{0, 0};
        Info type = resolve_type(r.type, false, range);
        if (type.ok() && !type.is(TypeKind::Int)) {
            d_.error(r.type.location, "relay-type", "a relay carries an int, not {}", a(type.type));
            type = Info::error();
        }
        type.range = range;
        out_.relay_ranges.push_back(range);
        relay_info_.push_back(type);
    }
}

void Checker::check_params() {
    for (std::size_t i = 0; i < g_.params.size(); ++i) {
        auto& p = g_.params[i];
        const Range& range = out_.param_ranges[i];
        const Info& type = param_info_[i];
        if (!type.ok()) {
            continue;
        }
        if (type.is(TypeKind::Real)) {
            auto value = constant_real(p.value, "a real parameter's default");
            p.value->type = Type::of(TypeKind::Real);
            if (value && (*value < range.low || *value > range.high)) {
                d_.error(p.value->location, "out-of-range",
                         "default {:.3f} of '{}' is outside its range {:.3f}..{:.3f}",
                         *value / 1000.0, p.name.text, range.low / 1000.0, range.high / 1000.0);
            }
            continue;
        }
        check_initial(p.value, type, range, p.name);
    }
}

void Checker::check_states() {
    for (std::size_t i = 0; i < g_.states.size(); ++i) {
        check_initial(g_.states[i].init, state_info_[i], out_.state_ranges[i], g_.states[i].name);
    }
}

void Checker::check_relays() {
    for (std::size_t i = 0; i < g_.relays.size(); ++i) {
        check_initial(g_.relays[i].init, relay_info_[i], out_.relay_ranges[i], g_.relays[i].name);
        expect_classes(g_.relays[i].classes);
    }
}

void Checker::check_ports() {
    for (auto& p : g_.ports) {
        int capacity = 1;
        if (p.capacity) {
            auto value = constant_int(p.capacity, "a port capacity");
            if (value && (*value < 1 || *value > largest_port_capacity)) {
                d_.error(p.capacity->location, "out-of-range", "port capacity {} is outside 1..{}",
                         *value, largest_port_capacity);
            } else if (value) {
                capacity = static_cast<int>(*value);
            }
        }
        out_.port_capacities.push_back(capacity);
    }
}

void Checker::expect_classes(const std::vector<ast::Identifier>& classes) {
    std::set<std::string> seen;
    for (const auto& c : classes) {
        if (expect(c, SymbolKind::Class) && !seen.insert(c.text).second) {
            d_.warning(c.location, "repeated-class", "class '{}' is listed twice", c.text);
        }
    }
}

void Checker::check_gradient_limits() {
    for (auto& gradient : g_.gradients) {
        std::int64_t limit = default_gradient_limit;
        if (gradient.limit) {
            auto value = constant_int(gradient.limit, "a gradient's max");
            if (value && (*value < 1 || *value > largest_gradient_limit)) {
                d_.error(gradient.limit->location, "out-of-range",
                         "gradient max {} is outside 1..{}", *value, largest_gradient_limit);
            } else if (value) {
                limit = *value;
            }
        }
        out_.gradient_limits.push_back(limit);
    }
}

void Checker::check_gradients() {
    for (auto& gradient : g_.gradients) {
        if (gradient.link_port) {
            expect(*gradient.link_port, SymbolKind::Port);
        } else {
            expect_classes(gradient.classes);
        }
        if (gradient.filter) {
            if (gradient.link_port) {
                d_.error(gradient.filter->location, "filter-on-link",
                         "a gradient over links flows over every link of its port; "
                         "'where' applies to gradients over classes");
                continue;
            }
            std::size_t mark = locals_.size();
            Info neighbour = Info::of(Type::of(TypeKind::Neighbour));
            if (const Symbol* clash = global("n")) {
                d_.error(gradient.filter->location, "shadowed-name",
                         "a gradient's 'where' names the neighbour 'n', but 'n' is already {} "
                         "(line {}); rename it",
                         with_article(symbol_kind_name(clash->kind)), clash->location.line);
            }
            locals_.push_back({"n", neighbour, gradient.name.location});
            context_ = {true, "a gradient's 'where'"};
            condition(gradient.filter, "a gradient's 'where'");
            context_ = {};
            locals_.resize(mark);
        }
    }
}

void Checker::check_classes() {
    bool earlier_matches_all = false;
    std::string catch_all;
    for (auto& c : g_.classes) {
        if (earlier_matches_all) {
            d_.warning(c.name.location, "unreachable-class",
                       "class '{}' can never match: class '{}' before it matches every "
                       "neighbour",
                       c.name.text, catch_all);
        }
        std::size_t mark = locals_.size();
        bind_local(c.binder, Info::of(Type::of(TypeKind::Neighbour)));
        context_ = {true, "a class condition"};
        Info condition_info = condition(c.condition, "a class condition");
        context_ = {};
        locals_.resize(mark);
        if (condition_info.truth == Truth::False) {
            d_.warning(c.condition->location, "unreachable-class",
                       "class '{}' can never match: its condition is always false", c.name.text);
        }
        if (condition_info.truth == Truth::True && !earlier_matches_all) {
            earlier_matches_all = true;
            catch_all = c.name.text;
        }
        if (c.springs.empty()) {
            d_.error(c.name.location, "missing-spring",
                     "class '{}' needs a spring clause: 'spring K, L;' or 'spring off;'",
                     c.name.text);
        }
        for (std::size_t i = 1; i < c.springs.size(); ++i) {
            d_.error(c.springs[i].location, "duplicate-spring",
                     "class '{}' has a second spring clause", c.name.text);
        }
        for (std::size_t i = 1; i < c.messages.size(); ++i) {
            d_.error(c.messages[i], "duplicate-messages", "'messages' is repeated in class '{}'",
                     c.name.text);
        }
        for (auto& spring : c.springs) {
            for (ast::ExprPtr* part : {&spring.stiffness, &spring.length}) {
                if (!*part) {
                    continue;
                }
                Info value = expr(*part);
                if (!value.ok()) {
                    continue;
                }
                const ast::Expr* literal = part->get();
                if (auto* u = std::get_if<ast::Unary>(&literal->node);
                    u && u->op == ast::UnaryOp::Negate) {
                    literal = u->operand.get();
                }
                bool plain = std::holds_alternative<ast::Name>((*part)->node) ||
                             std::holds_alternative<ast::RealLiteral>(literal->node) ||
                             std::holds_alternative<ast::IntLiteral>(literal->node);
                if (!value.is(TypeKind::Real) && !value.is(TypeKind::Int)) {
                    d_.error((*part)->location, "type-mismatch",
                             "a spring constant is a number, not {}", a(value.type));
                } else if (value.agent_dependent || !plain) {
                    d_.error((*part)->location, "not-constant",
                             "spring constants must be parameters or literals");
                } else if (value.range.high < 0) {
                    d_.error((*part)->location, "out-of-range",
                             "a spring constant cannot be negative");
                }
            }
        }
    }
}

void Checker::check_messages() {
    for (auto& m : g_.messages) {
        std::vector<Info> infos;
        std::vector<Range> ranges;
        std::set<std::string> names;
        for (auto& f : m.fields) {
            if (!names.insert(f.name.text).second) {
                d_.error(f.name.location, "duplicate-name",
                         "field '{}' is repeated in message '{}'", f.name.text, m.name.text);
            }
            Range range{0, 0};
            Info type = resolve_type(f.type, false, range);
            type.range = range;
            infos.push_back(type);
            ranges.push_back(range);
        }
        field_info_.push_back(std::move(infos));
        field_ranges_.push_back(std::move(ranges));
    }
}

void Checker::check_defs() {
    for (std::size_t i = 0; i < g_.defs.size(); ++i) {
        def_value(static_cast<int>(i), g_.defs[i].name);
    }
}

// Checks def `index` once (memoized); `use` is where it is referred to, for a cycle report.
Info Checker::def_value(int index, const ast::Identifier& use) {
    int& state = def_state_[index];
    if (state == 1) {
        std::string cycle;
        auto start = std::find(def_stack_.begin(), def_stack_.end(), index);
        for (auto it = start; it != def_stack_.end(); ++it) {
            cycle += g_.defs[*it].name.text + " -> ";
        }
        d_.error(use.location, "recursive-def", "def '{}' is defined in terms of itself ({}{})",
                 use.text, cycle, use.text);
        return Info::error();
    }
    if (state == 0) {
        state = 1;
        def_stack_.push_back(index);
        std::vector<Local> saved;
        saved.swap(locals_); // a def sees globals only
        Context saved_context = context_;
        context_ = {};
        def_info_[index] = expr(g_.defs[index].value);
        context_ = saved_context;
        locals_.swap(saved);
        def_stack_.pop_back();
        state = 2;
    }
    return def_info_[index];
}

// ---------------------------------------------------------------- bodies

void Checker::check_bodies() {
    std::set<std::string> init_roles;
    bool common_init = false;
    for (auto& init : g_.inits) {
        if (init.role) {
            if (expect(*init.role, SymbolKind::Role) &&
                !init_roles.insert(init.role->text).second) {
                d_.error(init.role->location, "duplicate-init",
                         "role '{}' already has an init block", init.role->text);
            }
        } else if (common_init) {
            d_.error(init.location, "duplicate-init", "a second init block for every agent");
        }
        common_init = common_init || !init.role;
        block(init.body);
    }
    std::set<std::string> rule_names;
    for (auto& rule : g_.rules) {
        if (!rule_names.insert(rule.name.text).second) {
            d_.error(rule.name.location, "duplicate-name", "rule '{}' is already declared",
                     rule.name.text);
        }
        if (rule.phase) {
            expect(*rule.phase, SymbolKind::Phase);
        }
        block(rule.body);
    }
    for (auto& h : g_.handlers) {
        const Symbol* message = expect(h.message, SymbolKind::Message);
        if (h.phase) {
            expect(*h.phase, SymbolKind::Phase);
        }
        std::size_t mark = locals_.size();
        if (message) {
            handled_.insert(h.message.text);
            const auto& fields = g_.messages[message->index].fields;
            if (h.parameters.size() != fields.size()) {
                d_.error(h.message.location, "argument-count",
                         "message '{}' has {} field(s) but the handler binds {}", h.message.text,
                         fields.size(), h.parameters.size());
            }
            for (std::size_t i = 0; i < h.parameters.size(); ++i) {
                Info field = i < fields.size() ? field_info_[message->index][i] : Info::error();
                field.agent_dependent = true;
                bind_local(h.parameters[i], field);
            }
        } else {
            for (const auto& parameter : h.parameters) {
                bind_local(parameter, Info::error()); // silences uses: the message is unknown
            }
        }
        if (h.sender) {
            Info sender = Info::of(Type::of(TypeKind::Neighbour));
            sender.agent_dependent = true;
            bind_local(*h.sender, sender);
        }
        block(h.body);
        locals_.resize(mark);
    }
    std::set<std::string> entered;
    for (auto& enter : g_.enters) {
        if (expect(enter.phase, SymbolKind::Phase) && !entered.insert(enter.phase.text).second) {
            d_.error(enter.phase.location, "duplicate-enter",
                     "phase '{}' already has an 'on enter' handler", enter.phase.text);
        }
        block(enter.body);
    }
}

void Checker::block(ast::Block& body) {
    std::size_t mark = locals_.size();
    for (auto& s : body) {
        statement(s);
    }
    locals_.resize(mark);
}

void Checker::statement(ast::Stmt& s) {
    std::visit(
        [&](auto& node) {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::Let>) {
                Info value = expr(node.value);
                bind_local(node.name, value);
            } else if constexpr (std::is_same_v<T, ast::If>) {
                if_statement(node);
            } else if constexpr (std::is_same_v<T, ast::Assign>) {
                assign(node);
            } else if constexpr (std::is_same_v<T, ast::SetPort>) {
                expect(node.port, SymbolKind::Port);
            } else if constexpr (std::is_same_v<T, ast::SetSource>) {
                expect(node.gradient, SymbolKind::Gradient);
            } else if constexpr (std::is_same_v<T, ast::Handover>) {
                expect(node.gradient, SymbolKind::Gradient);
                expect_neighbour(node.target, "a handover's target");
            } else if constexpr (std::is_same_v<T, ast::Send>) {
                message_arguments(node.message, node.arguments);
                expect_neighbour(node.target, "a message's receiver");
            } else if constexpr (std::is_same_v<T, ast::Broadcast>) {
                message_arguments(node.message, node.arguments);
                expect_classes(node.classes);
            } else if constexpr (std::is_same_v<T, ast::Move>) {
                if (std::find(motion_names.begin(), motion_names.end(), node.motion.text) ==
                    motion_names.end()) {
                    d_.error(node.motion.location, "unknown-motion",
                             "unknown motion '{}'; expected one of {}{}", node.motion.text,
                             join(motion_names), did_you_mean(node.motion.text, motion_names));
                }
            }
        },
        s.node);
}

void Checker::if_statement(ast::If& s) {
    for (auto& branch : s.branches) {
        Info info = condition(branch.condition, "an 'if' condition");
        if (info.truth == Truth::False) {
            d_.warning(start_of(*branch.condition), "never-true",
                       "this condition can never be true, so its block never runs");
        }
        block(branch.body);
    }
    if (s.otherwise) {
        block(*s.otherwise);
    }
}

void Checker::assign(ast::Assign& s) {
    Info value = expr(s.value);
    if (const Local* l = local(s.target.text); l && !l->shadows_global) {
        d_.error(s.target.location, "assign-to-constant",
                 "'{}' is a 'let' binding or a message field; it cannot be assigned",
                 s.target.text);
        return;
    }
    const Symbol* symbol = global(s.target.text);
    if (!symbol) {
        unknown_name(s.target, "name");
        return;
    }
    Info target;
    Range range{0, 0};
    switch (symbol->kind) {
    case SymbolKind::State:
        target = state_info_[symbol->index];
        range = out_.state_ranges[symbol->index];
        break;
    case SymbolKind::Relay:
        target = relay_info_[symbol->index];
        range = out_.relay_ranges[symbol->index];
        break;
    case SymbolKind::Gradient:
        d_.error(s.target.location, "assign-to-gradient",
                 "gradient '{}' cannot be assigned; use 'become source {}' or 'stop source {}'",
                 s.target.text, s.target.text, s.target.text);
        return;
    case SymbolKind::Param:
        d_.error(s.target.location, "assign-to-param",
                 "parameter '{}' is read-only; experiments set parameters, rules set state",
                 s.target.text);
        return;
    default:
        d_.error(s.target.location, "assign-to-constant", "{} '{}' cannot be assigned",
                 with_article(symbol_kind_name(symbol->kind)), s.target.text);
        return;
    }
    if (value.ok() && target.ok()) {
        assignable(value, target, range, s.value->location, fmt::format("'{}'", s.target.text));
    }
}

void Checker::message_arguments(const ast::Identifier& message, std::vector<ast::ExprPtr>& args) {
    const Symbol* symbol = expect(message, SymbolKind::Message);
    std::vector<Info> values;
    for (auto& a : args) {
        values.push_back(expr(a));
    }
    if (!symbol) {
        return;
    }
    sent_.insert(message.text);
    const auto& fields = g_.messages[symbol->index].fields;
    if (args.size() != fields.size()) {
        d_.error(message.location, "argument-count", "message '{}' takes {} field(s), not {}",
                 message.text, fields.size(), args.size());
        return;
    }
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (values[i].ok() && field_info_[symbol->index][i].ok()) {
            assignable(values[i], field_info_[symbol->index][i], field_ranges_[symbol->index][i],
                       args[i]->location, fmt::format("field '{}'", fields[i].name.text));
        }
    }
}

void Checker::expect_neighbour(ast::ExprPtr& e, const char* role) {
    Info info = expr(e);
    if (info.ok() && !info.is(TypeKind::Neighbour)) {
        d_.error(e->location, "type-mismatch", "{} must be a neighbour, not {}", role,
                 a(info.type));
    }
}

// Checks that `value` may be stored where `target` (with `range`) is expected.
bool Checker::assignable(const Info& value, const Info& target, const Range& range, Location at,
                         std::string_view what) {
    TypeKind want = target.type.kind;
    if (want == TypeKind::Int && value.is(TypeKind::Hops)) {
        d_.error(at, "maybe-undefined",
                 "{} is an int but this value may be undefined; use defined_or(value, default)",
                 what);
        return false;
    }
    if (value.type != target.type) {
        d_.error(at, "type-mismatch", "{} is {} but the value is {}", what, a(target.type),
                 a(value.type));
        return false;
    }
    if ((want == TypeKind::Int || want == TypeKind::Enum) &&
        (value.range.high < range.low || value.range.low > range.high)) {
        if (value.range.low == value.range.high) {
            d_.error(at, "out-of-range", "value {} is outside the range {}..{} of {}",
                     value.range.low, range.low, range.high, what);
        } else {
            d_.error(at, "out-of-range", "values {}..{} all fall outside the range {}..{} of {}",
                     value.range.low, value.range.high, range.low, range.high, what);
        }
        return false;
    }
    return true;
}

// ---------------------------------------------------------------- expressions

Info Checker::expr(ast::ExprPtr& e) {
    Info info = expr_node(*e);
    e->type = info.type;
    return info;
}

Info Checker::condition(ast::ExprPtr& e, const char* what) {
    Info info = expr(e);
    if (info.ok() && !info.is(TypeKind::Bool)) {
        d_.error(e->location, "type-mismatch", "{} must be a bool, not {}", what, a(info.type));
        return Info::error();
    }
    return info;
}

Info Checker::expr_node(ast::Expr& e) {
    return std::visit(
        [&](auto& node) -> Info {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::IntLiteral>) {
                if (node.value > int32_max) {
                    d_.error(e.location, "literal-too-large",
                             "integer literal {} does not fit in 32 bits", node.value);
                    return Info::error();
                }
                Info info = Info::of(Type::of(TypeKind::Int));
                info.range = {node.value, node.value};
                info.constant = true;
                return info;
            } else if constexpr (std::is_same_v<T, ast::RealLiteral>) {
                if (node.thousandths > int32_max * 1000LL) {
                    d_.error(e.location, "literal-too-large", "real literal is too large");
                    return Info::error();
                }
                Info info = Info::of(Type::of(TypeKind::Real));
                info.range = {node.thousandths, node.thousandths};
                info.constant = true;
                return info;
            } else if constexpr (std::is_same_v<T, ast::BoolLiteral>) {
                Info info = Info::of(Type::of(TypeKind::Bool));
                info.truth = node.value ? Truth::True : Truth::False;
                info.constant = true;
                return info;
            } else if constexpr (std::is_same_v<T, ast::KeywordLiteral>) {
                TypeKind kind = node.keyword == ast::Keyword::Undefined ? TypeKind::Hops
                                : node.keyword == ast::Keyword::Nobody  ? TypeKind::Neighbour
                                                                        : TypeKind::PortState;
                Info info = Info::of(Type::of(kind));
                info.constant = true;
                info.range = {-1, -1}; // undefined: never equal to a defined value
                return info;
            } else if constexpr (std::is_same_v<T, ast::PhaseValue>) {
                Info info = Info::of(Type::of(TypeKind::Phase));
                info.agent_dependent = true;
                if (g_.phases.empty()) {
                    d_.error(e.location, "no-phases",
                             "'phase' is read but the genome declares no phases");
                    return Info::error();
                }
                return info;
            } else if constexpr (std::is_same_v<T, ast::Name>) {
                return name(node.name);
            } else if constexpr (std::is_same_v<T, ast::Member>) {
                return member(node);
            } else if constexpr (std::is_same_v<T, ast::PortStateRef>) {
                return port_state(node);
            } else if constexpr (std::is_same_v<T, ast::Call>) {
                return call(node, e.location);
            } else if constexpr (std::is_same_v<T, ast::MethodCall>) {
                return method(node, e.location);
            } else if constexpr (std::is_same_v<T, ast::Query>) {
                return query(node, e.location);
            } else if constexpr (std::is_same_v<T, ast::Unary>) {
                return unary(node, e.location);
            } else if constexpr (std::is_same_v<T, ast::Binary>) {
                return binary(node, e.location);
            } else {
                static_assert(std::is_same_v<T, ast::IsClass>);
                return is_class(node);
            }
        },
        e.node);
}

Info Checker::name(const ast::Identifier& id) {
    if (const Local* l = local(id.text)) {
        return l->info;
    }
    const Symbol* symbol = global(id.text);
    if (!symbol) {
        unknown_name(id, "name");
        return Info::error();
    }
    return global_value(*symbol, id);
}

// The value of a global name used in an expression.
Info Checker::global_value(const Symbol& symbol, const ast::Identifier& id) {
    mark_read(id.text);
    Info info;
    switch (symbol.kind) {
    case SymbolKind::Param:
        return param_info_[symbol.index];
    case SymbolKind::State:
        info = state_info_[symbol.index];
        info.agent_dependent = true;
        info.neighbour_readable = g_.states[symbol.index].broadcast;
        return info;
    case SymbolKind::Relay:
        info = relay_info_[symbol.index];
        info.agent_dependent = true;
        return info;
    case SymbolKind::Gradient:
        info = Info::of(Type::of(TypeKind::Hops));
        info.range = {0, out_.gradient_limits[symbol.index]};
        info.agent_dependent = true;
        return info;
    case SymbolKind::EnumMember:
        info = Info::of(Type::enumeration(symbol.index));
        info.range = {symbol.member, symbol.member};
        info.constant = true;
        return info;
    case SymbolKind::Phase:
        info = Info::of(Type::of(TypeKind::Phase));
        info.range = {symbol.index, symbol.index};
        info.constant = true;
        return info;
    case SymbolKind::Def: {
        Info value = def_value(symbol.index, id);
        if (value.ok() && value.queries && context_.class_condition) {
            d_.error(id.location, "query-in-class",
                     "def '{}' queries neighbours or tests classes, so {} cannot use it", id.text,
                     context_.where);
            return Info::error();
        }
        return value;
    }
    case SymbolKind::Port:
        d_.error(id.location, "not-a-value", "port '{}' is not a value; read '{}.in' or '{}.out'",
                 id.text, id.text, id.text);
        return Info::error();
    case SymbolKind::Class:
        d_.error(id.location, "not-a-value",
                 "class '{}' is not a value; test a neighbour with 'n is {}'", id.text, id.text);
        return Info::error();
    default:
        d_.error(id.location, "not-a-value", "{} '{}' is not a value",
                 symbol_kind_name(symbol.kind), id.text);
        return Info::error();
    }
}

Info Checker::member(ast::Member& m) {
    const Local* subject = local(m.subject.text);
    if (!subject || !subject->info.is(TypeKind::Neighbour)) {
        if (!subject && !global(m.subject.text)) {
            unknown_name(m.subject, "name");
        } else {
            d_.error(m.subject.location, "not-a-neighbour",
                     "'{}' is not a neighbour; fields are read from a neighbour bound by a "
                     "query, a class or a handler's 'from'",
                     m.subject.text);
        }
        return Info::error();
    }
    Info info;
    info.agent_dependent = true;
    info.neighbour_readable = false;
    if (m.member.text == "dist") {
        info.type = Type::of(TypeKind::Real);
        info.range = {0, int32_max};
        return info;
    }
    if (m.member.text == "angle") {
        info.type = Type::of(TypeKind::Int);
        info.range = {-180, 180};
        return info;
    }
    const Symbol* symbol = global(m.member.text);
    if (!symbol) {
        std::vector<std::string> fields = {"dist", "angle"};
        for (const auto& st : g_.states) {
            if (st.broadcast) {
                fields.push_back(st.name.text);
            }
        }
        for (const auto& r : g_.relays) {
            fields.push_back(r.name.text);
        }
        for (const auto& gradient : g_.gradients) {
            fields.push_back(gradient.name.text);
        }
        for (const auto& def : g_.defs) {
            fields.push_back(def.name.text);
        }
        d_.error(m.member.location, "unknown-name", "a neighbour has no field '{}'{}",
                 m.member.text, did_you_mean(m.member.text, fields));
        return Info::error();
    }
    switch (symbol->kind) {
    case SymbolKind::State:
        if (!g_.states[symbol->index].broadcast) {
            d_.error(m.member.location, "private-state",
                     "state '{}' is private; declare it 'broadcast state' to read it from a "
                     "neighbour",
                     m.member.text);
            return Info::error();
        }
        [[fallthrough]];
    case SymbolKind::Relay:
    case SymbolKind::Gradient: {
        Info value = global_value(*symbol, m.member);
        value.neighbour_readable = false;
        return value;
    }
    case SymbolKind::Def: {
        Info value = global_value(*symbol, m.member);
        if (value.ok() && !value.neighbour_readable) {
            d_.error(m.member.location, "private-def",
                     "def '{}' reads private state, neighbours or randomness, so it cannot be "
                     "evaluated for a neighbour",
                     m.member.text);
            return Info::error();
        }
        value.neighbour_readable = false;
        return value;
    }
    case SymbolKind::Param:
        d_.error(m.member.location, "param-of-neighbour",
                 "parameter '{}' is the same on every agent; write '{}'", m.member.text,
                 m.member.text);
        return Info::error();
    default:
        d_.error(m.member.location, "unknown-name",
                 "a neighbour has no field '{}' ({} '{}' is "
                 "not agent state)",
                 m.member.text, symbol_kind_name(symbol->kind), m.member.text);
        return Info::error();
    }
}

Info Checker::port_state(ast::PortStateRef& p) {
    Info info = Info::of(Type::of(TypeKind::PortState));
    info.agent_dependent = true;
    if (p.subject) {
        const Local* subject = local(p.subject->text);
        if (!subject || !subject->info.is(TypeKind::Neighbour)) {
            d_.error(p.subject->location, "not-a-neighbour",
                     "'{}' is not a neighbour; write '{}.{}' for this agent's own port",
                     p.subject->text, p.port.text, p.end == ast::PortEnd::In ? "in" : "out");
            return Info::error();
        }
        info.neighbour_readable = false;
    }
    if (!expect(p.port, SymbolKind::Port)) {
        return Info::error();
    }
    return info;
}

// A gradient name as a function argument (is_source(G), n.is_source(G)).
Info Checker::gradient_argument(ast::ExprPtr& e, const char* function) {
    auto* n = std::get_if<ast::Name>(&e->node);
    if (!n) {
        d_.error(e->location, "type-mismatch", "{} takes the name of a gradient", function);
        return Info::error();
    }
    if (!expect(n->name, SymbolKind::Gradient)) {
        return Info::error();
    }
    mark_read(n->name.text);
    Info info = Info::of(Type::of(TypeKind::Bool));
    info.agent_dependent = true;
    return info;
}

Info Checker::call(ast::Call& c, Location at) {
    const std::string& f = c.callee.text;
    auto arity = [&](std::size_t want) {
        if (c.arguments.size() == want) {
            return true;
        }
        d_.error(at, "argument-count", "{}() takes {} argument(s), not {}", f, want,
                 c.arguments.size());
        return false;
    };
    if (f == "is_source") {
        return arity(1) ? gradient_argument(c.arguments[0], "is_source()") : Info::error();
    }
    if (f == "linked") {
        if (c.arguments.empty() || c.arguments.size() > 2) {
            d_.error(at, "argument-count",
                     "linked() takes a neighbour and optionally a port: "
                     "linked(n), linked(n, X) or linked(n, X.in)");
            return Info::error();
        }
        expect_neighbour(c.arguments[0], "linked()'s first argument");
        if (c.arguments.size() == 2) {
            ast::Expr& port = *c.arguments[1];
            if (auto* n = std::get_if<ast::Name>(&port.node)) {
                expect(n->name, SymbolKind::Port);
            } else if (auto* p = std::get_if<ast::PortStateRef>(&port.node); p && !p->subject) {
                expect(p->port, SymbolKind::Port);
            } else {
                d_.error(port.location, "type-mismatch",
                         "linked()'s second argument is a port (X) or a port end (X.in)");
            }
        }
        Info info = Info::of(Type::of(TypeKind::Bool));
        info.agent_dependent = true;
        info.neighbour_readable = false;
        return info;
    }
    std::vector<Info> args;
    for (auto& a : c.arguments) {
        args.push_back(expr(a));
    }
    for (const Info& a : args) {
        if (!a.ok()) {
            return Info::error();
        }
    }
    auto numeric = [&](const Info& arg) {
        if (!arg.is(TypeKind::Int) && !arg.is(TypeKind::Hops) && !arg.is(TypeKind::Real)) {
            d_.error(at, "type-mismatch", "{}() takes numbers, not {}", f, a(arg.type));
            return false;
        }
        return true;
    };
    if (f == "abs") {
        if (!arity(1) || !numeric(args[0])) {
            return Info::error();
        }
        Info info = args[0];
        std::int64_t low = args[0].range.low, high = args[0].range.high;
        info.range = low >= 0    ? Range{low, high}
                     : high <= 0 ? clamp_to_int32(-high, -low)
                                 : clamp_to_int32(0, std::max(-low, high));
        return info;
    }
    if (f == "min" || f == "max") {
        if (!arity(2) || !numeric(args[0]) || !numeric(args[1])) {
            return Info::error();
        }
        bool real0 = args[0].is(TypeKind::Real), real1 = args[1].is(TypeKind::Real);
        if (real0 != real1) {
            d_.error(at, "type-mismatch", "{}() takes two reals or two integers, not {} and {}", f,
                     a(args[0].type), a(args[1].type));
            return Info::error();
        }
        Info info = Info::of(Type::of(real0 ? TypeKind::Real
                                      : args[0].is(TypeKind::Hops) || args[1].is(TypeKind::Hops)
                                          ? TypeKind::Hops
                                          : TypeKind::Int));
        merge_flags(info, args[0]);
        merge_flags(info, args[1]);
        info.constant = args[0].constant && args[1].constant;
        bool is_min = f == "min";
        info.range = is_min ? Range{std::min(args[0].range.low, args[1].range.low),
                                    std::min(args[0].range.high, args[1].range.high)}
                            : Range{std::max(args[0].range.low, args[1].range.low),
                                    std::max(args[0].range.high, args[1].range.high)};
        return info;
    }
    if (f == "defined") {
        if (!arity(1)) {
            return Info::error();
        }
        if (!args[0].is(TypeKind::Hops)) {
            d_.error(c.arguments[0]->location, "type-mismatch",
                     "defined() takes a gradient value or a neighbour query's min/max; {} is "
                     "always defined",
                     a(args[0].type));
            return Info::error();
        }
        Info info = Info::of(Type::of(TypeKind::Bool));
        merge_flags(info, args[0]);
        return info;
    }
    if (f == "defined_or") {
        if (!arity(2)) {
            return Info::error();
        }
        if (!args[0].is(TypeKind::Hops) || !args[1].is(TypeKind::Int)) {
            d_.error(at, "type-mismatch",
                     "defined_or() takes a value that may be undefined and an int default");
            return Info::error();
        }
        Info info = Info::of(Type::of(TypeKind::Int));
        info.range = {std::min(args[0].range.low, args[1].range.low),
                      std::max(args[0].range.high, args[1].range.high)};
        merge_flags(info, args[0]);
        merge_flags(info, args[1]);
        return info;
    }
    if (f == "random") {
        if (!arity(2)) {
            return Info::error();
        }
        if (!args[0].is(TypeKind::Int) || !args[1].is(TypeKind::Int)) {
            d_.error(at, "type-mismatch", "random() takes two ints, the inclusive bounds");
            return Info::error();
        }
        Info info = Info::of(Type::of(TypeKind::Int));
        info.range = {args[0].range.low, args[1].range.high};
        info.agent_dependent = true;
        info.neighbour_readable = false;
        return info;
    }
    d_.error(c.callee.location, "unknown-function", "unknown function '{}'{}", f,
             did_you_mean(f, function_names));
    return Info::error();
}

Info Checker::method(ast::MethodCall& m, Location at) {
    const Local* subject = local(m.subject.text);
    if (!subject || !subject->info.is(TypeKind::Neighbour)) {
        d_.error(m.subject.location, "not-a-neighbour", "'{}' is not a neighbour", m.subject.text);
        return Info::error();
    }
    if (m.method.text != "is_source") {
        d_.error(m.method.location, "unknown-function",
                 "a neighbour has no method '{}'; the only one is is_source(G)", m.method.text);
        return Info::error();
    }
    if (m.arguments.size() != 1) {
        d_.error(at, "argument-count", "is_source() takes 1 argument, not {}", m.arguments.size());
        return Info::error();
    }
    Info info = gradient_argument(m.arguments[0], "is_source()");
    info.neighbour_readable = false;
    return info;
}

Info Checker::query(ast::Query& q, Location at) {
    using Q = ast::Quantifier;
    static const char* names[] = {"exists", "count", "min", "max", "argmin", "argmax"};
    const char* name_text = names[static_cast<int>(q.quantifier)];
    if (context_.class_condition) {
        d_.error(at, "query-in-class",
                 "{} cannot query other neighbours; it is decided for one neighbour at a time",
                 context_.where);
        return Info::error();
    }
    expect_classes(q.classes);
    std::size_t mark = locals_.size();
    Info neighbour = Info::of(Type::of(TypeKind::Neighbour));
    neighbour.agent_dependent = true;
    bind_local(q.binder, neighbour);
    if (q.filter) {
        condition(q.filter, "a query's 'where'");
    }
    bool wants_value = q.quantifier != Q::Exists && q.quantifier != Q::Count;
    bool picks_neighbour = q.quantifier == Q::ArgMin || q.quantifier == Q::ArgMax;
    Info value;
    if (q.value) {
        value = expr(q.value);
        if (!wants_value) {
            d_.error(q.value->location, "query-value", "{}() takes no ': value'", name_text);
        } else if (value.ok() && !value.is(TypeKind::Int) && !value.is(TypeKind::Hops) &&
                   !(value.is(TypeKind::Real) && picks_neighbour)) {
            d_.error(q.value->location, "type-mismatch", "{}() ranks neighbours by {}, not {}",
                     name_text,
                     picks_neighbour ? "a number (int, gradient value or real)"
                                     : "an int or a gradient value",
                     a(value.type));
            value = Info::error();
        }
    } else if (wants_value) {
        d_.error(at, "query-value", "{}() needs the value to rank by: {}({} ... : value)",
                 name_text, name_text, q.binder.text);
    }
    locals_.resize(mark);
    Info info;
    info.agent_dependent = true;
    info.neighbour_readable = false;
    info.queries = true;
    switch (q.quantifier) {
    case Q::Exists:
        info.type = Type::of(TypeKind::Bool);
        break;
    case Q::Count:
        info.type = Type::of(TypeKind::Int);
        info.range = {0, neighbour_capacity_bound};
        break;
    case Q::Min:
    case Q::Max:
        info.type = Type::of(TypeKind::Hops); // undefined when no neighbour qualifies
        info.range = value.ok() ? value.range : Range{int32_min, int32_max};
        break;
    case Q::ArgMin:
    case Q::ArgMax:
        info.type = Type::of(TypeKind::Neighbour);
        break;
    }
    return info;
}

Info Checker::unary(ast::Unary& u, Location at) {
    Info operand = expr(u.operand);
    if (!operand.ok()) {
        return operand;
    }
    if (u.op == ast::UnaryOp::Not) {
        if (!operand.is(TypeKind::Bool)) {
            d_.error(at, "type-mismatch", "'not' takes a bool, not {}", a(operand.type));
            return Info::error();
        }
        operand.truth = negate(operand.truth);
        return operand;
    }
    if (!operand.is(TypeKind::Int) && !operand.is(TypeKind::Hops) && !operand.is(TypeKind::Real)) {
        d_.error(at, "type-mismatch", "'-' takes a number, not {}", a(operand.type));
        return Info::error();
    }
    Range negated{-operand.range.high, -operand.range.low};
    operand.range =
        operand.is(TypeKind::Real) ? negated : clamp_to_int32(negated.low, negated.high);
    return operand;
}

Info Checker::binary(ast::Binary& b, Location at) {
    Info left = expr(b.left);
    Info right = expr(b.right);
    if (!left.ok() || !right.ok()) {
        return Info::error();
    }
    using Op = ast::BinaryOp;
    const ast::BinaryOperator& op = ast::binary_operator(b.op);
    if (op.kind == ast::OperatorKind::Logical) {
        if (!left.is(TypeKind::Bool) || !right.is(TypeKind::Bool)) {
            const Info& bad = left.is(TypeKind::Bool) ? right : left;
            d_.error(at, "type-mismatch", "'{}' takes bools, not {}", op.symbol, a(bad.type));
            return Info::error();
        }
        Info info = Info::of(Type::of(TypeKind::Bool));
        bool is_or = b.op == Op::Or;
        Truth absorbing = is_or ? Truth::True : Truth::False;
        if (left.truth == absorbing || right.truth == absorbing) {
            info.truth = absorbing;
        } else if (left.truth != Truth::Unknown && right.truth != Truth::Unknown) {
            info.truth = negate(absorbing);
        }
        info.constant = left.constant && right.constant;
        merge_flags(info, left);
        merge_flags(info, right);
        return info;
    }
    if (op.kind == ast::OperatorKind::Equality || op.kind == ast::OperatorKind::Ordering) {
        return compare(b.op, left, right, at);
    }
    if (b.op == Op::Divide || b.op == Op::Remainder) {
        if (right.known_value() && right.range.low == 0) {
            d_.error(b.right->location, "division-by-zero",
                     "division by zero (it would give 0; write 0 if that is meant)");
            return Info::error();
        }
    }
    return arithmetic(b.op, left, right, at);
}

Info Checker::compare(ast::BinaryOp op, const Info& left, const Info& right, Location at) {
    using Op = ast::BinaryOp;
    auto numeric = [](const Info& i) { return i.is(TypeKind::Int) || i.is(TypeKind::Hops); };
    bool ordering = ast::binary_operator(op).kind == ast::OperatorKind::Ordering;
    Info info = Info::of(Type::of(TypeKind::Bool));
    info.constant = left.constant && right.constant;
    merge_flags(info, left);
    merge_flags(info, right);
    if (numeric(left) && numeric(right)) {
        bool maybe_undefined = left.is(TypeKind::Hops) || right.is(TypeKind::Hops);
        const Range& a = left.range;
        const Range& c = right.range;
        bool disjoint = a.high < c.low || c.high < a.low;
        bool same_single = a.low == a.high && c.low == c.high && a.low == c.low;
        switch (op) {
        case Op::Equal:
            info.truth = disjoint                          ? Truth::False
                         : same_single && !maybe_undefined ? Truth::True
                                                           : Truth::Unknown;
            break;
        case Op::NotEqual:
            info.truth = disjoint && !maybe_undefined      ? Truth::True
                         : same_single && !maybe_undefined ? Truth::False
                                                           : Truth::Unknown;
            break;
        case Op::Less:
            info.truth = a.low >= c.high                      ? Truth::False
                         : a.high < c.low && !maybe_undefined ? Truth::True
                                                              : Truth::Unknown;
            break;
        case Op::LessEqual:
            info.truth = a.low > c.high                        ? Truth::False
                         : a.high <= c.low && !maybe_undefined ? Truth::True
                                                               : Truth::Unknown;
            break;
        case Op::Greater:
            info.truth = a.high <= c.low                      ? Truth::False
                         : a.low > c.high && !maybe_undefined ? Truth::True
                                                              : Truth::Unknown;
            break;
        case Op::GreaterEqual:
            info.truth = a.high < c.low                        ? Truth::False
                         : a.low >= c.high && !maybe_undefined ? Truth::True
                                                               : Truth::Unknown;
            break;
        default:
            break;
        }
        bool undefined_literal = (left.is(TypeKind::Hops) && left.constant) ||
                                 (right.is(TypeKind::Hops) && right.constant);
        if (undefined_literal) {
            if (ordering) {
                d_.error(at, "type-mismatch",
                         "'undefined' can only be compared with == or !=; use defined(g)");
                return Info::error();
            }
            const Info& other = left.constant && left.is(TypeKind::Hops) ? right : left;
            if (other.is(TypeKind::Int)) {
                d_.error(at, "type-mismatch",
                         "an int is never undefined; compare a gradient "
                         "value with 'undefined'");
                return Info::error();
            }
            info.truth = Truth::Unknown;
        }
        return info;
    }
    if (left.is(TypeKind::Real) && right.is(TypeKind::Real)) {
        return info;
    }
    if (left.type != right.type) {
        d_.error(at, "type-mismatch", "cannot compare {} with {}", a(left.type), a(right.type));
        return Info::error();
    }
    if (ordering) {
        d_.error(at, "type-mismatch",
                 "a {} has no order; compare it with == or !=", type_name(left.type));
        return Info::error();
    }
    if (left.type.kind == TypeKind::Enum || left.type.kind == TypeKind::Phase) {
        bool disjoint = left.range.high < right.range.low || right.range.high < left.range.low;
        if (left.constant && right.constant) {
            info.truth = (disjoint == (op == Op::Equal)) ? Truth::False : Truth::True;
        }
    }
    return info;
}

Info Checker::arithmetic(ast::BinaryOp op, const Info& left, const Info& right, Location at) {
    using Op = ast::BinaryOp;
    const char* symbol = ast::binary_operator(op).symbol;
    auto is_number = [](const Info& i) {
        return i.is(TypeKind::Int) || i.is(TypeKind::Hops) || i.is(TypeKind::Real);
    };
    if (!is_number(left) || !is_number(right)) {
        const Info& bad = is_number(left) ? right : left;
        d_.error(at, "type-mismatch", "'{}' takes numbers, not {}", symbol, a(bad.type));
        return Info::error();
    }
    Info info;
    info.constant = left.constant && right.constant;
    merge_flags(info, left);
    merge_flags(info, right);
    bool real = left.is(TypeKind::Real) || right.is(TypeKind::Real);
    if (real) {
        bool both_real = left.is(TypeKind::Real) && right.is(TypeKind::Real);
        bool scaled =
            op == Op::Multiply && !both_real && (left.is(TypeKind::Int) || right.is(TypeKind::Int));
        bool additive = (op == Op::Add || op == Op::Subtract) && both_real;
        if (!scaled && !additive) {
            d_.error(at, "real-arithmetic",
                     "reals may be added to or subtracted from reals and multiplied by an int; "
                     "'{}' is not defined here",
                     symbol);
            return Info::error();
        }
        info.type = Type::of(TypeKind::Real);
        info.range = {std::numeric_limits<std::int32_t>::min() * 1000LL,
                      std::numeric_limits<std::int32_t>::max() * 1000LL};
        return info;
    }
    bool hops = left.is(TypeKind::Hops) || right.is(TypeKind::Hops);
    info.type = Type::of(hops ? TypeKind::Hops : TypeKind::Int);
    const Range& a = left.range;
    const Range& c = right.range;
    switch (op) {
    case Op::Add:
        info.range = clamp_to_int32(a.low + c.low, a.high + c.high);
        break;
    case Op::Subtract:
        info.range = clamp_to_int32(a.low - c.high, a.high - c.low);
        break;
    case Op::Multiply: {
        bool small = std::max({std::abs(a.low), std::abs(a.high), std::abs(c.low),
                               std::abs(c.high)}) <= int32_max;
        if (small) {
            std::int64_t products[] = {a.low * c.low, a.low * c.high, a.high * c.low,
                                       a.high * c.high};
            info.range = clamp_to_int32(*std::min_element(products, products + 4),
                                        *std::max_element(products, products + 4));
        }
        break;
    }
    case Op::Divide: {
        std::int64_t bound = std::max(std::abs(a.low), std::abs(a.high));
        info.range = clamp_to_int32(-bound, bound);
        if (a.low >= 0 && c.low >= 0) {
            info.range = {0, a.high};
        }
        break;
    }
    case Op::Remainder: {
        std::int64_t divisor = std::max(std::abs(c.low), std::abs(c.high));
        std::int64_t bound = divisor > 0 ? divisor - 1 : 0;
        bound = std::min(bound, std::max(std::abs(a.low), std::abs(a.high)));
        info.range = a.low >= 0 ? Range{0, bound} : Range{-bound, bound};
        break;
    }
    default:
        break;
    }
    return info;
}

Info Checker::is_class(ast::IsClass& c) {
    if (context_.class_condition) {
        d_.error(c.class_name.location, "query-in-class",
                 "{} cannot test neighbour classes; classes are decided by these conditions",
                 context_.where);
        return Info::error();
    }
    Info subject = expr(c.subject);
    if (subject.ok() && !subject.is(TypeKind::Neighbour)) {
        d_.error(c.subject->location, "type-mismatch", "'is' tests a neighbour, not {}",
                 a(subject.type));
        return Info::error();
    }
    if (!expect(c.class_name, SymbolKind::Class)) {
        return Info::error();
    }
    Info info = Info::of(Type::of(TypeKind::Bool));
    info.agent_dependent = true;
    info.neighbour_readable = false;
    info.queries = true;
    return info;
}

// ---------------------------------------------------------------- warnings

void Checker::warn_unused() {
    for (const auto& s : g_.states) {
        if (!read_.count(s.name.text)) {
            d_.warning(s.name.location, "unused", "state '{}' is never read", s.name.text);
        }
    }
    for (const auto& p : g_.params) {
        if (!read_.count(p.name.text)) {
            d_.warning(p.name.location, "unused", "parameter '{}' is never read", p.name.text);
        }
    }
    for (const auto& def : g_.defs) {
        if (!read_.count(def.name.text)) {
            d_.warning(def.name.location, "unused", "def '{}' is never used", def.name.text);
        }
    }
    for (const auto& m : g_.messages) {
        if (!sent_.count(m.name.text)) {
            d_.warning(m.name.location, "unused", "message '{}' is never sent", m.name.text);
        } else if (!handled_.count(m.name.text)) {
            d_.warning(m.name.location, "unhandled-message",
                       "message '{}' has no handler; agents that receive it drop it", m.name.text);
        }
    }
}

CheckedGenome Checker::run() {
    declare_all();
    def_info_.assign(g_.defs.size(), Info::error());
    def_state_.assign(g_.defs.size(), 0);
    // Declared types and ranges first: defs, filters and bodies read them in any order.
    declare_types();
    check_ports();
    check_gradient_limits();
    // Then initial values, which may name any of those (or a def that reads them).
    check_params();
    check_states();
    check_messages();
    check_gradients();
    check_relays();
    check_defs();
    check_classes();
    check_bodies();
    if (!d_.has_errors()) {
        warn_unused();
    }
    return std::move(out_);
}

} // namespace

CheckedGenome check_genome(ast::Genome& genome, Diagnostics& diagnostics) {
    return Checker(genome, diagnostics).run();
}

} // namespace devo
