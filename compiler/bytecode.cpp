// The bytecode back end: the genome IR encoded as an image (format in runtime/core/program.h),
// and the disassembler that lists an image with its genome lines.
#include "compiler/bytecode.h"

#include <fmt/format.h>

#include <functional>
#include <map>

namespace devo {

namespace {

using isa::Opcode;

class Writer {
  public:
    void u8(std::uint32_t v) { bytes.push_back(static_cast<std::uint8_t>(v)); }
    void u16(std::uint32_t v) {
        u8(v & 0xFF);
        u8(v >> 8 & 0xFF);
    }
    void u32(std::uint32_t v) {
        u16(v & 0xFFFF);
        u16(v >> 16);
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void put_u32(std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) {
            bytes[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
        }
    }
    std::vector<std::uint8_t> bytes;
};

// Orders functions so that every query's sub-functions come before the function using them
// (the verifier relies on it to bound nesting and steps), and returns old -> new indices.
std::vector<std::uint16_t> callee_first_order(const ir::Module& m) {
    std::vector<std::uint16_t> order(m.functions.size(), isa::no_function);
    std::uint16_t next = 0;
    std::function<void(std::size_t)> visit = [&](std::size_t f) {
        if (order[f] != isa::no_function) {
            return;
        }
        for (const ir::Instr& instr : m.functions[f].code) {
            if (instr.op == Opcode::QUERY) {
                for (std::uint16_t sub : {instr.c, instr.d}) {
                    if (sub != isa::no_function) {
                        visit(sub);
                    }
                }
            }
        }
        order[f] = next++;
    };
    for (std::size_t f = 0; f < m.functions.size(); ++f) {
        visit(f);
    }
    return order;
}

struct EncodedFunction {
    std::vector<std::uint8_t> code;
    std::vector<std::pair<std::uint16_t, std::uint16_t>> lines; // pc, line
    ir::FunctionKind kind;
};

EncodedFunction encode_function(const ir::Function& f, const std::vector<std::uint16_t>& order) {
    // Pass 1: the byte offset of every label.
    std::vector<std::uint32_t> label_at(static_cast<std::size_t>(f.labels), 0);
    std::uint32_t pc = 0;
    for (const ir::Instr& instr : f.code) {
        if (instr.is_label()) {
            label_at[static_cast<std::size_t>(instr.a)] = pc;
        } else {
            pc += 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(instr.op).format));
        }
    }
    // Pass 2: the bytes.
    Writer w;
    EncodedFunction out{{}, {}, f.kind};
    std::uint32_t last_line = 0;
    for (const ir::Instr& instr : f.code) {
        if (instr.is_label()) {
            continue;
        }
        auto here = static_cast<std::uint32_t>(w.bytes.size());
        if (instr.line != last_line) {
            out.lines.emplace_back(static_cast<std::uint16_t>(here),
                                   static_cast<std::uint16_t>(instr.line));
            last_line = instr.line;
        }
        const isa::Format format = isa::info(instr.op).format;
        w.u8(static_cast<std::uint8_t>(instr.op));
        switch (format) {
        case isa::Format::None:
            break;
        case isa::Format::U8:
        case isa::Format::I8:
            w.u8(static_cast<std::uint32_t>(instr.a) & 0xFF);
            break;
        case isa::Format::U16:
            w.u16(static_cast<std::uint32_t>(instr.a));
            break;
        case isa::Format::I16: {
            std::uint32_t next = here + 3;
            w.u16(label_at[static_cast<std::size_t>(instr.a)] - next);
            break;
        }
        case isa::Format::I16I8: {
            std::uint32_t next = here + 4;
            w.u16(label_at[static_cast<std::size_t>(instr.a)] - next);
            w.u8(instr.b & 0xFF);
            break;
        }
        case isa::Format::I32:
            w.i32(instr.a);
            break;
        case isa::Format::U8U32:
            w.u8(static_cast<std::uint32_t>(instr.a));
            w.u32(instr.b);
            break;
        case isa::Format::Query:
            w.u8(static_cast<std::uint32_t>(instr.a));
            w.u8(instr.e);
            w.u32(instr.b);
            w.u16(instr.c == isa::no_function ? instr.c : order[instr.c]);
            w.u16(instr.d == isa::no_function ? instr.d : order[instr.d]);
            break;
        }
    }
    out.code = std::move(w.bytes);
    return out;
}

} // namespace

