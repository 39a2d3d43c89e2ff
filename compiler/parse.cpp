// Parsing a genome: input screening, the ANTLR4 parser, and the parse tree -> AST conversion.
#include "compiler/parse.h"

#include "GenomeLexer.h"
#include "GenomeParser.h"

#include <antlr4-runtime.h>

#include <limits>

namespace devo {

using grammar::GenomeLexer;
using grammar::GenomeParser;

namespace {

// ---------------------------------------------------------------- screening the raw text

// Refuses text that the lexer cannot take: invalid UTF-8 and unterminated block comments.
bool screen_text(const SourceFile& source, Diagnostics& diagnostics) {
    std::string_view text = source.text();
    for (std::size_t i = 0; i < text.size();) {
        std::size_t length = utf8_sequence_length(text, i);
        if (length == 0) {
            diagnostics.error(source.location_of(i), "invalid-utf8",
                              "invalid UTF-8 byte 0x{:02X}; genome files must be UTF-8 text",
                              static_cast<unsigned char>(text[i]));
            return false;
        }
        i += length;
    }
    for (std::size_t i = 0; i + 1 < text.size(); ++i) {
        if (text[i] == '/' && text[i + 1] == '/') {
            i = text.find('\n', i);
            if (i == std::string_view::npos) {
                break;
            }
        } else if (text[i] == '/' && text[i + 1] == '*') {
            std::size_t end = text.find("*/", i + 2);
            if (end == std::string_view::npos) {
                diagnostics.error(source.location_of(i), "unterminated-comment",
                                  "comment opened here is never closed with '*/'");
                return false;
            }
            i = end + 1;
        }
    }
    return true;
}

Location location_of(const antlr4::Token* token) {
    return {static_cast<std::uint32_t>(token->getLine()),
            static_cast<std::uint32_t>(token->getCharPositionInLine() + 1)};
}

// A stray character as a person would name it.
std::string describe_stray(const std::string& text) {
    unsigned char first = text.empty() ? 0 : static_cast<unsigned char>(text[0]);
    if (first >= 0x80) {
        return fmt::format("non-ASCII character '{}' (only comments may hold non-ASCII text)",
                           text);
    }
    if (first < 0x20 || first == 0x7F) {
        return fmt::format("control character 0x{:02X}", first);
    }
    switch (first) {
    case '&':
        return "character '&' (write 'and')";
    case '|':
        return "character '|' (write 'or')";
    case '!':
        return "character '!' (write 'not', or '!=' to compare)";
    case '#':
        return "character '#' (comments start with '//')";
    default:
        return fmt::format("character '{}'", text);
    }
}

// Refuses stray characters and nesting deep enough to exhaust the parser's stack.
bool screen_tokens(antlr4::CommonTokenStream& tokens, Diagnostics& diagnostics) {
    bool ok = true;
    int depth = 0;
    int prefix_run = 0;
    int statement_tokens = 0;
    antlr4::Token* previous_stray = nullptr;
    for (antlr4::Token* token : tokens.getTokens()) {
        std::size_t type = token->getType();
        bool repeated =
            previous_stray && previous_stray->getLine() == token->getLine() &&
            previous_stray->getCharPositionInLine() + 1 == token->getCharPositionInLine() &&
            previous_stray->getText() == token->getText();
        previous_stray = type == GenomeLexer::STRAY ? token : nullptr;
        if (type == GenomeLexer::STRAY && repeated) {
            continue; // '&&' is one mistake, not two
        }
        if (type == GenomeLexer::STRAY) {
            diagnostics.error(location_of(token), "stray-character", "unexpected {}",
                              describe_stray(token->getText()));
            ok = false;
            if (diagnostics.at_limit()) {
                return false;
            }
            continue;
        }
        std::string text = type == antlr4::Token::EOF ? "" : token->getText();
        if (text == "(" || text == "{") {
            ++depth;
        } else if ((text == ")" || text == "}") && depth > 0) {
            --depth;
        }
        prefix_run = (text == "not" || text == "-") ? prefix_run + 1 : 0;
        statement_tokens = (text == ";" || text == "{" || text == "}") ? 0 : statement_tokens + 1;
        if (statement_tokens > max_statement_tokens) {
            diagnostics.error(location_of(token), "statement-too-long",
                              "a statement or declaration longer than {} tokens; split it",
                              max_statement_tokens);
            return false;
        }
        if (depth > max_nesting_depth || prefix_run > max_nesting_depth) {
            diagnostics.error(location_of(token), "nesting-too-deep",
                              "nesting deeper than {} levels; split the expression",
                              max_nesting_depth);
            return false;
        }
    }
    return ok;
}

// ---------------------------------------------------------------- syntax errors

// Names a token kind for a person: keywords and punctuation quoted, the rest described.
std::string token_kind_name(const antlr4::dfa::Vocabulary& vocabulary, std::size_t type) {
    switch (type) {
    case antlr4::Token::EOF:
        return "end of file";
    case GenomeLexer::IDENT:
        return "a name";
    case GenomeLexer::INT:
        return "an integer";
    case GenomeLexer::REAL:
        return "a real number";
    default:
        return vocabulary.getDisplayName(type);
    }
}

std::string describe_token(const antlr4::Token* token) {
    if (token->getType() == antlr4::Token::EOF) {
        return "end of file";
    }
    std::string text = token->getText();
    if (text.size() > 40) {
        text = text.substr(0, 37) + "...";
    }
    return fmt::format("'{}'", text);
}

// Describes an expected-token set briefly: a category when it is large, else the list.
std::string describe_expected(const antlr4::dfa::Vocabulary& vocabulary,
                              const antlr4::misc::IntervalSet& expected) {
    auto has = [&](const char* literal) {
        for (std::size_t type : expected.toList()) {
            if (vocabulary.getLiteralName(type) == fmt::format("'{}'", literal)) {
                return true;
            }
        }
        return false;
    };
    if (has("param") && has("rule")) {
        return "a declaration (param, state, port, gradient, class, rule, ...)";
    }
    if (has("let") && has("if")) {
        return has("}") ? "a statement or '}'" : "a statement";
    }
    if (expected.contains(static_cast<std::size_t>(GenomeLexer::INT)) &&
        expected.contains(static_cast<std::size_t>(GenomeLexer::IDENT))) {
        return "an expression";
    }
    std::vector<std::string> names;
    for (std::size_t type : expected.toList()) {
        names.push_back(token_kind_name(vocabulary, type));
    }
    if (names.empty()) {
        return "something else";
    }
    if (names.size() > 6) {
        names.resize(6);
        names.push_back("...");
    }
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        out += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
        out += names[i];
    }
    return out;
}

// Reports ANTLR's syntax errors through our diagnostics with messages that name what was
// expected; recovery stays ANTLR's, so several errors are found in one run.
class SyntaxErrorReporter : public antlr4::DefaultErrorStrategy {
  public:
    explicit SyntaxErrorReporter(Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

  protected:
    void reportNoViableAlternative(antlr4::Parser* parser,
                                   const antlr4::NoViableAltException& e) override {
        report(parser, e.getOffendingToken(), parser->getExpectedTokens());
    }
    void reportInputMismatch(antlr4::Parser* parser,
                             const antlr4::InputMismatchException& e) override {
        report(parser, e.getOffendingToken(), e.getExpectedTokens());
    }
    void reportFailedPredicate(antlr4::Parser* parser,
                               const antlr4::FailedPredicateException& e) override {
        report(parser, e.getOffendingToken(), parser->getExpectedTokens());
    }
    void reportUnwantedToken(antlr4::Parser* parser) override {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        report(parser, parser->getCurrentToken(), getExpectedTokens(parser));
    }
    void reportMissingToken(antlr4::Parser* parser) override {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        report(parser, parser->getCurrentToken(), getExpectedTokens(parser));
    }

  private:
    void report(antlr4::Parser* parser, antlr4::Token* found,
                const antlr4::misc::IntervalSet& expected) {
        // After one syntax error, ANTLR's recovery often trips over the rest of the same
        // construct; errors within the next two lines are taken as that cascade.
        std::size_t line = found->getLine();
        if (last_line_ != 0 && line <= last_line_ + 2) {
            return;
        }
        last_line_ = line;
        const auto& vocabulary = parser->getVocabulary();
        std::string wanted = describe_expected(vocabulary, expected);
        auto* stream = parser->getTokenStream();
        // A missing ';', ')' or '}' belongs just after the token before it, as in clang.
        bool closing =
            expected.size() == 1 && (wanted == "';'" || wanted == "')'" || wanted == "'}'");
        if (closing && found->getTokenIndex() > 0) {
            antlr4::Token* before = stream->get(found->getTokenIndex() - 1);
            Location after = location_of(before);
            after.column += static_cast<std::uint32_t>(count_code_points(before->getText()));
            diagnostics_.error(after, "syntax", "expected {} after {}", wanted,
                               describe_token(before));
            return;
        }
        bool in_condition =
            wanted.find("'{'") != std::string::npos || wanted.find("'=='") != std::string::npos;
        std::string hint =
            found->getText() == "=" && in_condition ? " ('=' assigns; compare with '==')" : "";
        diagnostics_.error(location_of(found), "syntax", "expected {}, found {}{}", wanted,
                           describe_token(found), hint);
    }

    Diagnostics& diagnostics_;
    std::size_t last_line_ = 0;
};

// ---------------------------------------------------------------- parse tree -> AST

class AstBuilder {
  public:
    explicit AstBuilder(Diagnostics& diagnostics) : diagnostics_(diagnostics) {}

