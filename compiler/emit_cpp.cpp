// The C++ back end. It walks each function's verified code once, tracking the stack depth
// (the verifier guarantees one depth per instruction), and writes one statement per
// instruction with stack entries as locals v0, v1, ...
#include "compiler/emit_cpp.h"

#include "runtime/core/semantics.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string_view>

namespace devo {

namespace {

using isa::Opcode;

using core::read_i32;
using core::read_u16;

// A constant as a C++ expression of type int32_t (INT32_MIN has no literal).
std::string constant(std::int32_t value) {
    if (value == INT32_MIN) {
        return "(-2147483647 - 1)";
    }
    return fmt::format("{}", value);
}

class FunctionWriter {
  public:
    FunctionWriter(const core::Program& program, std::uint16_t function, std::string& out,
                   OpcodeCounts* emitted)
        : program_(program), function_(function), out_(out), emitted_(emitted) {}

    void write() {
        const core::FunctionInfo& info = program_.functions[function_];
        const std::uint8_t* code = program_.code + info.code_offset;
        find_targets(code, info.code_bytes);
        out_ += fmt::format("int32_t f{}([[maybe_unused]] Agent& a) {{\n", function_);
        if (max_depth_ > 0) {
            out_ += "    int32_t";
            for (int i = 0; i < max_depth_; ++i) {
                out_ += fmt::format("{} v{} = 0", i == 0 ? "" : ",", i);
            }
            out_ += ";\n";
        }
        int depth = 0;
        bool reachable = true;
        for (std::uint32_t pc = 0; pc < info.code_bytes;) {
            auto op = static_cast<Opcode>(code[pc]);
            std::uint32_t next =
                pc + 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
            if (auto target = targets_.find(pc); target != targets_.end()) {
                out_ += fmt::format("L{}:;\n", pc);
                depth = target->second;
                reachable = true;
            }
            if (reachable) {
                reachable = instruction(op, code + pc + 1, next, depth);
                if (emitted_ != nullptr) {
                    ++(*emitted_)[code[pc]];
                }
            }
            pc = next;
        }
        if (reachable) {
            out_ += "    return 0;\n";
        }
        out_ += "}\n\n";
    }

  private:
    // Every jump target with the stack depth on arrival.
    void find_targets(const std::uint8_t* code, std::uint32_t bytes) {
        int depth = 0;
        bool reachable = true;
        for (std::uint32_t pc = 0; pc < bytes;) {
            auto op = static_cast<Opcode>(code[pc]);
            const std::uint8_t* a = code + pc + 1;
            std::uint32_t next =
                pc + 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
            if (auto target = targets_.find(pc); target != targets_.end()) {
                depth = target->second;
                reachable = true;
            }
            if (reachable) {
                if (isa::is_jump(op)) {
                    std::uint32_t to =
                        next + static_cast<std::uint32_t>(static_cast<std::int16_t>(read_u16(a)));
                    // KEEP_IF_x arrives with its value kept (PUSHES); falling through pops it.
                    targets_[to] = depth - pops(op, a) + isa::info(op).pushes;
                }
                reachable =
                    op != Opcode::JUMP && op != Opcode::RETURN && op != Opcode::RETURN_VALUE;
                depth += effect(op, a);
                max_depth_ = std::max(max_depth_, depth);
            }
            pc = next;
        }
    }

    // The values `op` pops (a message's fields for SEND and BROADCAST).
    int pops(Opcode op, const std::uint8_t* a) const {
        const isa::OpcodeInfo& info = isa::info(op);
        return isa::pops_of(info, info.pops < 0 ? program_.messages[a[0]].field_count : 0);
    }
    // The change of depth on falling through to the next instruction: a jump pops its values
    // on both ways out and pushes only at its target.
    int effect(Opcode op, const std::uint8_t* a) const {
        return (isa::is_jump(op) ? 0 : isa::info(op).pushes) - pops(op, a);
    }

    std::string v(int i) const { return fmt::format("v{}", i); }
    void line(std::string_view text) {
        out_ += "    ";
        out_ += text;
        out_ += '\n';
    }

