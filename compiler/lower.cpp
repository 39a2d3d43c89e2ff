// Lowering: the checked AST to the genome IR (slot layout, tables, and code per entry point).
#include "compiler/lower.h"

#include "runtime/core/program.h"

#include <cassert>
#include <functional>
#include <map>
#include <optional>

namespace devo {

namespace {

using ir::Instr;
using isa::Opcode;

int bits_for(std::int64_t values) {
    int bits = 0;
    while ((std::int64_t{1} << bits) < values) {
        ++bits;
    }
    return bits;
}

std::uint32_t fnv1a(const std::string& text) {
    return core::fnv1a(reinterpret_cast<const std::uint8_t*>(text.data()),
                       static_cast<std::uint32_t>(text.size()));
}

// How a name bound inside code is read.
struct Binding {
    enum class Kind { Local, Current, Field, Sender } kind;
    int index;
};

// Where the agent-state reads of an expression go: this agent, or a neighbour whose
// reference the `subject` callback pushes (used to evaluate `n.def`).
struct View {
    std::function<void()> subject; // empty: this agent
};

class Lowerer {
  public:
    Lowerer(const ast::Genome& genome, const CheckedGenome& checked, const std::string& text)
        : g_(genome), c_(checked) {
        m_.name = genome.name.text;
        m_.source_hash = fnv1a(text);
    }

    ir::Module run();

  private:
    // ---- tables
    void lay_out_slots();
    std::uint16_t add_slot(std::string name, ir::SlotKind kind, bool broadcast, std::int32_t low,
                           std::int32_t high, std::int32_t init);
    void tables();
    std::uint32_t class_mask(const std::vector<ast::Identifier>& classes) const;
    ir::SpringOperand spring_operand(const ast::ExprPtr& e) const;
    std::int32_t constant_value(const ast::ExprPtr& e) const;

    // ---- functions
    std::uint16_t begin_function(std::string name, ir::FunctionKind kind);
    void end_function();
    std::uint16_t body_function(std::string name, const ast::Block& body);
    std::uint16_t value_function(std::string name, const ast::Expr& e, int depth);
    void emit(Opcode op, std::int32_t a = 0, std::uint32_t b = 0);
    int new_label() { return fn().labels++; }
    void place(int label) { fn().code.push_back({Opcode::Count, label}); }
    ir::Function& fn() { return m_.functions[current_]; }

    // ---- statements and expressions
    void block(const ast::Block& body);
    void statement(const ast::Stmt& s);
    void expr(const ast::Expr& e, const View& view = {});
    void name(const ast::Identifier& id, const View& view);
    void agent_slot(std::uint16_t slot, const View& view);
    void def(int index, const View& view);
    void member(const ast::Member& m);
    void call(const ast::Call& c, const View& view);
    void query(const ast::Query& q, std::uint32_t line);
    void binary(const ast::Binary& b, const View& view);
    void bound_value(const std::string& name);
    void emit_binding(Binding b);
    std::uint8_t link_selector(const ast::Expr& port) const;

    const Symbol& symbol(const std::string& name) const { return c_.symbols.at(name); }
    const Binding* binding(const std::string& name) const {
        for (auto it = bindings_.rbegin(); it != bindings_.rend(); ++it) {
            if (it->first == name) {
                return &it->second;
            }
        }
        return nullptr;
    }

