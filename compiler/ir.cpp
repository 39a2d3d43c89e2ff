// The genome IR as text: tables first, then every function with symbolic labels.
#include "compiler/ir.h"

#include <fmt/format.h>

#include <map>

namespace devo::ir {

namespace {

const char* slot_kind_name(SlotKind kind) {
    switch (kind) {
    case SlotKind::State:
        return "state";
    case SlotKind::Relay:
        return "relay";
    case SlotKind::GradientValue:
        return "gradient";
    case SlotKind::SourceFlag:
        return "source";
    case SlotKind::PortEnd:
        return "port";
    }
    return "?";
}

std::string function_ref(std::uint16_t index) {
    return index == isa::no_function ? "-" : fmt::format("f{}", index);
}

std::string phase_ref(std::uint8_t phase) {
    return phase == every_phase ? "every phase" : fmt::format("phase {}", phase);
}

std::string operands(const Instr& instr) {
    using isa::Format;
    const auto& info = isa::info(instr.op);
    switch (info.format) {
    case Format::None:
        return "";
    case Format::I16:
        return fmt::format(" L{}", instr.a);
    case Format::I16I8:
        return fmt::format(" L{} {}", instr.a, static_cast<std::int32_t>(instr.b));
    case Format::U8:
    case Format::I8:
    case Format::U16:
    case Format::I32:
        return fmt::format(" {}", instr.a);
    case Format::U8U32:
        return fmt::format(" {} classes=0x{:x}", instr.a, instr.b);
    case Format::Query: {
        static const char* kinds[] = {"exists", "count", "min", "max", "argmin", "argmax"};
        return fmt::format(" {} depth={} classes=0x{:x} where={} value={}", kinds[instr.a], instr.e,
                           instr.b, function_ref(instr.c), function_ref(instr.d));
    }
    }
    return "";
}

} // namespace

std::string dump(const Module& m) {
    std::string out = fmt::format("genome {} (source hash {:08x})\n", m.name, m.source_hash);
    for (std::size_t i = 0; i < m.params.size(); ++i) {
        const Param& p = m.params[i];
        out += fmt::format("param {} {} = {} in {}..{}\n", i, p.name, p.value, p.low, p.high);
    }
    for (std::size_t i = 0; i < m.slots.size(); ++i) {
        const Slot& s = m.slots[i];
        out += fmt::format("slot {} {} {} in {}..{} init {}", i, slot_kind_name(s.kind), s.name,
                           s.low, s.high, s.init);
        out += s.broadcast ? fmt::format(" broadcast bits {}+{}\n", s.bit_offset, s.bit_width)
                           : " private\n";
    }
    out += fmt::format("broadcast record {} bits\n", m.broadcast_bits);
    for (const Port& p : m.ports) {
        out += fmt::format("port {} capacity {} slots {} {}\n", p.name, p.capacity, p.in_slot,
                           p.out_slot);
    }
    for (const NeighbourClass& c : m.classes) {
        out += fmt::format("class {} when {}{}", c.name, function_ref(c.condition),
                           c.messages ? " messages" : "");
        auto operand = [](const SpringOperand& o) {
            return o.is_param ? fmt::format("param {}", o.value) : fmt::format("{}/1000", o.value);
        };
        out += c.spring ? fmt::format(" spring {}, {}\n", operand(c.stiffness), operand(c.length))
                        : " spring off\n";
    }
    for (const Gradient& g : m.gradients) {
        out += g.over_link ? fmt::format("gradient {} over link port {}", g.name, g.port)
                           : fmt::format("gradient {} over classes 0x{:x}", g.name, g.classes);
        out += fmt::format(" where {} max {}\n", function_ref(g.filter), g.limit);
    }
    for (const Relay& r : m.relays) {
        out += fmt::format("relay {} slot {} over classes 0x{:x} by {}\n", r.name, r.slot,
                           r.classes, r.by_max ? "max" : "min");
    }
    for (const Message& msg : m.messages) {
        out += fmt::format("message {}(", msg.name);
        for (std::size_t i = 0; i < msg.fields.size(); ++i) {
            out += fmt::format("{}{} in {}..{}", i ? ", " : "", msg.fields[i].name,
                               msg.fields[i].low, msg.fields[i].high);
        }
        out += ")\n";
    }
    out += fmt::format("init {}\n", function_ref(m.init_all));
    for (std::size_t i = 0; i < m.roles.size(); ++i) {
        out += fmt::format("init role {} {}\n", m.roles[i], function_ref(m.init_role[i]));
    }
    for (const Rule& r : m.rules) {
        out +=
            fmt::format("rule {} {} in {}\n", r.name, function_ref(r.function), phase_ref(r.phase));
    }
    for (const Handler& h : m.handlers) {
        out += fmt::format("on message {} {} in {}\n", h.message, function_ref(h.function),
                           phase_ref(h.phase));
    }
    for (std::size_t i = 0; i < m.phases.size(); ++i) {
        out +=
            fmt::format("phase {} {} enter {}\n", i, m.phases[i], function_ref(m.enter_phase[i]));
    }
    out += fmt::format("locals {}\n", m.locals);
    for (std::size_t i = 0; i < m.functions.size(); ++i) {
        const Function& f = m.functions[i];
        out += fmt::format("\nf{} {} ({}):\n", i, f.name,
                           f.kind == FunctionKind::Body ? "body" : "value");
        for (const Instr& instr : f.code) {
            if (instr.is_label()) {
                out += fmt::format("  L{}:\n", instr.a);
                continue;
            }
            out += fmt::format("    {}{}    ; line {}\n", isa::name(instr.op), operands(instr),
                               instr.line);
        }
    }
    return out;
}

namespace {

using isa::Opcode;

// The jumps jump threading reasons about: JUMP and those that test the top for zero (the
// compare-and-branch jumps are fused only after it).
bool threadable(Opcode op) {
    return op == Opcode::JUMP || op == Opcode::JUMP_IF_FALSE || op == Opcode::JUMP_IF_TRUE ||
           op == Opcode::KEEP_IF_FALSE || op == Opcode::KEEP_IF_TRUE;
}

// What a jump knows of the value on top of the stack where it lands: KEEP_IF_FALSE jumped on
// a zero and kept it, KEEP_IF_TRUE on a non-zero; JUMP and JUMP_IF_* leave nothing known.
enum class Known { Nothing, Zero, NonZero };

} // namespace

void fuse_instructions(Function& f) {
    std::vector<Instr> fused;
    fused.reserve(f.code.size());
    for (std::size_t i = 0; i < f.code.size(); ++i) {
        const Instr& first = f.code[i];
        const Instr* second = i + 1 < f.code.size() ? &f.code[i + 1] : nullptr;
        if (second != nullptr && first.op == Opcode::NOT &&
            (second->op == Opcode::JUMP_IF_FALSE || second->op == Opcode::JUMP_IF_TRUE)) {
            Instr jump = *second; // NOT, then a conditional jump: the opposite jump
            jump.op =
                jump.op == Opcode::JUMP_IF_FALSE ? Opcode::JUMP_IF_TRUE : Opcode::JUMP_IF_FALSE;
            fused.push_back(jump);
            ++i;
            continue;
        }
        Opcode op = Opcode::Count;
        if (second != nullptr && first.op == Opcode::LOAD && second->op == Opcode::DEFINED) {
            op = Opcode::LOAD_DEFINED;
        } else if (second != nullptr && first.op == Opcode::PUSH_SMALL &&
                   second->op == Opcode::EQ) {
            op = Opcode::EQ_SMALL;
        } else if (second != nullptr && first.op == Opcode::CURRENT && first.a == 0 &&
                   second->op == Opcode::NFIELD) {
            op = Opcode::NFIELD_CURRENT;
        }
        if (op == Opcode::Count) {
            fused.push_back(first);
            continue;
        }
        Instr one = op == Opcode::NFIELD_CURRENT ? *second : first; // the operand to keep
        one.op = op;
        one.line = first.line;
        fused.push_back(one);
        ++i;
    }
    f.code = std::move(fused);
}

void thread_jumps(Function& f) {
    // Every jump is forward and each rewrite moves one strictly further on (or removes it), so
    // rounds end when chains are followed to their ends; the bound is only a guard.
    for (int round = 0; round < 64; ++round) {
        std::vector<std::size_t> at(static_cast<std::size_t>(f.labels), 0);
        for (std::size_t i = 0; i < f.code.size(); ++i) {
            if (f.code[i].is_label()) {
                at[static_cast<std::size_t>(f.code[i].a)] = i;
            }
        }
        auto landing = [&](int label) {
            std::size_t i = at[static_cast<std::size_t>(label)];
            while (i < f.code.size() && f.code[i].is_label()) {
                ++i;
            }
            return i;
        };
        std::map<std::size_t, int> after; // a jump's index -> the label to add just after it
        bool changed = false;
        for (std::size_t i = 0; i < f.code.size(); ++i) {
            Instr& jump = f.code[i];
            if (jump.is_label() || !threadable(jump.op)) {
                continue;
            }
            std::size_t t = landing(jump.a);
            if (t >= f.code.size()) {
                continue;
            }
            const Instr& target = f.code[t];
            Known known = jump.op == Opcode::KEEP_IF_FALSE  ? Known::Zero
                          : jump.op == Opcode::KEEP_IF_TRUE ? Known::NonZero
                                                            : Known::Nothing;
            if (jump.op == Opcode::JUMP &&
                (target.op == Opcode::RETURN || target.op == Opcode::RETURN_VALUE)) {
                jump.op = target.op; // a jump to a return is that return
                jump.a = 0;
                changed = true;
            } else if (target.op == Opcode::JUMP) {
                jump.a = target.a; // the stack is as it arrived: on to where that one goes
                changed = true;
            } else if (known != Known::Nothing && threadable(target.op)) {
                bool keeps =
                    target.op == Opcode::KEEP_IF_FALSE || target.op == Opcode::KEEP_IF_TRUE;
                bool on_zero =
                    target.op == Opcode::KEEP_IF_FALSE || target.op == Opcode::JUMP_IF_FALSE;
                // The first jump kept its value; where the second pops it, the first pops it.
                Opcode pops = known == Known::Zero ? Opcode::JUMP_IF_FALSE : Opcode::JUMP_IF_TRUE;
                if ((known == Known::Zero) == on_zero) { // the second jump is taken
                    jump.op = keeps ? jump.op : pops;
                    jump.a = target.a;
                } else { // it falls through, popping: jump, popping, to just after it
                    auto [label, added] = after.try_emplace(t, f.labels);
                    f.labels += added ? 1 : 0;
                    jump.op = pops;
                    jump.a = label->second;
                }
                changed = true;
            }
        }
        for (auto it = after.rbegin(); it != after.rend(); ++it) {
            Instr label{Opcode::Count, it->second};
            label.line = f.code[it->first].line;
            f.code.insert(f.code.begin() + static_cast<std::ptrdiff_t>(it->first + 1), label);
        }
        if (!changed) {
            return;
        }
    }
}

void fuse_compare_jumps(Function& f) {
    // Threading leaves labels no jump goes to any more (where an `and` ended, say); they must
    // not keep a compare from its jump.
    std::vector<bool> used(static_cast<std::size_t>(f.labels), false);
    for (const Instr& instr : f.code) {
        if (!instr.is_label() && isa::is_jump(instr.op)) {
            used[static_cast<std::size_t>(instr.a)] = true;
        }
    }
    std::erase_if(f.code, [&](const Instr& instr) {
        return instr.is_label() && !used[static_cast<std::size_t>(instr.a)];
    });
    std::vector<Instr> fused;
    fused.reserve(f.code.size());
    for (std::size_t i = 0; i < f.code.size(); ++i) {
        const Instr& compare = f.code[i];
        const Instr* jump = i + 1 < f.code.size() ? &f.code[i + 1] : nullptr;
        if (compare.op == Opcode::EQ_SMALL && jump != nullptr &&
            (jump->op == Opcode::JUMP_IF_FALSE || jump->op == Opcode::JUMP_IF_TRUE)) {
            Instr one = *jump; // its label and line
            one.op = jump->op == Opcode::JUMP_IF_FALSE ? Opcode::JUMP_IF_NE_SMALL
                                                       : Opcode::JUMP_IF_EQ_SMALL;
            one.b = static_cast<std::uint32_t>(compare.a);
            one.line = compare.line;
            fused.push_back(one);
            ++i;
            continue;
        }
        fused.push_back(compare);
    }
    f.code = std::move(fused);
}

} // namespace devo::ir
