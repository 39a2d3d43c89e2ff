// The image loader and verifier: refuses, with a reason, any image the interpreter could not
// run safely. Freestanding.
#include "runtime/core/program.h"

// Every refusal names the check that failed: its source line (`site`, kept on the robot) and,
// where the text is compiled in (hosts; DEVO_VERIFIER_TEXT=0 on the robot saves ~2 KB of
// flash), the reason in words. The host tool re-verifies an image to read the words.
#ifndef DEVO_VERIFIER_TEXT
#define DEVO_VERIFIER_TEXT 1
#endif
#if DEVO_VERIFIER_TEXT
#define DEVO_FAIL(text, ...) fail(text, __LINE__ __VA_OPT__(, ) __VA_ARGS__)
#else
#define DEVO_FAIL(text, ...) fail("refused (see site)", __LINE__ __VA_OPT__(, ) __VA_ARGS__)
#endif

namespace devo::core {

uint32_t fnv1a(const uint8_t* bytes, uint32_t size, uint32_t hash) {
    Fnv1a32 h(hash);
    h.add_bytes(bytes, size);
    return h.value();
}

uint32_t image_checksum(const uint8_t* image, uint32_t size) {
    uint32_t hash = fnv1a(image, 16);
    return fnv1a(image + image_fixed_header, size - image_fixed_header, hash);
}

uint32_t Program::line_of(uint16_t f, uint32_t pc) const {
    if (f >= function_count) {
        return 0;
    }
    const FunctionInfo& info = functions[f];
    const uint8_t* entry = image + info.line_offset;
    uint32_t line = 0;
    for (uint16_t i = 0; i < info.line_entries; ++i, entry += 4) {
        uint32_t at = static_cast<uint32_t>(entry[0] | entry[1] << 8);
        if (at > pc) {
            break;
        }
        line = static_cast<uint32_t>(entry[2] | entry[3] << 8);
    }
    return line;
}

namespace {

// A bounds-checked little-endian cursor: the first failure sticks and names its offset.
class Reader {
  public:
    Reader(const uint8_t* bytes, uint32_t size) : bytes_(bytes), size_(size) {}

    bool take(uint32_t n) {
        if (failed_ || n > size_ - at_) {
            failed_ = true;
            return false;
        }
        at_ += n;
        return true;
    }
    uint8_t u8() { return take(1) ? bytes_[at_ - 1] : 0; }
    uint16_t u16() { return take(2) ? read_u16(bytes_ + at_ - 2) : 0; }
    uint32_t u32() { return take(4) ? read_u32(bytes_ + at_ - 4) : 0; }
    int32_t i32() { return static_cast<int32_t>(u32()); }
    bool failed() const { return failed_; }
    uint32_t at() const { return at_; }
    const uint8_t* here() const { return bytes_ + at_; }

  private:
    const uint8_t* bytes_;
    uint32_t size_;
    uint32_t at_ = 0;
    bool failed_ = false;
};

struct Verifier {
    const uint8_t* bytes;
    uint32_t size;
    Program& p;
    Reader r{bytes, size};
    VerifyError error{};

    bool fail(const char* reason, uint16_t site, int32_t function = -1,
              uint32_t offset = 0xFFFFFFFFu) {
        if (error.ok()) {
            error.reason = reason;
            error.site = site;
            error.offset = offset == 0xFFFFFFFFu ? r.at() : offset;
            error.function = function;
        }
        return false;
    }
    bool truncated() { return r.failed() ? DEVO_FAIL("image truncated") : true; }