    const ast::Genome& g_;
    const CheckedGenome& c_;
    ir::Module m_;
    std::vector<std::uint16_t> state_slot_, relay_slot_, value_slot_, source_slot_;
    std::vector<std::pair<std::string, Binding>> bindings_;
    std::size_t current_ = 0;
    std::vector<std::size_t> function_stack_;
    int locals_ = 0;      // locals used by the entry being lowered
    int query_depth_ = 0; // the next free query depth
    std::uint32_t line_ = 0;
};

// ---------------------------------------------------------------- slots and tables

std::uint16_t Lowerer::add_slot(std::string name, ir::SlotKind kind, bool broadcast,
                                std::int32_t low, std::int32_t high, std::int32_t init) {
    m_.slots.push_back({std::move(name), kind, broadcast, low, high, init});
    return static_cast<std::uint16_t>(m_.slots.size() - 1);
}

std::int32_t Lowerer::constant_value(const ast::ExprPtr& e) const {
    const ast::Expr* x = e.get();
    bool negative = false;
    if (auto* u = std::get_if<ast::Unary>(&x->node); u && u->op == ast::UnaryOp::Negate) {
        negative = true;
        x = u->operand.get();
    }
    std::int64_t value = 0;
    if (auto* i = std::get_if<ast::IntLiteral>(&x->node)) {
        value = i->value;
    } else if (auto* r = std::get_if<ast::RealLiteral>(&x->node)) {
        value = r->thousandths;
    } else if (auto* b = std::get_if<ast::BoolLiteral>(&x->node)) {
        value = b->value ? 1 : 0;
    } else if (auto* n = std::get_if<ast::Name>(&x->node)) {
        value = symbol(n->name.text).member; // an enum member
    }
    return static_cast<std::int32_t>(negative ? -value : value);
}

void Lowerer::lay_out_slots() {
    for (std::size_t i = 0; i < g_.states.size(); ++i) {
        const auto& s = g_.states[i];
        const Range& r = c_.state_ranges[i];
        std::int32_t init = s.init ? constant_value(s.init) : static_cast<std::int32_t>(r.low);
        state_slot_.push_back(add_slot(s.name.text, ir::SlotKind::State, s.broadcast,
                                       static_cast<std::int32_t>(r.low),
                                       static_cast<std::int32_t>(r.high), init));
        if (s.type.kind == ast::TypeSpec::Kind::Named) {
            for (const auto& e : g_.enums) {
                if (e.name.text == s.type.name.text) {
                    for (const auto& member : e.members) {
                        m_.slots.back().members.push_back(member.text);
                    }
                }
            }
        }
    }
    for (std::size_t i = 0; i < g_.relays.size(); ++i) {
        const auto& relay = g_.relays[i];
        const Range& r = c_.relay_ranges[i];
        std::int32_t init =
            relay.init ? constant_value(relay.init) : static_cast<std::int32_t>(r.low);
        relay_slot_.push_back(add_slot(relay.name.text, ir::SlotKind::Relay, true,
                                       static_cast<std::int32_t>(r.low),
                                       static_cast<std::int32_t>(r.high), init));
    }
    for (std::size_t i = 0; i < g_.gradients.size(); ++i) {
        const auto& gradient = g_.gradients[i];
        auto limit = static_cast<std::int32_t>(c_.gradient_limits[i]);
        value_slot_.push_back(add_slot(gradient.name.text, ir::SlotKind::GradientValue, true, 0,
                                       limit, isa::undefined_value));
        source_slot_.push_back(
            add_slot("source " + gradient.name.text, ir::SlotKind::SourceFlag, true, 0, 1, 0));
    }
    for (std::size_t i = 0; i < g_.ports.size(); ++i) {
        const std::string& port = g_.ports[i].name.text;
        auto in = add_slot(port + ".in", ir::SlotKind::PortEnd, true, 0, 2, 0);
        auto out = add_slot(port + ".out", ir::SlotKind::PortEnd, true, 0, 2, 0);
        m_.ports.push_back({port, static_cast<std::uint8_t>(c_.port_capacities[i]), in, out});
    }
    // Pack the broadcast slots; a gradient value also needs a code for UNDEFINED.
    std::uint32_t offset = 0;
    for (auto& slot : m_.slots) {
        if (!slot.broadcast) {
            continue;
        }
        std::int64_t values = std::int64_t{slot.high} - slot.low + 1;
        if (slot.kind == ir::SlotKind::GradientValue) {
            ++values;
        }
        slot.bit_width = static_cast<std::uint8_t>(bits_for(values));
        slot.bit_offset = static_cast<std::uint16_t>(offset);
        offset += slot.bit_width;
    }
    m_.broadcast_bits = static_cast<std::uint16_t>(offset);
}

std::uint32_t Lowerer::class_mask(const std::vector<ast::Identifier>& classes) const {
    if (classes.empty()) {
        return isa::all_classes;
    }
    std::uint32_t mask = 0;
    for (const auto& c : classes) {
        mask |= 1u << symbol(c.text).index;
    }
    return mask;
}

ir::SpringOperand Lowerer::spring_operand(const ast::ExprPtr& e) const {
    if (auto* n = std::get_if<ast::Name>(&e->node)) {
        return {true, symbol(n->name.text).index};
    }
    std::int32_t value = constant_value(e);
    bool integer = std::holds_alternative<ast::IntLiteral>(e->node);
    return {false, integer ? value * 1000 : value};
}

void Lowerer::tables() {
    for (std::size_t i = 0; i < g_.params.size(); ++i) {
        const auto& p = g_.params[i];
        const Range& r = c_.param_ranges[i];
        ir::ParamKind kind = p.type.kind == ast::TypeSpec::Kind::Int    ? ir::ParamKind::Int
                             : p.type.kind == ast::TypeSpec::Kind::Real ? ir::ParamKind::Real
                             : p.type.kind == ast::TypeSpec::Kind::Bool ? ir::ParamKind::Bool
                                                                        : ir::ParamKind::Enum;
        std::int32_t value = constant_value(p.value);
        if (kind == ir::ParamKind::Real && std::holds_alternative<ast::IntLiteral>(p.value->node)) {
            value *= 1000;
        }
        m_.params.push_back({p.name.text, kind, value, static_cast<std::int32_t>(r.low),
                             static_cast<std::int32_t>(r.high)});
    }
    for (const auto& phase : g_.phases) {
        m_.phases.push_back(phase.text);
    }
    for (const auto& role : g_.roles) {
        m_.roles.push_back(role.text);
    }
    for (const auto& message : g_.messages) {
        ir::Message out{message.name.text, {}};
        for (const auto& field : message.fields) {
            std::int32_t low = 0, high = 1;
            if (field.type.kind == ast::TypeSpec::Kind::Int) {
                low = constant_value(field.type.low);
                high = constant_value(field.type.high);
            } else if (field.type.kind == ast::TypeSpec::Kind::Named) {
                const auto& e = g_.enums[symbol(field.type.name.text).index];
                high = static_cast<std::int32_t>(e.members.size()) - 1;
            }
            out.fields.push_back({field.name.text, low, high});
        }
        m_.messages.push_back(std::move(out));
    }
    for (std::size_t i = 0; i < g_.relays.size(); ++i) {
        m_.relays.push_back({g_.relays[i].name.text, relay_slot_[i],
                             class_mask(g_.relays[i].classes), g_.relays[i].by_max});
    }
}

// ---------------------------------------------------------------- functions

std::uint16_t Lowerer::begin_function(std::string name, ir::FunctionKind kind) {
    function_stack_.push_back(current_);
    m_.functions.push_back({std::move(name), kind, {}, 0});
    current_ = m_.functions.size() - 1;
    return static_cast<std::uint16_t>(current_);
}

void Lowerer::end_function() {
    current_ = function_stack_.back();
    function_stack_.pop_back();
}

void Lowerer::emit(Opcode op, std::int32_t a, std::uint32_t b) {
    if (op == Opcode::PUSH && a >= -128 && a <= 127) {
        op = Opcode::PUSH_SMALL; // most constants are small: 2 bytes instead of 5
    }
    Instr instr{op, a, b};
    instr.line = line_;
    fn().code.push_back(instr);
}

std::uint16_t Lowerer::body_function(std::string name, const ast::Block& body) {
    std::uint16_t index = begin_function(std::move(name), ir::FunctionKind::Body);
    locals_ = 0;
    query_depth_ = 0;
    block(body);
    emit(Opcode::RETURN);
    end_function();
    m_.locals = static_cast<std::uint8_t>(std::max<int>(m_.locals, locals_));
    return index;
}

// A value function whose neighbour binder (if any) is at query depth `depth`.
std::uint16_t Lowerer::value_function(std::string name, const ast::Expr& e, int depth) {
    std::uint16_t index = begin_function(std::move(name), ir::FunctionKind::Value);
    int saved_depth = query_depth_;
    query_depth_ = depth + 1;
    line_ = e.location.line;
    expr(e);
    emit(Opcode::RETURN_VALUE);
    query_depth_ = saved_depth;
    end_function();
    return index;
}

// ---------------------------------------------------------------- statements

void Lowerer::block(const ast::Block& body) {
    std::size_t mark = bindings_.size();
    for (const auto& s : body) {
        statement(s);
    }
    bindings_.resize(mark);
}

void Lowerer::statement(const ast::Stmt& s) {
    line_ = s.location.line;
    std::visit(
        [&](const auto& node) {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::Let>) {
                expr(*node.value);
                int local = locals_++;
                emit(Opcode::LOCAL_SET, local);
                bindings_.push_back({node.name.text, {Binding::Kind::Local, local}});
            } else if constexpr (std::is_same_v<T, ast::If>) {
                int end = new_label();
                for (std::size_t i = 0; i < node.branches.size(); ++i) {
                    const auto& branch = node.branches[i];
                    int next = new_label();
                    line_ = branch.condition->location.line;
                    expr(*branch.condition);
                    emit(Opcode::JUMP_IF_FALSE, next);
                    block(branch.body);
                    if (i + 1 < node.branches.size() || node.otherwise) {
                        emit(Opcode::JUMP, end); // else the end is the very next instruction
                    }
                    place(next);
                }
                if (node.otherwise) {
                    block(*node.otherwise);
                }
                place(end);
            } else if constexpr (std::is_same_v<T, ast::Assign>) {
                expr(*node.value);
                const Symbol& target = symbol(node.target.text);
                std::uint16_t slot = target.kind == SymbolKind::State ? state_slot_[target.index]
                                                                      : relay_slot_[target.index];
                emit(Opcode::STORE, slot);
            } else if constexpr (std::is_same_v<T, ast::SetPort>) {
                int end = symbol(node.port.text).index * 2 + (node.end == ast::PortEnd::Out);
                emit(node.open ? Opcode::PORT_OPEN : Opcode::PORT_CLOSE, end);
            } else if constexpr (std::is_same_v<T, ast::SetSource>) {
                emit(node.become ? Opcode::SOURCE_BECOME : Opcode::SOURCE_STOP,
                     symbol(node.gradient.text).index);
            } else if constexpr (std::is_same_v<T, ast::Handover>) {
                expr(*node.target);
                emit(Opcode::HANDOVER, symbol(node.gradient.text).index);
            } else if constexpr (std::is_same_v<T, ast::Send>) {
                expr(*node.target);
                for (const auto& a : node.arguments) {
                    expr(*a);
                }
                emit(Opcode::SEND, symbol(node.message.text).index);
            } else if constexpr (std::is_same_v<T, ast::Broadcast>) {
                for (const auto& a : node.arguments) {
                    expr(*a);
                }
                emit(Opcode::BROADCAST, symbol(node.message.text).index, class_mask(node.classes));
            } else if constexpr (std::is_same_v<T, ast::Move>) {
                static const char* names[] = {"springs", "search", "random_walk", "explore",
                                              "halt"};
                int motion = 0;
                while (node.motion.text != names[motion]) {
                    ++motion;
                }
                emit(Opcode::MOVE, motion);
            }
        },
        s.node);
}

// ---------------------------------------------------------------- expressions

void Lowerer::agent_slot(std::uint16_t slot, const View& view) {
    if (view.subject) {
        view.subject();
        emit(Opcode::NFIELD, slot);
    } else {
        emit(Opcode::LOAD, slot);
    }
}

void Lowerer::def(int index, const View& view) {
    // A def is expanded where it is used; it sees globals only.
    auto saved = std::move(bindings_);
    bindings_.clear();
    expr(*g_.defs[index].value, view);
    bindings_ = std::move(saved);
}

void Lowerer::bound_value(const std::string& name) {
    const Binding* b = binding(name);
    assert(b && "the checker binds every neighbour name");
    emit_binding(*b);
}

void Lowerer::emit_binding(Binding b) {
    switch (b.kind) {
    case Binding::Kind::Local:
        emit(Opcode::LOCAL_GET, b.index);
        break;
    case Binding::Kind::Current:
        emit(Opcode::CURRENT, b.index);
        break;
    case Binding::Kind::Sender:
        emit(Opcode::SENDER);
        break;
    case Binding::Kind::Field:
        emit(Opcode::FIELD, b.index);
        break;
    }
}

void Lowerer::name(const ast::Identifier& id, const View& view) {
    if (binding(id.text)) {
        bound_value(id.text); // locals, fields and binders all push their value this way
        return;
    }
    const Symbol& s = symbol(id.text);
    switch (s.kind) {
    case SymbolKind::Param:
        emit(Opcode::PARAM, s.index);
        break;
    case SymbolKind::State:
        agent_slot(state_slot_[s.index], view);
        break;
    case SymbolKind::Relay:
        agent_slot(relay_slot_[s.index], view);
        break;
    case SymbolKind::Gradient:
        agent_slot(value_slot_[s.index], view);
        break;
    case SymbolKind::Def:
        def(s.index, view);
        break;
    case SymbolKind::EnumMember:
        emit(Opcode::PUSH, s.member);
        break;
    case SymbolKind::Phase:
        emit(Opcode::PUSH, s.index);
        break;
    default:
        assert(false && "the checker refuses other names as values");
    }
}

void Lowerer::member(const ast::Member& m) {
    // Resolved now: a def expanded for this neighbour no longer sees the binding by name.
    View neighbour{[this, subject = *binding(m.subject.text)] { emit_binding(subject); }};
    if (m.member.text == "dist" || m.member.text == "angle") {
        bound_value(m.subject.text);
        emit(m.member.text == "dist" ? Opcode::NDIST : Opcode::NANGLE);
        return;
    }
    name(m.member, neighbour);
}

std::uint8_t Lowerer::link_selector(const ast::Expr& port) const {
    if (auto* n = std::get_if<ast::Name>(&port.node)) {
        return static_cast<std::uint8_t>(isa::link_any_end_of | symbol(n->name.text).index);
    }
    const auto& p = std::get<ast::PortStateRef>(port.node);
    return static_cast<std::uint8_t>(symbol(p.port.text).index * 2 + (p.end == ast::PortEnd::Out));
}

void Lowerer::call(const ast::Call& c, const View& view) {
    const std::string& f = c.callee.text;
    if (f == "is_source") {
        const auto& g = std::get<ast::Name>(c.arguments[0]->node);
        agent_slot(source_slot_[symbol(g.name.text).index], view);
        return;
    }
    if (f == "linked") {
        expr(*c.arguments[0], view);
        emit(Opcode::LINKED,
             c.arguments.size() == 2 ? link_selector(*c.arguments[1]) : isa::any_port);
        return;
    }
    for (const auto& a : c.arguments) {
        expr(*a, view);
    }
    bool hops = false;
    for (const auto& a : c.arguments) {
        hops = hops || a->type.kind == ast::TypeKind::Hops;
    }
    if (f == "abs") {
        emit(hops ? Opcode::HABS : Opcode::ABS);
    } else if (f == "min") {
        emit(hops ? Opcode::HMIN : Opcode::MIN);
    } else if (f == "max") {
        emit(hops ? Opcode::HMAX : Opcode::MAX);
    } else if (f == "defined") {
        emit(Opcode::DEFINED);
    } else if (f == "defined_or") {
        emit(Opcode::DEFINED_OR);
    } else if (f == "random") {
        emit(Opcode::RANDOM);
    }
}

void Lowerer::query(const ast::Query& q, std::uint32_t line) {
    int depth = query_depth_;
    bindings_.push_back({q.binder.text, {Binding::Kind::Current, depth}});
    std::uint16_t filter = isa::no_function;
    std::uint16_t value = isa::no_function;
    std::string base = fn().name + ".query" + std::to_string(fn().code.size());
    if (q.filter) {
        filter = value_function(base + ".where", *q.filter, depth);
    }
    if (q.value) {
        value = value_function(base + ".value", *q.value, depth);
    }
    bindings_.pop_back();
    line_ = line;
    Instr instr{Opcode::QUERY,
                static_cast<std::int32_t>(q.quantifier),
                class_mask(q.classes),
                filter,
                value,
                static_cast<std::uint8_t>(depth),
                line};
    fn().code.push_back(instr);
}

void Lowerer::binary(const ast::Binary& b, const View& view) {
    const ast::BinaryOperator& op = ast::binary_operator(b.op);
    if (op.kind == ast::OperatorKind::Logical) {
        int end = new_label();
        expr(*b.left, view);
        emit(op.opcode, end); // the short-circuit jump
        expr(*b.right, view);
        place(end);
        return;
    }
    expr(*b.left, view);
    expr(*b.right, view);
    bool hops =
        b.left->type.kind == ast::TypeKind::Hops || b.right->type.kind == ast::TypeKind::Hops;
    emit(hops ? op.hops_opcode : op.opcode);
}

void Lowerer::expr(const ast::Expr& e, const View& view) {
    std::visit(
        [&](const auto& node) {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::IntLiteral>) {
                emit(Opcode::PUSH, static_cast<std::int32_t>(node.value));
            } else if constexpr (std::is_same_v<T, ast::RealLiteral>) {
                emit(Opcode::PUSH, static_cast<std::int32_t>(node.thousandths));
            } else if constexpr (std::is_same_v<T, ast::BoolLiteral>) {
                emit(Opcode::PUSH, node.value ? 1 : 0);
            } else if constexpr (std::is_same_v<T, ast::KeywordLiteral>) {
                static const std::int32_t values[] = {isa::undefined_value, isa::nobody, 1, 2, 0};
                emit(Opcode::PUSH, values[static_cast<int>(node.keyword)]);
            } else if constexpr (std::is_same_v<T, ast::PhaseValue>) {
                emit(Opcode::PHASE);
            } else if constexpr (std::is_same_v<T, ast::Name>) {
                name(node.name, view);
            } else if constexpr (std::is_same_v<T, ast::Member>) {
                member(node);
            } else if constexpr (std::is_same_v<T, ast::PortStateRef>) {
                const ir::Port& port = m_.ports[symbol(node.port.text).index];
                std::uint16_t slot = node.end == ast::PortEnd::In ? port.in_slot : port.out_slot;
                if (node.subject) {
                    bound_value(node.subject->text);
                    emit(Opcode::NFIELD, slot);
                } else {
                    agent_slot(slot, view);
                }
            } else if constexpr (std::is_same_v<T, ast::Call>) {
                call(node, view);
            } else if constexpr (std::is_same_v<T, ast::MethodCall>) {
                const auto& g = std::get<ast::Name>(node.arguments[0]->node);
                bound_value(node.subject.text);
                emit(Opcode::NFIELD, source_slot_[symbol(g.name.text).index]);
            } else if constexpr (std::is_same_v<T, ast::Query>) {
                query(node, e.location.line);
            } else if constexpr (std::is_same_v<T, ast::Unary>) {
                expr(*node.operand, view);
                if (node.op == ast::UnaryOp::Not) {
                    emit(Opcode::NOT);
                } else {
                    emit(node.operand->type.kind == ast::TypeKind::Hops ? Opcode::HNEG
                                                                        : Opcode::NEG);
                }
            } else if constexpr (std::is_same_v<T, ast::Binary>) {
                binary(node, view);
            } else {
                static_assert(std::is_same_v<T, ast::IsClass>);
                expr(*node.subject, view);
                emit(Opcode::IS_CLASS, symbol(node.class_name.text).index);
            }
        },
        e.node);
}