std::vector<std::uint8_t> encode_image(const ir::Module& m) {
    std::vector<std::uint16_t> order = callee_first_order(m);
    auto ref = [&](std::uint16_t f) { return f == isa::no_function ? f : order[f]; };
    Writer w;
    for (std::uint8_t c : core::image_magic) {
        w.u8(c);
    }
    w.u16(core::image_version);
    w.u16(0);
    w.u32(0); // size, patched below
    w.u32(m.source_hash);
    w.u32(0); // checksum, patched below
    w.u8(static_cast<std::uint32_t>(m.name.size()));
    for (char c : m.name) {
        w.u8(static_cast<std::uint8_t>(c));
    }
    w.u8(static_cast<std::uint32_t>(m.params.size()));
    for (const auto& p : m.params) {
        w.u8(static_cast<std::uint32_t>(p.kind));
        w.i32(p.value);
        w.i32(p.low);
        w.i32(p.high);
    }
    w.u8(static_cast<std::uint32_t>(m.slots.size()));
    for (const auto& s : m.slots) {
        w.u8(static_cast<std::uint32_t>(s.kind));
        w.u8(s.broadcast ? 1 : 0);
        w.i32(s.low);
        w.i32(s.high);
        w.i32(s.init);
        w.u16(s.bit_offset);
        w.u8(s.bit_width);
    }
    w.u16(m.broadcast_bits);
    w.u8(static_cast<std::uint32_t>(m.ports.size()));
    for (const auto& p : m.ports) {
        w.u8(p.capacity);
        w.u8(p.in_slot);
        w.u8(p.out_slot);
    }
    w.u8(static_cast<std::uint32_t>(m.classes.size()));
    for (const auto& c : m.classes) {
        w.u16(ref(c.condition));
        w.u8((c.messages ? 1u : 0u) | (c.spring ? 2u : 0u));
        w.u8(c.stiffness.is_param ? 1 : 0);
        w.i32(c.stiffness.value);
        w.u8(c.length.is_param ? 1 : 0);
        w.i32(c.length.value);
    }
    w.u8(static_cast<std::uint32_t>(m.gradients.size()));
    for (const auto& g : m.gradients) {
        w.u8(g.value_slot);
        w.u8(g.source_slot);
        w.u8(g.over_link ? 1 : 0);
        w.u8(g.port);
        w.u32(g.classes);
        w.u16(ref(g.filter));
        w.i32(g.limit);
    }
    w.u8(static_cast<std::uint32_t>(m.relays.size()));
    for (const auto& r : m.relays) {
        w.u8(r.slot);
        w.u32(r.classes);
        w.u8(r.by_max ? 1 : 0);
    }
    w.u8(static_cast<std::uint32_t>(m.messages.size()));
    for (const auto& msg : m.messages) {
        w.u8(static_cast<std::uint32_t>(msg.fields.size()));
        for (const auto& field : msg.fields) {
            w.i32(field.low);
            w.i32(field.high);
        }
    }
    w.u8(static_cast<std::uint32_t>(m.phases.size()));
    w.u8(static_cast<std::uint32_t>(m.roles.size()));
    w.u16(ref(m.init_all));
    for (std::uint16_t f : m.init_role) {
        w.u16(ref(f));
    }
    for (std::uint16_t f : m.enter_phase) {
        w.u16(ref(f));
    }
    w.u8(static_cast<std::uint32_t>(m.rules.size()));
    for (const auto& r : m.rules) {
        w.u16(ref(r.function));
        w.u8(r.phase);
    }
    w.u8(static_cast<std::uint32_t>(m.handlers.size()));
    for (const auto& h : m.handlers) {
        w.u8(h.message);
        w.u8(h.phase);
        w.u16(ref(h.function));
    }
    w.u8(m.locals);

    std::vector<EncodedFunction> encoded(m.functions.size());
    for (std::size_t f = 0; f < m.functions.size(); ++f) {
        encoded[order[f]] = encode_function(m.functions[f], order);
    }
    w.u16(static_cast<std::uint32_t>(encoded.size()));
    std::uint32_t offset = 0;
    for (const auto& f : encoded) {
        w.u32(offset);
        w.u32(static_cast<std::uint32_t>(f.code.size()));
        w.u8(f.kind == ir::FunctionKind::Body ? 0 : 1);
        offset += static_cast<std::uint32_t>(f.code.size());
    }
    w.u32(offset);
    for (const auto& f : encoded) {
        w.bytes.insert(w.bytes.end(), f.code.begin(), f.code.end());
    }
    std::uint32_t line_bytes = 0;
    for (const auto& f : encoded) {
        line_bytes += 2 + 4 * static_cast<std::uint32_t>(f.lines.size());
    }
    w.u32(line_bytes);
    for (const auto& f : encoded) {
        w.u16(static_cast<std::uint32_t>(f.lines.size()));
        for (const auto& [pc, line] : f.lines) {
            w.u16(pc);
            w.u16(line);
        }
    }
    w.put_u32(8, static_cast<std::uint32_t>(w.bytes.size()));
    w.put_u32(16, core::image_checksum(w.bytes.data(), static_cast<std::uint32_t>(w.bytes.size())));
    return std::move(w.bytes);
}