    // Replaces the neighbour in local `at` by its broadcast slot `slot`, the layout folded in.
    void neighbour_field(int at, std::uint16_t slot) {
        const core::SlotInfo& s = program_.slots[slot];
        bool gradient = s.kind == core::SlotKind::GradientValue;
        if (!s.broadcast) {
            // The verifier admits only broadcast slots; keep the VM's path all the same.
            line(fmt::format("{0} = a.neighbour_field({0}, {1});", v(at), slot));
            return;
        }
        line(fmt::format("{0} = a.is_neighbour({0}) ? read_field(a.neighbour_record({0}), {1}, "
                         "{2}, {3}, {4}) : {5};",
                         v(at), s.bit_offset, s.bit_width, constant(s.low),
                         gradient ? "true" : "false", gradient ? constant(INT32_MIN) : "0"));
    }

    // Writes one instruction; false when the next one is reached only by a jump.
    bool instruction(Opcode op, const std::uint8_t* a, std::uint32_t next, int& depth) {
        const int top = depth - 1;
        std::uint32_t to =
            next + static_cast<std::uint32_t>(static_cast<std::int16_t>(read_u16(a)));
        switch (op) {
        case Opcode::ADD:
        case Opcode::SUB:
        case Opcode::MUL:
        case Opcode::DIV:
        case Opcode::MOD:
        case Opcode::MIN:
        case Opcode::MAX:
        case Opcode::HADD:
        case Opcode::HSUB:
        case Opcode::HMUL:
        case Opcode::HDIV:
        case Opcode::HMOD:
        case Opcode::HMIN:
        case Opcode::HMAX:
        case Opcode::EQ:
        case Opcode::NE:
        case Opcode::LT:
        case Opcode::LE:
        case Opcode::GT:
        case Opcode::GE:
        case Opcode::HLT:
        case Opcode::HLE:
        case Opcode::HGT:
        case Opcode::HGE:
        case Opcode::DEFINED_OR:
            line(fmt::format("{0} = S::binary(O::{1}, {0}, {2});", v(top - 1), isa::name(op),
                             v(top)));
            break;
        case Opcode::NEG:
        case Opcode::ABS:
        case Opcode::HNEG:
        case Opcode::HABS:
        case Opcode::NOT:
        case Opcode::DEFINED:
            line(fmt::format("{0} = S::unary(O::{1}, {0});", v(top), isa::name(op)));
            break;
        case Opcode::PUSH:
            line(fmt::format("{} = {};", v(depth), constant(read_i32(a))));
            break;
        case Opcode::PUSH_SMALL:
            line(fmt::format("{} = {};", v(depth), static_cast<std::int8_t>(a[0])));
            break;
        case Opcode::LOAD:
            line(fmt::format("{} = a.load({});", v(depth), read_u16(a)));
            break;
        case Opcode::STORE: {
            const core::SlotInfo& s = program_.slots[read_u16(a)];
            line(fmt::format("a.store_in_range({}, S::clamp({}, {}, {}));", read_u16(a), v(top),
                             constant(s.low), constant(s.high)));
            break;
        }
        case Opcode::PARAM:
            line(fmt::format("{} = a.param({});", v(depth), read_u16(a)));
            break;
        case Opcode::LOCAL_GET:
            line(fmt::format("{} = a.local({});", v(depth), a[0]));
            break;
        case Opcode::LOCAL_SET:
            line(fmt::format("a.local({}) = {};", a[0], v(top)));
            break;
        case Opcode::NFIELD:
            neighbour_field(top, read_u16(a));
            break;
        case Opcode::NFIELD_CURRENT:
            line(fmt::format("{} = a.current(0);", v(depth)));
            neighbour_field(depth, read_u16(a));
            break;
        case Opcode::LOAD_DEFINED:
            line(fmt::format("{} = S::unary(O::DEFINED, a.load({}));", v(depth), read_u16(a)));
            break;
        case Opcode::EQ_SMALL:
            line(fmt::format("{0} = S::binary(O::EQ, {0}, {1});", v(top),
                             static_cast<std::int8_t>(a[0])));
            break;
        case Opcode::NDIST:
            line(fmt::format("{0} = a.neighbour_distance({0});", v(top)));
            break;
        case Opcode::NANGLE:
            line(fmt::format("{0} = a.neighbour_angle({0});", v(top)));
            break;
        case Opcode::CURRENT:
            line(fmt::format("{} = a.current({});", v(depth), a[0]));
            break;
        case Opcode::SENDER:
            line(fmt::format("{} = a.sender();", v(depth)));
            break;
        case Opcode::FIELD:
            line(fmt::format("{} = a.field({});", v(depth), a[0]));
            break;
        case Opcode::PHASE:
            line(fmt::format("{} = a.phase();", v(depth)));
            break;
        case Opcode::IS_CLASS:
            line(fmt::format("{0} = a.neighbour_in_class({0}, {1});", v(top), a[0]));
            break;
        case Opcode::LINKED:
            line(fmt::format("{0} = a.linked_with({0}, {1});", v(top), a[0]));
            break;
        case Opcode::RANDOM:
            line(fmt::format("{0} = a.random({0}, {1});", v(top - 1), v(top)));
            break;
        case Opcode::QUERY:
            query(a, depth);
            break;
        case Opcode::JUMP:
            line(fmt::format("goto L{};", to));
            return false;
        case Opcode::JUMP_IF_FALSE:
            line(fmt::format("if ({} == 0) goto L{};", v(top), to));
            break;
        case Opcode::JUMP_IF_TRUE:
            line(fmt::format("if ({} != 0) goto L{};", v(top), to));
            break;
        case Opcode::JUMP_IF_NE_SMALL:
            line(fmt::format("if (S::binary(O::EQ, {}, {}) == 0) goto L{};", v(top),
                             static_cast<std::int8_t>(a[2]), to));
            break;
        case Opcode::JUMP_IF_EQ_SMALL:
            line(fmt::format("if (S::binary(O::EQ, {}, {}) != 0) goto L{};", v(top),
                             static_cast<std::int8_t>(a[2]), to));
            break;
        case Opcode::KEEP_IF_FALSE: // (falling through pops the value: effect())
            line(fmt::format("if ({} == 0) goto L{};", v(top), to));
            break;
        case Opcode::KEEP_IF_TRUE:
            line(fmt::format("if ({} != 0) goto L{};", v(top), to));
            break;
        case Opcode::POP: // the depth alone drops the value
            break;
        case Opcode::PORT_OPEN:
            line(fmt::format("a.open_port({});", a[0]));
            break;
        case Opcode::PORT_CLOSE:
            line(fmt::format("a.close_port({});", a[0]));
            break;
        case Opcode::SOURCE_BECOME:
            line(fmt::format("a.become_source({});", a[0]));
            break;
        case Opcode::SOURCE_STOP:
            line(fmt::format("a.stop_source({});", a[0]));
            break;
        case Opcode::HANDOVER:
            line(fmt::format("a.handover({}, {});", a[0], v(top)));
            break;
        case Opcode::SEND:
        case Opcode::BROADCAST: {
            int fields = program_.messages[a[0]].field_count;
            std::string list;
            for (int f = 0; f < fields; ++f) {
                list += fmt::format("{}{}", f == 0 ? "" : ", ", v(depth - fields + f));
            }
            std::string array = fmt::format("const int32_t f[Limits::fields] = {{{}}};", list);
            if (op == Opcode::SEND) {
                line(
                    fmt::format("{{ {} a.send({}, {}, f); }}", array, a[0], v(depth - fields - 1)));
            } else {
                line(fmt::format("{{ {} a.broadcast({}, {}u, f); }}", array, a[0],
                                 static_cast<std::uint32_t>(read_i32(a + 1))));
            }
            break;
        }
        case Opcode::MOVE:
            line(fmt::format("a.move({});", a[0]));
            break;
        case Opcode::RETURN:
            line("return 0;");
            return false;
        case Opcode::RETURN_VALUE:
            line(fmt::format("return {};", v(top)));
            return false;
        case Opcode::Count: // (not an opcode: the verifier refuses the byte)
            break;
        }
        depth += effect(op, a);
        return true;
    }