    bool header();
    bool tables();
    bool slot_index(uint32_t slot) {
        return slot < p.slot_count || DEVO_FAIL("slot index out of range");
    }
    bool function_index(uint16_t f, bool optional, FunctionKind kind);
    bool functions();
    bool code(uint16_t f);
    bool operands(uint16_t f, uint32_t pc, isa::OperandKind kind, const uint8_t* a, int& height);
    bool query(uint16_t f, uint32_t pc, const uint8_t* a, int& height);
    bool bounds();
};

bool Verifier::header() {
    for (int i = 0; i < 4; ++i) {
        if (r.u8() != image_magic[i]) {
            return truncated() && DEVO_FAIL("not a devo image (bad magic)");
        }
    }
    uint16_t version = r.u16();
    uint16_t reserved = r.u16();
    uint32_t declared = r.u32();
    p.source_hash = r.u32();
    uint32_t checksum = r.u32();
    if (!truncated()) {
        return false;
    }
    if (version != image_version) {
        return DEVO_FAIL("unsupported image format version");
    }
    if (declared != size) {
        return DEVO_FAIL("image size does not match its header");
    }
    if (image_checksum(bytes, size) != checksum) {
        return DEVO_FAIL("image checksum mismatch (corrupted in transit?)");
    }
    if (reserved != 0) {
        return DEVO_FAIL("reserved header bytes are not zero");
    }
    p.name_length = r.u8();
    p.name = r.here();
    r.take(p.name_length);
    return truncated();
}

bool Verifier::function_index(uint16_t f, bool optional, FunctionKind kind) {
    if (f == isa::no_function) {
        return optional || DEVO_FAIL("required function missing");
    }
    if (f >= p.function_count) {
        return DEVO_FAIL("function index out of range");
    }
    return p.functions[f].kind == kind || DEVO_FAIL("function of the wrong kind");
}

bool Verifier::tables() {
    p.param_count = r.u8();
    if (p.param_count > ProgramLimits::params) {
        return DEVO_FAIL("too many parameters for this target");
    }
    for (int i = 0; i < p.param_count; ++i) {
        ParamInfo& param = p.params[i];
        param.kind = r.u8();
        param.value = r.i32();
        param.low = r.i32();
        param.high = r.i32();
        if (param.low > param.high || param.value < param.low || param.value > param.high) {
            return truncated() && DEVO_FAIL("parameter default outside its range");
        }
    }
    p.slot_count = r.u8();
    if (p.slot_count > ProgramLimits::slots) {
        return DEVO_FAIL("too many slots for this target");
    }
    p.slot_table = r.at();
    for (int i = 0; i < p.slot_count; ++i) {
        SlotInfo& s = p.slots[i];
        uint8_t kind = r.u8();
        s.kind = static_cast<SlotKind>(kind);
        s.broadcast = r.u8() != 0;
        s.low = r.i32();
        s.high = r.i32();
        int32_t init = r.i32();
        s.bit_offset = r.u16();
        s.bit_width = r.u8();
        if (!truncated()) {
            return false;
        }
        if (kind > static_cast<uint8_t>(SlotKind::PortEnd) || s.low > s.high) {
            return DEVO_FAIL("bad slot");
        }
        bool gradient = s.kind == SlotKind::GradientValue;
        if (gradient ? init != isa::undefined_value : (init < s.low || init > s.high)) {
            return DEVO_FAIL("slot initial value outside its range");
        }
        if (s.bit_width > 32) {
            return DEVO_FAIL("slot wider than 32 bits");
        }
        // The core itself writes these slots and reads them from neighbours' records: they are
        // broadcast, and their ranges hold every value the core writes.
        bool core_owned = s.kind != SlotKind::State;
        if (core_owned && !s.broadcast) {
            return DEVO_FAIL("a relay, gradient, source or port slot must be broadcast");
        }
        bool holds_core_values = (s.kind == SlotKind::GradientValue && s.low == 0) ||
                                 (s.kind == SlotKind::SourceFlag && s.low == 0 && s.high == 1) ||
                                 (s.kind == SlotKind::PortEnd && s.low == 0 && s.high == 2) ||
                                 s.kind == SlotKind::State || s.kind == SlotKind::Relay;
        if (!holds_core_values) {
            return DEVO_FAIL("slot range does not hold the values the core writes");
        }
    }
    p.broadcast_bits = r.u16();
    if (p.broadcast_bytes() > ProgramLimits::broadcast_bytes) {
        return DEVO_FAIL("broadcast record too large for this target");
    }
    for (int i = 0; i < p.slot_count; ++i) {
        const SlotInfo& s = p.slots[i];
        if (!s.broadcast) {
            continue;
        }
        uint64_t values = static_cast<uint64_t>(static_cast<int64_t>(s.high) - s.low) + 1 +
                          (s.kind == SlotKind::GradientValue ? 1 : 0);
        if (s.bit_width < 32 && values > (uint64_t{1} << s.bit_width)) {
            return DEVO_FAIL("broadcast slot too narrow for its range");
        }
        if (s.bit_offset + s.bit_width > p.broadcast_bits) {
            return DEVO_FAIL("broadcast slot outside the record");
        }
        for (int j = 0; j < i; ++j) {
            const SlotInfo& t = p.slots[j];
            bool apart = !t.broadcast || t.bit_offset + t.bit_width <= s.bit_offset ||
                         s.bit_offset + s.bit_width <= t.bit_offset;
            if (!apart) {
                return DEVO_FAIL("broadcast slots overlap in the record");
            }
        }
    }
    p.port_count = r.u8();
    if (p.port_count > ProgramLimits::ports) {
        return DEVO_FAIL("too many ports for this target");
    }
    for (int i = 0; i < p.port_count; ++i) {
        PortInfo& port = p.ports[i];
        port.capacity = r.u8();
        port.in_slot = r.u8();
        port.out_slot = r.u8();
        if (!truncated() || !slot_index(port.in_slot) || !slot_index(port.out_slot)) {
            return false;
        }
        if (port.capacity < 1 || port.capacity > 8 ||
            p.slots[port.in_slot].kind != SlotKind::PortEnd ||
            p.slots[port.out_slot].kind != SlotKind::PortEnd) {
            return DEVO_FAIL("bad port");
        }
    }
    p.class_count = r.u8();
    if (p.class_count > ProgramLimits::classes) {
        return DEVO_FAIL("too many neighbour classes for this target");
    }
    for (int i = 0; i < p.class_count; ++i) {
        ClassInfo& c = p.classes[i];
        c.condition = r.u16();
        uint8_t flags = r.u8();
        c.messages = (flags & 1) != 0;
        c.spring = (flags & 2) != 0;
        c.stiffness.is_param = r.u8() != 0;
        c.stiffness.value = r.i32();
        c.length.is_param = r.u8() != 0;
        c.length.value = r.i32();
        if (!truncated()) {
            return false;
        }
        bool bad_k =
            c.stiffness.is_param && (c.stiffness.value < 0 || c.stiffness.value >= p.param_count);
        bool bad_l = c.length.is_param && (c.length.value < 0 || c.length.value >= p.param_count);
        if (bad_k || bad_l) {
            return DEVO_FAIL("spring parameter index out of range");
        }
    }
    p.gradient_count = r.u8();
    if (p.gradient_count > ProgramLimits::gradients) {
        return DEVO_FAIL("too many gradients for this target");
    }
    for (int i = 0; i < p.gradient_count; ++i) {
        GradientInfo& g = p.gradients[i];
        g.value_slot = r.u8();
        g.source_slot = r.u8();
        g.over_link = r.u8() != 0;
        g.port = r.u8();
        g.classes = r.u32();
        g.filter = r.u16();
        g.limit = r.i32();
        if (!truncated() || !slot_index(g.value_slot) || !slot_index(g.source_slot)) {
            return false;
        }
        if (p.slots[g.value_slot].kind != SlotKind::GradientValue ||
            p.slots[g.source_slot].kind != SlotKind::SourceFlag || g.limit < 1 ||
            g.limit > p.slots[g.value_slot].high || (g.over_link && g.port >= p.port_count)) {
            return DEVO_FAIL("bad gradient");
        }
    }
    p.relay_count = r.u8();
    if (p.relay_count > ProgramLimits::relays) {
        return DEVO_FAIL("too many relays for this target");
    }
    for (int i = 0; i < p.relay_count; ++i) {
        RelayInfo& relay = p.relays[i];
        relay.slot = r.u8();
        relay.classes = r.u32();
        relay.by_max = r.u8() != 0;
        if (!truncated() || !slot_index(relay.slot)) {
            return false;
        }
        if (p.slots[relay.slot].kind != SlotKind::Relay) {
            return DEVO_FAIL("bad relay");
        }
    }
    p.message_count = r.u8();
    if (p.message_count > ProgramLimits::messages) {
        return DEVO_FAIL("too many messages for this target");
    }
    for (int i = 0; i < p.message_count; ++i) {
        MessageInfo& m = p.messages[i];
        m.field_count = r.u8();
        if (m.field_count > ProgramLimits::fields) {
            return DEVO_FAIL("too many message fields for this target");
        }
        for (int f = 0; f < m.field_count; ++f) {
            m.low[f] = r.i32();
            m.high[f] = r.i32();
            if (m.low[f] > m.high[f]) {
                return truncated() && DEVO_FAIL("bad message field range");
            }
        }
    }
    p.phase_count = r.u8();
    p.role_count = r.u8();
    if (p.phase_count > ProgramLimits::phases || p.role_count > ProgramLimits::roles) {
        return DEVO_FAIL("too many phases or roles for this target");
    }
    p.init_all = r.u16();
    for (int i = 0; i < p.role_count; ++i) {
        p.init_role[i] = r.u16();
    }
    for (int i = 0; i < p.phase_count; ++i) {
        p.enter_phase[i] = r.u16();
    }
    p.rule_count = r.u8();
    if (p.rule_count > ProgramLimits::rules) {
        return DEVO_FAIL("too many rules for this target");
    }
    for (int i = 0; i < p.rule_count; ++i) {
        p.rules[i].function = r.u16();
        p.rules[i].phase = r.u8();
    }
    p.handler_count = r.u8();
    if (p.handler_count > ProgramLimits::handlers) {
        return DEVO_FAIL("too many handlers for this target");
    }
    for (int i = 0; i < p.handler_count; ++i) {
        p.handlers[i].message = r.u8();
        p.handlers[i].phase = r.u8();
        p.handlers[i].function = r.u16();
        if (p.handlers[i].message >= p.message_count) {
            return truncated() && DEVO_FAIL("handler for an unknown message");
        }
    }
    p.locals = r.u8();
    if (p.locals > ProgramLimits::locals) {
        return DEVO_FAIL("too many locals for this target");
    }
    return truncated();
}

bool Verifier::functions() {
    p.function_count = r.u16();
    if (p.function_count > ProgramLimits::functions) {
        return DEVO_FAIL("too many functions for this target");
    }
    for (int i = 0; i < p.function_count; ++i) {
        FunctionInfo& f = p.functions[i];
        uint32_t offset = r.u32();
        uint32_t length = r.u32();
        if (offset > 0xFFFF || length > 0xFFFF) {
            return truncated() && DEVO_FAIL("function code beyond 64 KB", i);
        }
        f.code_offset = static_cast<uint16_t>(offset);
        f.code_bytes = static_cast<uint16_t>(length);
        uint8_t kind = r.u8();
        f.kind = static_cast<FunctionKind>(kind);
        if (kind > 1) {
            return truncated() && DEVO_FAIL("bad function kind", i);
        }
    }
    p.code_bytes = r.u32();
    p.code = r.here();
    if (p.code_bytes > 0xFFFF || size > 0xFFFF) {
        return truncated() && DEVO_FAIL("image larger than 64 KB");
    }
    if (!r.take(p.code_bytes)) {
        return truncated();
    }
    for (int i = 0; i < p.function_count; ++i) {
        const FunctionInfo& f = p.functions[i];
        if (f.code_offset > p.code_bytes || f.code_bytes > p.code_bytes - f.code_offset ||
            f.code_bytes == 0) {
            return DEVO_FAIL("function code outside the code section", i);
        }
    }
    uint32_t line_bytes = r.u32();
    uint32_t line_end = r.at() + line_bytes;
    if (!truncated() || line_bytes > size - r.at()) {
        return DEVO_FAIL("line table truncated");
    }
    for (int i = 0; i < p.function_count; ++i) {
        p.functions[i].line_entries = r.u16();
        p.functions[i].line_offset = static_cast<uint16_t>(r.at());
        if (!r.take(4u * p.functions[i].line_entries)) {
            return DEVO_FAIL("line table truncated", i);
        }
    }
    if (r.at() != line_end || line_end != size) {
        return DEVO_FAIL("trailing bytes after the line table");
    }
    return true;
}

// Verifies the code of function `f`: decodes every instruction, checks operands, jump targets
// and the stack depth on every path (forward jumps only, so one pass in order suffices:
// every jump target's depth is known before it is reached). Sub-functions are verified first
// (their index is smaller), which bounds query nesting and computes the worst-case steps.
bool Verifier::code(uint16_t f) {
    using isa::Opcode;
    FunctionInfo& info = p.functions[f];
    const uint8_t* code = p.code + info.code_offset;
    const uint32_t length = info.code_bytes;
    // Jumps not yet reached, with the stack depth they arrive with (kept small: no heap, and
    // the robot's stack is 1 KB).
    struct Pending {
        uint32_t target;
        int depth;
    } pending[24];
    int pending_count = 0;
    int depth = 0;
    int max_depth = 0;
    int height = 0;
    bool reachable = true;
    bool ended = false;
    for (uint32_t pc = 0; pc < length;) {
        for (int i = 0; i < pending_count;) {
            if (pending[i].target < pc) {
                return DEVO_FAIL("jump into the middle of an instruction", f, pending[i].target);
            }
            if (pending[i].target != pc) {
                ++i;
                continue;
            }
            if (reachable && pending[i].depth != depth) {
                return DEVO_FAIL("stack depth differs between paths", f, pc);
            }
            depth = pending[i].depth;
            reachable = true;
            pending[i] = pending[--pending_count];
        }
        if (!reachable) {
            return DEVO_FAIL("unreachable code", f, pc);
        }
        uint8_t byte = code[pc];
        if (!isa::is_opcode(byte)) {
            return DEVO_FAIL("unknown opcode", f, pc);
        }
        Opcode op = static_cast<Opcode>(byte);
        const isa::OpcodeInfo& oi = isa::info(op);
        uint32_t size_of = 1 + static_cast<uint32_t>(isa::operand_bytes(oi.format));
        if (size_of > length - pc) {
            return DEVO_FAIL("instruction runs past the end of its function", f, pc);
        }
        const uint8_t* a = code + pc + 1;
        if (!operands(f, pc, oi.operands, a, height)) {
            return false;
        }
        // (A row with variable pops names a message: isa.h checks it.)
        int pops = isa::pops_of(oi, oi.pops < 0 ? p.messages[a[0]].field_count : 0);
        if (isa::is_jump(op)) {
            // A jump pops its POPS on both ways out; KEEP_IF_x pushes its value back at the
            // target (PUSHES), and only JUMP does not fall through.
            int32_t offset = static_cast<int16_t>(a[0] | a[1] << 8);
            if (offset < 0) {
                return DEVO_FAIL("backward jump (genome code has no loops)", f, pc);
            }
            uint32_t target = pc + size_of + static_cast<uint32_t>(offset);
            if (target >= length) {
                return DEVO_FAIL("jump target outside the function", f, pc);
            }
            if (depth < pops) {
                return DEVO_FAIL("stack underflow", f, pc);
            }
            if (pending_count == static_cast<int>(sizeof pending / sizeof pending[0])) {
                return DEVO_FAIL("too many open branches for the verifier", f, pc);
            }
            pending[pending_count++] = {target, depth - pops + oi.pushes};
            depth -= pops;
            reachable = op != Opcode::JUMP;
            pc += size_of;
            continue;
        }
        if (depth < pops) {
            return DEVO_FAIL("stack underflow", f, pc);
        }
        depth = depth - pops + oi.pushes;
        if (depth > ProgramLimits::stack) {
            return DEVO_FAIL("stack deeper than this target allows", f, pc);
        }
        max_depth = depth > max_depth ? depth : max_depth;
        if (op == Opcode::RETURN || op == Opcode::RETURN_VALUE) {
            bool value = op == Opcode::RETURN_VALUE;
            if (value != (info.kind == FunctionKind::Value)) {
                return DEVO_FAIL("return of the wrong kind", f, pc);
            }
            if (depth != 0) {
                return DEVO_FAIL("values left on the stack at return", f, pc);
            }
            reachable = false;
            ended = pc + size_of == length;
        }
        pc += size_of;
    }
    if (pending_count != 0) {
        return DEVO_FAIL("jump into the middle of an instruction", f, pending[0].target);
    }
    if (!ended || reachable) {
        return DEVO_FAIL("function does not end with a return", f, length);
    }
    info.max_stack = static_cast<uint8_t>(max_depth);
    info.query_height = static_cast<uint8_t>(height);
    return true;
}

// Checks the operands `a` of the instruction at `pc` of function `f` by their kind (isa.h's
// OPERANDS column) against the program's tables. Jump offsets are checked with the stack
// depths, in code(); a query's sub-functions raise `height`, the query nesting below `f`.
bool Verifier::operands(uint16_t f, uint32_t pc, isa::OperandKind kind, const uint8_t* a,
                        int& height) {
    using K = isa::OperandKind;
    // An instruction without operands may end the code section: read nothing past it.
    const uint32_t u8 = kind == K::None ? 0 : a[0];
    switch (kind) {
    case K::None:
    case K::Constant:
    case K::Jump:
    case K::JumpOnConstant:
        return true;
    case K::Slot:
    case K::WritableSlot:
    case K::BroadcastSlot: {
        uint32_t slot = static_cast<uint32_t>(a[0] | a[1] << 8);
        if (slot >= p.slot_count) {
            return DEVO_FAIL("slot index out of range", f, pc);
        }
        if (kind == K::BroadcastSlot && !p.slots[slot].broadcast) {
            return DEVO_FAIL("reads a private slot of a neighbour", f, pc);
        }
        bool writable =
            p.slots[slot].kind == SlotKind::State || p.slots[slot].kind == SlotKind::Relay;
        return kind != K::WritableSlot || writable ||
               DEVO_FAIL("stores into a slot the core owns", f, pc);
    }
    case K::Param:
        return static_cast<uint32_t>(a[0] | a[1] << 8) < p.param_count ||
               DEVO_FAIL("parameter index out of range", f, pc);
    case K::Local:
        return u8 < p.locals || DEVO_FAIL("local index out of range", f, pc);
    case K::QueryDepth:
        return u8 < ProgramLimits::query_depth || DEVO_FAIL("query depth out of range", f, pc);
    case K::Field:
        return u8 < ProgramLimits::fields || DEVO_FAIL("message field index out of range", f, pc);
    case K::Class:
        return u8 < p.class_count || DEVO_FAIL("class index out of range", f, pc);
    case K::LinkSelector: {
        bool any_end_of = (u8 & isa::link_any_end_of) != 0;
        bool bad = any_end_of ? (u8 & 0x7F) >= p.port_count : u8 >= 2u * p.port_count;
        return u8 == isa::any_port || !bad || DEVO_FAIL("port index out of range", f, pc);
    }
    case K::PortEnd:
        return u8 < 2u * p.port_count || DEVO_FAIL("port end out of range", f, pc);
    case K::Gradient:
        return u8 < p.gradient_count || DEVO_FAIL("gradient index out of range", f, pc);
    case K::Message:
    case K::MessageToClasses: // (any class mask: bits past the last class select nobody)
        return u8 < p.message_count || DEVO_FAIL("message index out of range", f, pc);
    case K::Motion:
        return u8 <= static_cast<uint32_t>(isa::Motion::Halt) || DEVO_FAIL("unknown motion", f, pc);
    case K::Query:
        return query(f, pc, a, height);
    }
    return DEVO_FAIL("unknown operand kind", f, pc);
}

// QUERY operands: kind u8, depth u8, classes u32, filter u16, value u16.
bool Verifier::query(uint16_t f, uint32_t pc, const uint8_t* a, int& height) {
    uint8_t kind = a[0];
    uint8_t query_depth = a[1];
    uint16_t filter = static_cast<uint16_t>(a[6] | a[7] << 8);
    uint16_t value = static_cast<uint16_t>(a[8] | a[9] << 8);
    if (kind > static_cast<uint8_t>(isa::QueryKind::ArgMax)) {
        return DEVO_FAIL("unknown query kind", f, pc);
    }
    if (query_depth >= ProgramLimits::query_depth) {
        return DEVO_FAIL("queries nested too deeply", f, pc);
    }
    bool wants_value = kind >= static_cast<uint8_t>(isa::QueryKind::Min);
    if ((value != isa::no_function) != wants_value) {
        return DEVO_FAIL("query value function missing or unexpected", f, pc);
    }
    const uint16_t subs[2] = {filter, value};
    for (uint16_t sub : subs) {
        if (sub == isa::no_function) {
            continue;
        }
        if (sub >= f || p.functions[sub].kind != FunctionKind::Value) {
            return DEVO_FAIL("query function must be an earlier value function", f, pc);
        }
        // Nesting is bounded along the chain of sub-functions, not by the depth operand: each
        // level costs interpreter stack and multiplies the work.
        int below = 1 + p.functions[sub].query_height;
        if (below > ProgramLimits::query_depth) {
            return DEVO_FAIL("queries nested too deeply", f, pc);
        }
        height = below > height ? below : height;
    }
    return true;
}

// Cross-table references, checked once every table and function is known.
bool Verifier::bounds() {
    for (int i = 0; i < p.class_count; ++i) {
        if (!function_index(p.classes[i].condition, false, FunctionKind::Value)) {
            return false;
        }
    }
    for (int i = 0; i < p.gradient_count; ++i) {
        if (!function_index(p.gradients[i].filter, true, FunctionKind::Value)) {
            return false;
        }
    }
    if (!function_index(p.init_all, true, FunctionKind::Body)) {
        return false;
    }
    for (int i = 0; i < p.role_count; ++i) {
        if (!function_index(p.init_role[i], true, FunctionKind::Body)) {
            return false;
        }
    }
    for (int i = 0; i < p.phase_count; ++i) {
        if (!function_index(p.enter_phase[i], true, FunctionKind::Body)) {
            return false;
        }
    }
    for (int i = 0; i < p.rule_count; ++i) {
        bool phase_ok = p.rules[i].phase == 0xFF || p.rules[i].phase < p.phase_count;
        if (!phase_ok) {
            return DEVO_FAIL("rule in an unknown phase");
        }
        if (!function_index(p.rules[i].function, false, FunctionKind::Body)) {
            return false;
        }
    }
    for (int i = 0; i < p.handler_count; ++i) {
        bool phase_ok = p.handlers[i].phase == 0xFF || p.handlers[i].phase < p.phase_count;
        if (!phase_ok) {
            return DEVO_FAIL("handler in an unknown phase");
        }
        if (!function_index(p.handlers[i].function, false, FunctionKind::Body)) {
            return false;
        }
    }
    return true;
}

} // namespace

VerifyError load_program(const uint8_t* bytes, uint32_t size, Program& program) {
    program = Program{};
    Verifier v{bytes, size, program};
    if (size < image_fixed_header) {
        v.fail("image truncated", __LINE__, -1, 0);
        return v.error;
    }
    program.image = bytes;
    program.image_bytes = size;
    if (!v.header() || !v.tables() || !v.functions()) {
        return v.error;
    }
    for (uint16_t f = 0; f < program.function_count; ++f) {
        if (!v.code(f)) {
            return v.error;
        }
    }
    if (!v.bounds()) {
        return v.error;
    }
    return v.error;
}

} // namespace devo::core