std::string disassemble(const core::Program& p) {
    std::string name(reinterpret_cast<const char*>(p.name), p.name_length);
    std::string out = fmt::format("; image of genome {}: {} bytes, source hash {:08x}\n", name,
                                  p.image_bytes, p.source_hash);
    out += fmt::format("; {} params, {} slots ({} broadcast bits), {} ports, {} classes, "
                       "{} gradients, {} relays, {} messages, {} functions, {} code bytes\n",
                       p.param_count, p.slot_count, p.broadcast_bits, p.port_count, p.class_count,
                       p.gradient_count, p.relay_count, p.message_count, p.function_count,
                       p.code_bytes);
    for (std::uint16_t f = 0; f < p.function_count; ++f) {
        const core::FunctionInfo& info = p.functions[f];
        out += fmt::format("\nf{}: ; {} function, stack {}, queries nested {}\n", f,
                           info.kind == core::FunctionKind::Body ? "body" : "value", info.max_stack,
                           info.query_height);
        const std::uint8_t* code = p.code + info.code_offset;
        for (std::uint32_t pc = 0; pc < info.code_bytes;) {
            const auto& oi = isa::info(static_cast<Opcode>(code[pc]));
            const std::uint8_t* a = code + pc + 1;
            auto u16 = [&](int i) { return static_cast<std::uint32_t>(a[i] | a[i + 1] << 8); };
            auto u32 = [&](int i) { return u16(i) | u16(i + 2) << 16; };
            std::string operands;
            std::uint32_t next = pc + 1 + static_cast<std::uint32_t>(isa::operand_bytes(oi.format));
            switch (oi.format) {
            case isa::Format::None:
                break;
            case isa::Format::U8:
                operands = fmt::format(" {}", a[0]);
                break;
            case isa::Format::I8:
                operands = fmt::format(" {}", static_cast<std::int8_t>(a[0]));
                break;
            case isa::Format::U16:
                operands = fmt::format(" {}", u16(0));
                break;
            case isa::Format::I16:
                operands = fmt::format(" {:+} -> {:04}", static_cast<std::int16_t>(u16(0)),
                                       next + static_cast<std::int16_t>(u16(0)));
                break;
            case isa::Format::I16I8:
                operands = fmt::format(" {:+} -> {:04} {}", static_cast<std::int16_t>(u16(0)),
                                       next + static_cast<std::int16_t>(u16(0)),
                                       static_cast<std::int8_t>(a[2]));
                break;
            case isa::Format::I32:
                operands = fmt::format(" {}", static_cast<std::int32_t>(u32(0)));
                break;
            case isa::Format::U8U32:
                operands = fmt::format(" {} classes=0x{:x}", a[0], u32(1));
                break;
            case isa::Format::Query: {
                static const char* kinds[] = {"exists", "count", "min", "max", "argmin", "argmax"};
                auto fn = [](std::uint32_t index) {
                    return index == isa::no_function ? std::string("-") : fmt::format("f{}", index);
                };
                operands = fmt::format(" {} depth={} classes=0x{:x} where={} value={}",
                                       a[0] <= 5 ? kinds[a[0]] : "?", a[1], u32(2), fn(u16(6)),
                                       fn(u16(8)));
                break;
            }
            }
            std::string text = fmt::format("  {:04}  {}{}", pc,
                                           isa::name(static_cast<Opcode>(code[pc])), operands);
            out += fmt::format("{:<56}; {}:{}\n", text, name, p.line_of(f, pc));
            pc = next;
        }
    }
    return out;
}

} // namespace devo