    // QUERY operands: kind u8, depth u8, classes u32, filter u16, value u16. The same loop as
    // Interpreter::query, with the sub-functions called directly.
    void query(const std::uint8_t* a, int depth) {
        auto kind = static_cast<isa::QueryKind>(a[0]);
        int level = a[1];
        auto classes = static_cast<std::uint32_t>(read_i32(a + 2));
        std::uint16_t filter = read_u16(a + 6);
        std::uint16_t value = read_u16(a + 8);
        bool lower = kind == isa::QueryKind::Min || kind == isa::QueryKind::ArgMin;
        bool counts = kind == isa::QueryKind::Exists || kind == isa::QueryKind::Count;
        if (counts && classes == isa::all_classes && filter == isa::no_function) {
            // Every neighbour qualifies (as Interpreter::query).
            line(fmt::format("{} = a.neighbour_count(){};", v(depth),
                             kind == isa::QueryKind::Count ? "" : " > 0 ? 1 : 0"));
            return;
        }
        line("{");
        line(fmt::format("    const int32_t saved = a.current({});", level));
        line(counts ? "    int32_t count = 0;"
                    : "    int32_t best = undefined, best_neighbour = -1;");
        line("    for (int32_t n = 0; n < a.neighbour_count(); ++n) {");
        if (classes != isa::all_classes) {
            line("        const uint8_t c = a.neighbour(n).neighbour_class;");
            line(fmt::format("        if (c == 0xFF || !({}u >> c & 1u)) continue;", classes));
        }
        line(fmt::format("        a.set_current({}, n);", level));
        if (filter != isa::no_function) {
            line(fmt::format("        if (f{}(a) == 0) continue;", filter));
        }
        switch (kind) {
        case isa::QueryKind::Exists:
            line("        count = 1;");
            line("        break;");
            break;
        case isa::QueryKind::Count:
            line("        ++count;");
            break;
        case isa::QueryKind::Min:
        case isa::QueryKind::Max:
        case isa::QueryKind::ArgMin:
        case isa::QueryKind::ArgMax:
            line(fmt::format("        const int32_t x = f{}(a);", value));
            line("        if (x == undefined) continue;");
            line(fmt::format("        if (best == undefined || x {} best) {{ best = x; "
                             "best_neighbour = n; }}",
                             lower ? "<" : ">"));
            break;
        }
        line("    }");
        line(fmt::format("    a.set_current({}, saved);", level));
        const char* result = counts ? "count"
                             : kind == isa::QueryKind::Min || kind == isa::QueryKind::Max
                                 ? "best"
                                 : "best_neighbour";
        line(fmt::format("    {} = {};", v(depth), result));
        line("}");
    }

