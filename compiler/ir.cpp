// The genome IR as text: tables first, then every function with symbolic labels.
#include "compiler/ir.h"

#include <fmt/format.h>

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

} // namespace devo::ir