    ast::Genome genome(GenomeParser::GenomeFileContext* file);

  private:
    using P = GenomeParser;

    ast::Identifier identifier(antlr4::Token* token) {
        return {token->getText(), location_of(token)};
    }
    ast::Identifier identifier(antlr4::tree::TerminalNode* node) {
        return identifier(node->getSymbol());
    }
    std::vector<ast::Identifier>
    identifiers(const std::vector<antlr4::tree::TerminalNode*>& nodes) {
        std::vector<ast::Identifier> out;
        for (auto* node : nodes) {
            out.push_back(identifier(node));
        }
        return out;
    }
    std::vector<ast::Identifier> class_list(P::ClassListContext* list) {
        return list ? identifiers(list->IDENT()) : std::vector<ast::Identifier>{};
    }

    void declaration(P::DeclarationContext* d, ast::Genome& g);
    ast::TypeSpec type_spec(P::TypeSpecContext* t);
    ast::NeighbourClass neighbour_class(P::ClassDeclContext* c);
    ast::Gradient gradient(P::GradientDeclContext* d);
    ast::Handler handler(P::HandlerDeclContext* h);

    ast::Block block(P::BlockContext* b);
    ast::Stmt statement(P::StatementContext* s);
    ast::If if_statement(P::IfStatementContext* s);
    std::vector<ast::ExprPtr> arguments(P::ArgumentsContext* a);