    const core::Program& program_;
    std::uint16_t function_;
    std::string& out_;
    OpcodeCounts* emitted_;
    std::map<std::uint32_t, int> targets_;
    int max_depth_ = 0;
};

} // namespace

std::uint32_t image_checksum(const core::Program& program) {
    return static_cast<std::uint32_t>(read_i32(program.image + 16));
}

std::string emit_cpp(const core::Program& program, const std::string& symbol,
                     OpcodeCounts* emitted) {
    std::string name(reinterpret_cast<const char*>(program.name), program.name_length);
    std::string out = fmt::format(
        "// Generated by devo from genome `{}` (image of {} bytes, checksum 0x{:08x}).\n"
        "// The engine for that image alone; regenerate it when the genome changes.\n"
        "#include \"runtime/core/agent.h\"\n\n"
        "#include <stdint.h>\n\n"
        "namespace {{\n\n"
        "using devo::core::Agent;\n"
        "using devo::core::read_field;\n"
        "using Limits = devo::core::ProgramLimits;\n"
        "using O = devo::isa::Opcode;\n"
        "namespace S = devo::semantics;\n"
        "constexpr int32_t undefined = devo::isa::undefined_value;\n\n",
        name, program.image_bytes, image_checksum(program));
    for (std::uint16_t f = 0; f < program.function_count; ++f) {
        out += fmt::format("int32_t f{}(Agent&);\n", f);
    }
    out += "\n";
    for (std::uint16_t f = 0; f < program.function_count; ++f) {
        FunctionWriter(program, f, out, emitted).write();
    }
    out += "class Code final : public devo::core::GenomeCode {\n"
           "  public:\n"
           "    int32_t call(Agent& a, uint16_t function) const override {\n"
           "        switch (function) {\n";
    for (std::uint16_t f = 0; f < program.function_count; ++f) {
        out += fmt::format("        case {0}: return f{0}(a);\n", f);
    }
    out += fmt::format(
        "        }}\n"
        "        return 0;\n"
        "    }}\n"
        "}};\n\n"
        "const Code code;\n\n"
        "}} // namespace\n\n"
        "extern \"C\" {{\n"
        "extern const uint32_t {0}_image_checksum = 0x{1:08x}u;\n"
        "extern const uint32_t {0}_image_bytes = {2}u;\n"
        "extern const uint32_t {0}_agent_layout = devo::core::Agent::layout_signature();\n"
        "const devo::core::GenomeCode* {0}_code() {{ return &code; }}\n"
        "}}\n",
        symbol, image_checksum(program), program.image_bytes);
    return out;
}

} // namespace devo