// ---------------------------------------------------------------- the whole genome

ir::Module Lowerer::run() {
    lay_out_slots();
    tables();
    m_.functions.reserve(64);
    for (std::size_t i = 0; i < g_.classes.size(); ++i) {
        const auto& c = g_.classes[i];
        bindings_.push_back({c.binder.text, {Binding::Kind::Current, 0}});
        std::uint16_t condition = value_function("class " + c.name.text, *c.condition, 0);
        bindings_.pop_back();
        const auto& spring = c.springs.front();
        ir::NeighbourClass out{
            c.name.text, condition, !c.messages.empty(), spring.stiffness != nullptr, {}, {}};
        if (out.spring) {
            out.stiffness = spring_operand(spring.stiffness);
            out.length = spring_operand(spring.length);
        }
        m_.classes.push_back(out);
    }
    for (std::size_t i = 0; i < g_.gradients.size(); ++i) {
        const auto& gradient = g_.gradients[i];
        ir::Gradient out{gradient.name.text,
                         value_slot_[i],
                         source_slot_[i],
                         gradient.link_port.has_value(),
                         0,
                         0,
                         isa::no_function,
                         static_cast<std::int32_t>(c_.gradient_limits[i])};
        if (gradient.link_port) {
            out.port = static_cast<std::uint8_t>(symbol(gradient.link_port->text).index);
        } else {
            out.classes = class_mask(gradient.classes);
        }
        if (gradient.filter) {
            bindings_.push_back({"n", {Binding::Kind::Current, 0}});
            out.filter =
                value_function("gradient " + gradient.name.text + ".where", *gradient.filter, 0);
            bindings_.pop_back();
        }
        m_.gradients.push_back(out);
    }
    m_.init_role.assign(g_.roles.size(), isa::no_function);
    for (const auto& init : g_.inits) {
        line_ = init.location.line;
        if (init.role) {
            m_.init_role[symbol(init.role->text).index] =
                body_function("init " + init.role->text, init.body);
        } else {
            m_.init_all = body_function("init", init.body);
        }
    }
    for (const auto& rule : g_.rules) {
        line_ = rule.name.location.line;
        std::uint8_t phase = rule.phase ? static_cast<std::uint8_t>(symbol(rule.phase->text).index)
                                        : ir::every_phase;
        m_.rules.push_back(
            {rule.name.text, body_function("rule " + rule.name.text, rule.body), phase});
    }
    for (const auto& h : g_.handlers) {
        line_ = h.location.line;
        const Symbol& message = symbol(h.message.text);
        for (std::size_t i = 0; i < h.parameters.size(); ++i) {
            bindings_.push_back(
                {h.parameters[i].text, {Binding::Kind::Field, static_cast<int>(i)}});
        }
        if (h.sender) {
            bindings_.push_back({h.sender->text, {Binding::Kind::Sender, 0}});
        }
        std::uint8_t phase =
            h.phase ? static_cast<std::uint8_t>(symbol(h.phase->text).index) : ir::every_phase;
        std::uint16_t function = body_function("on " + h.message.text, h.body);
        bindings_.clear();
        m_.handlers.push_back({static_cast<std::uint8_t>(message.index), phase, function});
    }
    m_.enter_phase.assign(g_.phases.size(), isa::no_function);
    for (const auto& enter : g_.enters) {
        line_ = enter.location.line;
        m_.enter_phase[symbol(enter.phase.text).index] =
            body_function("on enter " + enter.phase.text, enter.body);
    }
    return std::move(m_);
}

} // namespace

ir::Module lower_genome(const ast::Genome& genome, const CheckedGenome& checked,
                        const std::string& source_text) {
    return Lowerer(genome, checked, source_text).run();
}

} // namespace devo
