// The checked AST as text, one node per line with its location and type: devo build --emit=ast.
#include "compiler/ast_dump.h"

#include <fmt/format.h>

namespace devo {

namespace {

class Dumper {
  public:
    std::string out;

    void genome(const ast::Genome& g);

  private:
    void line(int depth, const std::string& text, Location at) {
        out += fmt::format("{:{}}{} @{}:{}\n", "", depth * 2, text, at.line, at.column);
    }
    void expr(int depth, const ast::Expr& e);
    void block(int depth, const ast::Block& b);
    void statement(int depth, const ast::Stmt& s);
    std::string type(const ast::Type& t) const;
    std::string names(const std::vector<ast::Identifier>& ids) const {
        std::string s;
        for (const auto& id : ids) {
            s += (s.empty() ? "" : ", ") + id.text;
        }
        return s;
    }
    const ast::Genome* g_ = nullptr;
};

std::string Dumper::type(const ast::Type& t) const {
    switch (t.kind) {
    case ast::TypeKind::Error:
        return "error";
    case ast::TypeKind::Int:
        return "int";
    case ast::TypeKind::Real:
        return "real";
    case ast::TypeKind::Bool:
        return "bool";
    case ast::TypeKind::Enum:
        return t.enum_index >= 0 ? g_->enums[t.enum_index].name.text : "enum";
    case ast::TypeKind::Hops:
        return "hops";
    case ast::TypeKind::PortState:
        return "port-state";
    case ast::TypeKind::Neighbour:
        return "neighbour";
    case ast::TypeKind::Phase:
        return "phase";
    }
    return "?";
}

void Dumper::expr(int depth, const ast::Expr& e) {
    static const char* quantifiers[] = {"exists", "count", "min", "max", "argmin", "argmax"};
    std::string t = " : " + type(e.type);
    std::visit(
        [&](const auto& node) {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::IntLiteral>) {
                line(depth, fmt::format("int {}{}", node.value, t), e.location);
            } else if constexpr (std::is_same_v<T, ast::RealLiteral>) {
                line(depth, fmt::format("real {}/1000{}", node.thousandths, t), e.location);
            } else if constexpr (std::is_same_v<T, ast::BoolLiteral>) {
                line(depth, fmt::format("bool {}{}", node.value, t), e.location);
            } else if constexpr (std::is_same_v<T, ast::KeywordLiteral>) {
                static const char* words[] = {"undefined", "nobody", "open", "busy", "closed"};
                line(depth, fmt::format("{}{}", words[static_cast<int>(node.keyword)], t),
                     e.location);
            } else if constexpr (std::is_same_v<T, ast::PhaseValue>) {
                line(depth, "phase" + t, e.location);
            } else if constexpr (std::is_same_v<T, ast::Name>) {
                line(depth, fmt::format("name {}{}", node.name.text, t), e.location);
            } else if constexpr (std::is_same_v<T, ast::Member>) {
                line(depth, fmt::format("member {}.{}{}", node.subject.text, node.member.text, t),
                     e.location);
            } else if constexpr (std::is_same_v<T, ast::PortStateRef>) {
                line(depth,
                     fmt::format("port {}{}.{}{}", node.subject ? node.subject->text + "." : "",
                                 node.port.text, node.end == ast::PortEnd::In ? "in" : "out", t),
                     e.location);
            } else if constexpr (std::is_same_v<T, ast::Call>) {
                line(depth, fmt::format("call {}{}", node.callee.text, t), e.location);
                for (const auto& a : node.arguments) {
                    expr(depth + 1, *a);
                }
            } else if constexpr (std::is_same_v<T, ast::MethodCall>) {
                line(depth, fmt::format("method {}.{}{}", node.subject.text, node.method.text, t),
                     e.location);
                for (const auto& a : node.arguments) {
                    expr(depth + 1, *a);
                }
            } else if constexpr (std::is_same_v<T, ast::Query>) {
                line(depth,
                     fmt::format("query {} {}{}{}", quantifiers[static_cast<int>(node.quantifier)],
                                 node.binder.text,
                                 node.classes.empty() ? "" : " in " + names(node.classes), t),
                     e.location);
                if (node.filter) {
                    line(depth + 1, "where", node.filter->location);
                    expr(depth + 2, *node.filter);
                }
                if (node.value) {
                    line(depth + 1, "value", node.value->location);
                    expr(depth + 2, *node.value);
                }
            } else if constexpr (std::is_same_v<T, ast::Unary>) {
                line(depth, fmt::format("{}{}", node.op == ast::UnaryOp::Not ? "not" : "negate", t),
                     e.location);
                expr(depth + 1, *node.operand);
            } else if constexpr (std::is_same_v<T, ast::Binary>) {
                line(depth, fmt::format("binary {}{}", ast::binary_operator(node.op).symbol, t),
                     e.location);
                expr(depth + 1, *node.left);
                expr(depth + 1, *node.right);
            } else {
                static_assert(std::is_same_v<T, ast::IsClass>);
                line(depth, fmt::format("is {}{}", node.class_name.text, t), e.location);
                expr(depth + 1, *node.subject);
            }
        },
        e.node);
}

void Dumper::statement(int depth, const ast::Stmt& s) {
    std::visit(
        [&](const auto& node) {
            using T = std::decay_t<decltype(node)>;
            if constexpr (std::is_same_v<T, ast::Let>) {
                line(depth, "let " + node.name.text, s.location);
                expr(depth + 1, *node.value);
            } else if constexpr (std::is_same_v<T, ast::If>) {
                line(depth, "if", s.location);
                for (const auto& branch : node.branches) {
                    line(depth + 1, "branch", branch.condition->location);
                    expr(depth + 2, *branch.condition);
                    block(depth + 2, branch.body);
                }
                if (node.otherwise) {
                    line(depth + 1, "else", s.location);
                    block(depth + 2, *node.otherwise);
                }
            } else if constexpr (std::is_same_v<T, ast::Assign>) {
                line(depth, "assign " + node.target.text, s.location);
                expr(depth + 1, *node.value);
            } else if constexpr (std::is_same_v<T, ast::SetPort>) {
                line(depth,
                     fmt::format("{} {}.{}", node.open ? "open" : "close", node.port.text,
                                 node.end == ast::PortEnd::In ? "in" : "out"),
                     s.location);
            } else if constexpr (std::is_same_v<T, ast::SetSource>) {
                line(depth,
                     fmt::format("{} source {}", node.become ? "become" : "stop",
                                 node.gradient.text),
                     s.location);
            } else if constexpr (std::is_same_v<T, ast::Handover>) {
                line(depth, "handover " + node.gradient.text, s.location);
                expr(depth + 1, *node.target);
            } else if constexpr (std::is_same_v<T, ast::Send>) {
                line(depth, "send " + node.message.text, s.location);
                for (const auto& a : node.arguments) {
                    expr(depth + 1, *a);
                }
                line(depth + 1, "to", node.target->location);
                expr(depth + 2, *node.target);
            } else if constexpr (std::is_same_v<T, ast::Broadcast>) {
                line(depth,
                     "broadcast " + node.message.text +
                         (node.classes.empty() ? "" : " over " + names(node.classes)),
                     s.location);
                for (const auto& a : node.arguments) {
                    expr(depth + 1, *a);
                }
            } else {
                static_assert(std::is_same_v<T, ast::Move>);
                line(depth, "move " + node.motion.text, s.location);
            }
        },
        s.node);
}

void Dumper::block(int depth, const ast::Block& b) {
    for (const auto& s : b) {
        statement(depth, s);
    }
}

void Dumper::genome(const ast::Genome& g) {
    g_ = &g;
    line(0, "genome " + g.name.text, g.name.location);
    for (const auto& p : g.params) {
        line(1, "param " + p.name.text, p.name.location);
        expr(2, *p.value);
    }
    for (const auto& e : g.enums) {
        line(1, fmt::format("enum {} {{ {} }}", e.name.text, names(e.members)), e.name.location);
    }
    for (const auto& s : g.states) {
        line(1, fmt::format("{} state {}", s.broadcast ? "broadcast" : "private", s.name.text),
             s.name.location);
    }
    for (const auto& r : g.relays) {
        line(1,
             fmt::format("relay {} over {} by {}", r.name.text, names(r.classes),
                         r.by_max ? "max" : "min"),
             r.name.location);
    }
    for (const auto& d : g.defs) {
        line(1, "def " + d.name.text, d.name.location);
        expr(2, *d.value);
    }
    for (const auto& p : g.ports) {
        line(1, "port " + p.name.text, p.name.location);
    }
    for (const auto& gr : g.gradients) {
        line(1,
             fmt::format("gradient {} over {}", gr.name.text,
                         gr.link_port ? "link " + gr.link_port->text : names(gr.classes)),
             gr.name.location);
        if (gr.filter) {
            expr(2, *gr.filter);
        }
    }
    for (const auto& c : g.classes) {
        line(1,
             fmt::format("class {}({}){}", c.name.text, c.binder.text,
                         c.messages.empty() ? "" : " messages"),
             c.name.location);
        expr(2, *c.condition);
    }
    for (const auto& m : g.messages) {
        std::string fields;
        for (const auto& f : m.fields) {
            fields += (fields.empty() ? "" : ", ") + f.name.text;
        }
        line(1, fmt::format("message {}({})", m.name.text, fields), m.name.location);
    }
    if (!g.phases.empty()) {
        line(1, "phases " + names(g.phases), g.phases.front().location);
    }
    if (!g.roles.empty()) {
        line(1, "roles " + names(g.roles), g.roles.front().location);
    }
    for (const auto& i : g.inits) {
        line(1, "init" + (i.role ? " " + i.role->text : std::string()), i.location);
        block(2, i.body);
    }
    for (const auto& r : g.rules) {
        line(1, "rule " + r.name.text + (r.phase ? " in " + r.phase->text : std::string()),
             r.name.location);
        block(2, r.body);
    }
    for (const auto& h : g.handlers) {
        line(1,
             fmt::format("on {}({}){}", h.message.text, names(h.parameters),
                         h.sender ? " from " + h.sender->text : ""),
             h.location);
        block(2, h.body);
    }
    for (const auto& e : g.enters) {
        line(1, "on enter " + e.phase.text, e.location);
        block(2, e.body);
    }
}

} // namespace

std::string dump_ast(const ast::Genome& genome) {
    Dumper d;
    d.genome(genome);
    return d.out;
}

} // namespace devo