    ast::ExprPtr expr(P::ExprContext* e);
    ast::ExprPtr expr_node(P::ExprContext* e);
    ast::ExprPtr primary(P::PrimaryContext* p);
    ast::ExprPtr literal(P::PrimaryContext* p);
    ast::ExprPtr make(Location at, auto node) {
        auto out = std::make_unique<ast::Expr>();
        out->location = at;
        out->node = std::move(node);
        return out;
    }
    ast::ExprPtr optional_expr(P::ExprContext* e) { return e ? expr(e) : nullptr; }

    Diagnostics& diagnostics_;
    int depth_ = 0;
    bool depth_reported_ = false;
};

ast::Genome AstBuilder::genome(GenomeParser::GenomeFileContext* file) {
    ast::Genome g;
    g.name = identifier(file->genomeHeader()->name);
    for (auto* d : file->declaration()) {
        declaration(d, g);
    }
    return g;
}

void AstBuilder::declaration(P::DeclarationContext* d, ast::Genome& g) {
    if (auto* p = d->paramDecl()) {
        g.params.push_back({identifier(p->name), type_spec(p->typeSpec()), expr(p->value)});
    } else if (auto* e = d->enumDecl()) {
        auto names = identifiers(e->IDENT());
        ast::Enum decl{names.front(), {names.begin() + 1, names.end()}};
        g.enums.push_back(std::move(decl));
    } else if (auto* s = d->stateDecl()) {
        bool broadcast = s->visibility && s->visibility->getText() == "broadcast";
        g.states.push_back(
            {identifier(s->name), type_spec(s->typeSpec()), optional_expr(s->init), broadcast});
    } else if (auto* r = d->relayDecl()) {
        g.relays.push_back({identifier(r->name), type_spec(r->typeSpec()), optional_expr(r->init),
                            class_list(r->classList()), r->combine->getText() == "max"});
    } else if (auto* def = d->defDecl()) {
        g.defs.push_back({identifier(def->name), expr(def->value)});
    } else if (auto* port = d->portDecl()) {
        g.ports.push_back({identifier(port->name), optional_expr(port->capacity)});
    } else if (auto* gradient_decl = d->gradientDecl()) {
        g.gradients.push_back(gradient(gradient_decl));
    } else if (auto* c = d->classDecl()) {
        g.classes.push_back(neighbour_class(c));
    } else if (auto* m = d->messageDecl()) {
        ast::Message message{identifier(m->name), {}};
        for (auto* f : m->field()) {
            message.fields.push_back({identifier(f->name), type_spec(f->typeSpec())});
        }
        g.messages.push_back(std::move(message));
    } else if (auto* phase = d->phaseDecl()) {
        for (auto& name : identifiers(phase->IDENT())) {
            g.phases.push_back(std::move(name));
        }
    } else if (auto* role = d->roleDecl()) {
        for (auto& name : identifiers(role->IDENT())) {
            g.roles.push_back(std::move(name));
        }
    } else if (auto* init = d->initBlock()) {
        std::optional<ast::Identifier> role_name;
        if (init->role) {
            role_name = identifier(init->role);
        }
        g.inits.push_back({location_of(init->getStart()), role_name, block(init->block())});
    } else if (auto* rule = d->ruleDecl()) {
        std::optional<ast::Identifier> phase_name;
        if (rule->phase) {
            phase_name = identifier(rule->phase);
        }
        g.rules.push_back({identifier(rule->name), phase_name, block(rule->block())});
    } else if (auto* h = d->handlerDecl()) {
        g.handlers.push_back(handler(h));
    } else if (auto* enter = d->enterDecl()) {
        g.enters.push_back(
            {location_of(enter->getStart()), identifier(enter->phase), block(enter->block())});
    }
}

ast::TypeSpec AstBuilder::type_spec(P::TypeSpecContext* t) {
    ast::TypeSpec spec{};
    spec.location = location_of(t->getStart());
    if (auto* i = dynamic_cast<P::IntTypeContext*>(t)) {
        spec.kind = ast::TypeSpec::Kind::Int;
        spec.low = expr(i->low);
        spec.high = expr(i->high);
    } else if (auto* r = dynamic_cast<P::RealTypeContext*>(t)) {
        spec.kind = ast::TypeSpec::Kind::Real;
        spec.low = expr(r->low);
        spec.high = expr(r->high);
    } else if (dynamic_cast<P::BoolTypeContext*>(t)) {
        spec.kind = ast::TypeSpec::Kind::Bool;
    } else {
        spec.kind = ast::TypeSpec::Kind::Named;
        spec.name = identifier(dynamic_cast<P::EnumTypeContext*>(t)->IDENT());
    }
    return spec;
}

ast::Gradient AstBuilder::gradient(P::GradientDeclContext* d) {
    ast::Gradient out;
    out.name = identifier(d->name);
    if (auto* link = dynamic_cast<P::LinkMediumContext*>(d->medium())) {
        out.link_port = identifier(link->port);
    } else {
        out.classes = class_list(dynamic_cast<P::ClassMediumContext*>(d->medium())->classList());
    }
    out.filter = optional_expr(d->filter);
    out.limit = optional_expr(d->limit);
    return out;
}

ast::NeighbourClass AstBuilder::neighbour_class(P::ClassDeclContext* c) {
    ast::NeighbourClass out;
    out.name = identifier(c->name);
    out.binder = identifier(c->binder);
    out.condition = expr(c->condition);
    for (auto* item : c->classItem()) {
        Location at = location_of(item->getStart());
        if (auto* spring = dynamic_cast<P::SpringItemContext*>(item)) {
            out.springs.push_back({at, expr(spring->stiffness), expr(spring->length)});
        } else if (dynamic_cast<P::NoSpringItemContext*>(item)) {
            out.springs.push_back({at, nullptr, nullptr});
        } else {
            out.messages.push_back(at);
        }
    }
    return out;
}

ast::Handler AstBuilder::handler(P::HandlerDeclContext* h) {
    ast::Handler out;
    out.location = location_of(h->getStart());
    out.message = identifier(h->message);
    for (auto* node : h->IDENT()) {
        antlr4::Token* token = node->getSymbol();
        if (token != h->message && token != h->sender && token != h->phase) {
            out.parameters.push_back(identifier(token));
        }
    }
    if (h->sender) {
        out.sender = identifier(h->sender);
    }
    if (h->phase) {
        out.phase = identifier(h->phase);
    }
    out.body = block(h->block());
    return out;
}

ast::Block AstBuilder::block(P::BlockContext* b) {
    ast::Block out;
    for (auto* s : b->statement()) {
        out.push_back(statement(s));
    }
    return out;
}

ast::PortEnd port_end(antlr4::Token* end) {
    return end->getText() == "in" ? ast::PortEnd::In : ast::PortEnd::Out;
}

ast::Stmt AstBuilder::statement(P::StatementContext* s) {
    ast::Stmt out;
    out.location = location_of(s->getStart());
    if (auto* let = dynamic_cast<P::LetStatementContext*>(s)) {
        out.node = ast::Let{identifier(let->name), expr(let->value)};
    } else if (auto* branch = dynamic_cast<P::IfStatementContext*>(s)) {
        out.node = if_statement(branch);
    } else if (auto* assign = dynamic_cast<P::AssignStatementContext*>(s)) {
        out.node = ast::Assign{identifier(assign->target), expr(assign->value)};
    } else if (auto* open = dynamic_cast<P::OpenStatementContext*>(s)) {
        out.node =
            ast::SetPort{true, identifier(open->portEnd()->port), port_end(open->portEnd()->end)};
    } else if (auto* close = dynamic_cast<P::CloseStatementContext*>(s)) {
        out.node = ast::SetPort{false, identifier(close->portEnd()->port),
                                port_end(close->portEnd()->end)};
    } else if (auto* become = dynamic_cast<P::BecomeSourceStatementContext*>(s)) {
        out.node = ast::SetSource{true, identifier(become->gradient)};
    } else if (auto* stop = dynamic_cast<P::StopSourceStatementContext*>(s)) {
        out.node = ast::SetSource{false, identifier(stop->gradient)};
    } else if (auto* handover = dynamic_cast<P::HandoverStatementContext*>(s)) {
        out.node = ast::Handover{identifier(handover->gradient), expr(handover->target)};
    } else if (auto* send = dynamic_cast<P::SendStatementContext*>(s)) {
        out.node =
            ast::Send{identifier(send->message), arguments(send->arguments()), expr(send->target)};
    } else if (auto* cast = dynamic_cast<P::BroadcastStatementContext*>(s)) {
        out.node = ast::Broadcast{identifier(cast->message), arguments(cast->arguments()),
                                  class_list(cast->classList())};
    } else if (auto* move = dynamic_cast<P::MoveStatementContext*>(s)) {
        out.node = ast::Move{identifier(move->motion)};
    }
    return out;
}

ast::If AstBuilder::if_statement(P::IfStatementContext* s) {
    ast::If out;
    auto conditions = s->expr();
    auto blocks = s->block();
    for (std::size_t i = 0; i < conditions.size(); ++i) {
        out.branches.push_back({expr(conditions[i]), block(blocks[i])});
    }
    if (s->elseBlock) {
        out.otherwise = block(s->elseBlock);
    }
    return out;
}

std::vector<ast::ExprPtr> AstBuilder::arguments(P::ArgumentsContext* a) {
    std::vector<ast::ExprPtr> out;
    if (a) {
        for (auto* e : a->expr()) {
            out.push_back(expr(e));
        }
    }
    return out;
}

ast::BinaryOp binary_op(const std::string& text) {
    for (std::size_t i = 0; i < std::size(ast::binary_operators); ++i) {
        if (text == ast::binary_operators[i].symbol) {
            return static_cast<ast::BinaryOp>(i);
        }
    }
    return ast::BinaryOp::Or;
}

// Guards recursion depth: a left-deep chain of 10^6 operators must not reach the stack limit.
ast::ExprPtr AstBuilder::expr(P::ExprContext* e) {
    Location at = location_of(e->getStart());
    if (depth_ >= max_expression_depth) {
        if (!depth_reported_) {
            depth_reported_ = true;
            diagnostics_.error(at, "nesting-too-deep",
                               "expression deeper than {} levels; split it with 'let' or 'def'",
                               max_expression_depth);
        }
        return make(at, ast::BoolLiteral{false});
    }
    ++depth_;
    ast::ExprPtr out = expr_node(e);
    --depth_;
    return out;
}

ast::ExprPtr AstBuilder::expr_node(P::ExprContext* e) {
    Location at = location_of(e->getStart());
    auto binary = [&](antlr4::Token* op, P::ExprContext* left, P::ExprContext* right) {
        Location op_at = location_of(op);
        return make(op_at, ast::Binary{binary_op(op->getText()), expr(left), expr(right)});
    };
    if (auto* x = dynamic_cast<P::OrExprContext*>(e)) {
        return binary(x->op, x->left, x->right);
    }
    if (auto* x = dynamic_cast<P::AndExprContext*>(e)) {
        return binary(x->op, x->left, x->right);
    }
    if (auto* x = dynamic_cast<P::CompareExprContext*>(e)) {
        return binary(x->op, x->left, x->right);
    }
    if (auto* x = dynamic_cast<P::AddExprContext*>(e)) {
        return binary(x->op, x->left, x->right);
    }
    if (auto* x = dynamic_cast<P::MulExprContext*>(e)) {
        return binary(x->op, x->left, x->right);
    }
    if (auto* x = dynamic_cast<P::NotExprContext*>(e)) {
        return make(at, ast::Unary{ast::UnaryOp::Not, expr(x->operand)});
    }
    if (auto* x = dynamic_cast<P::NegateExprContext*>(e)) {
        return make(at, ast::Unary{ast::UnaryOp::Negate, expr(x->operand)});
    }
    if (auto* x = dynamic_cast<P::IsExprContext*>(e)) {
        return make(location_of(x->className),
                    ast::IsClass{expr(x->subject), identifier(x->className)});
    }
    return primary(dynamic_cast<P::PrimaryExprContext*>(e)->primary());
}

ast::Quantifier quantifier(const std::string& text) {
    if (text == "exists") {
        return ast::Quantifier::Exists;
    }
    if (text == "count") {
        return ast::Quantifier::Count;
    }
    if (text == "min") {
        return ast::Quantifier::Min;
    }
    if (text == "max") {
        return ast::Quantifier::Max;
    }
    return text == "argmin" ? ast::Quantifier::ArgMin : ast::Quantifier::ArgMax;
}

ast::ExprPtr AstBuilder::primary(P::PrimaryContext* p) {
    Location at = location_of(p->getStart());
    if (auto* q = dynamic_cast<P::QueryPrimaryContext*>(p)) {
        return make(at, ast::Query{quantifier(q->quantifier->getText()), identifier(q->binder),
                                   class_list(q->classList()), optional_expr(q->filter),
                                   optional_expr(q->value)});
    }
    if (auto* c = dynamic_cast<P::CallPrimaryContext*>(p)) {
        return make(at, ast::Call{identifier(c->callee), arguments(c->arguments())});
    }
    if (auto* m = dynamic_cast<P::MethodPrimaryContext*>(p)) {
        return make(at, ast::MethodCall{identifier(m->subject), identifier(m->method),
                                        arguments(m->arguments())});
    }
    if (auto* s = dynamic_cast<P::PortStatePrimaryContext*>(p)) {
        return make(
            at, ast::PortStateRef{identifier(s->subject), identifier(s->port), port_end(s->end)});
    }
    if (auto* m = dynamic_cast<P::MemberPrimaryContext*>(p)) {
        return make(at, ast::Member{identifier(m->subject), identifier(m->member)});
    }
    if (auto* o = dynamic_cast<P::OwnPortPrimaryContext*>(p)) {
        return make(at, ast::PortStateRef{std::nullopt, identifier(o->port), port_end(o->end)});
    }
    if (auto* n = dynamic_cast<P::NamePrimaryContext*>(p)) {
        return make(at, ast::Name{identifier(n->IDENT())});
    }
    if (auto* paren = dynamic_cast<P::ParenPrimaryContext*>(p)) {
        return expr(paren->expr());
    }
    return literal(p);
}

// Parses digits with saturation; the checker refuses values beyond 32 bits.
std::int64_t parse_digits(std::string_view digits) {
    std::int64_t value = 0;
    for (char c : digits) {
        if (value > (std::numeric_limits<std::int64_t>::max() - 9) / 10) {
            return std::numeric_limits<std::int64_t>::max();
        }
        value = value * 10 + (c - '0');
    }
    return value;
}

ast::ExprPtr AstBuilder::literal(P::PrimaryContext* p) {
    Location at = location_of(p->getStart());
    std::string text = p->getText();
    if (dynamic_cast<P::IntPrimaryContext*>(p)) {
        return make(at, ast::IntLiteral{parse_digits(text)});
    }
    if (dynamic_cast<P::RealPrimaryContext*>(p)) {
        std::size_t dot = text.find('.');
        std::string decimals = text.substr(dot + 1);
        std::string kept = decimals.substr(0, 3);
        if (decimals.find_first_not_of('0', 3) != std::string::npos) {
            diagnostics_.error(at, "real-precision",
                               "real number {} has more than 3 decimals; reals are fixed-point "
                               "in steps of 0.001",
                               text);
        }
        kept.resize(3, '0');
        std::int64_t whole = parse_digits(text.substr(0, dot));
        std::int64_t value = whole > std::numeric_limits<std::int64_t>::max() / 1000
                                 ? std::numeric_limits<std::int64_t>::max()
                                 : whole * 1000 + parse_digits(kept);
        return make(at, ast::RealLiteral{value});
    }
    if (dynamic_cast<P::BoolPrimaryContext*>(p)) {
        return make(at, ast::BoolLiteral{text == "true"});
    }
    if (dynamic_cast<P::PhasePrimaryContext*>(p)) {
        return make(at, ast::PhaseValue{});
    }
    static const std::pair<const char*, ast::Keyword> keywords[] = {
        {"undefined", ast::Keyword::Undefined},
        {"nobody", ast::Keyword::Nobody},
        {"open", ast::Keyword::Open},
        {"busy", ast::Keyword::Busy},
        {"closed", ast::Keyword::Closed}};
    for (const auto& [name, keyword] : keywords) {
        if (text == name) {
            return make(at, ast::KeywordLiteral{keyword});
        }
    }
    return make(at, ast::BoolLiteral{false});
}

} // namespace

std::optional<ast::Genome> parse_genome(const SourceFile& source, Diagnostics& diagnostics) {
    if (!screen_text(source, diagnostics)) {
        return std::nullopt;
    }
    try {
        antlr4::ANTLRInputStream input(source.text());
        GenomeLexer lexer(&input);
        lexer.removeErrorListeners();
        antlr4::CommonTokenStream tokens(&lexer);
        tokens.fill();
        if (!screen_tokens(tokens, diagnostics)) {
            return std::nullopt;
        }
        if (tokens.size() == 1) {
            diagnostics.error({1, 1}, "empty-genome",
                              "the file holds no genome; it must start with 'genome NAME;'");
            return std::nullopt;
        }
        // Two-stage parse: the fast SLL mode decides almost every input; only when it fails
        // does the full LL mode run again, reporting errors (the exact ones) as it goes.
        GenomeParser parser(&tokens);
        parser.removeErrorListeners();
        parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
            antlr4::atn::PredictionMode::SLL);
        parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
        GenomeParser::GenomeFileContext* tree = nullptr;
        try {
            tree = parser.genomeFile();
        } catch (const antlr4::ParseCancellationException&) {
            tokens.seek(0);
            parser.reset();
            parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
                antlr4::atn::PredictionMode::LL);
            parser.setErrorHandler(std::make_shared<SyntaxErrorReporter>(diagnostics));
            tree = parser.genomeFile();
        }
        if (diagnostics.has_errors()) {
            return std::nullopt;
        }
        AstBuilder builder(diagnostics);
        ast::Genome genome = builder.genome(tree);
        if (diagnostics.has_errors()) {
            return std::nullopt;
        }
        return genome;
    } catch (const std::exception& e) {
        diagnostics.error({}, "parser-failure", "the parser gave up: {}", e.what());
        return std::nullopt;
    }
}

} // namespace devo
