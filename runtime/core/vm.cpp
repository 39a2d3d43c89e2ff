// The bytecode interpreter. The verifier has checked every operand, jump and stack depth of
// the program, so the loop decodes without bounds checks of its own.
#include "runtime/core/vm.h"

#include "runtime/core/semantics.h"

// Threaded dispatch (labels as values, a GCC and clang extension) on the host; the robot keeps
// the switch, which is smaller. Both run the same handlers.
#ifndef DEVO_VM_THREADED
#if defined(__GNUC__) && !defined(DEVO_TARGET_PSISWARM)
#define DEVO_VM_THREADED 1
#else
#define DEVO_VM_THREADED 0
#endif
#endif

#if DEVO_VM_THREADED && defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpedantic" // labels as values
#endif

namespace devo::core {

namespace {

// Bytes taken by an opcode's operands (a constant in each handler).
constexpr int operand_bytes_of(isa::Opcode op) {
    return isa::operand_bytes(isa::info(op).format);
}

} // namespace

int Interpreter::pop_fields(const int32_t* stack, int sp, uint8_t message, int32_t* fields) const {
    for (int f = program_.messages[message].field_count - 1; f >= 0; --f) {
        fields[f] = stack[--sp];
    }
    return sp;
}

// QUERY operands: kind u8, depth u8, classes u32, filter u16, value u16.
int32_t Interpreter::query(Agent& agent, const uint8_t* a) const {
    auto kind = static_cast<isa::QueryKind>(a[0]);
    uint8_t depth = a[1];
    uint32_t classes = static_cast<uint32_t>(read_i32(a + 2));
    uint16_t filter = read_u16(a + 6);
    uint16_t value_function = read_u16(a + 8);
    if (classes == isa::all_classes && filter == isa::no_function) {
        // Every neighbour qualifies: `count(n)`, `exists(n)` need no loop.
        if (kind == isa::QueryKind::Count) {
            return agent.neighbour_count();
        }
        if (kind == isa::QueryKind::Exists) {
            return agent.neighbour_count() > 0 ? 1 : 0;
        }
    }
    int32_t saved = agent.current(depth);
    int32_t count = 0;
    int32_t best = isa::undefined_value;
    int32_t best_neighbour = isa::nobody;
    for (int n = 0; n < agent.neighbour_count(); ++n) {
        uint8_t c = agent.neighbour(n).neighbour_class;
        if (classes != isa::all_classes && (c == 0xFF || !(classes >> c & 1u))) {
            continue;
        }
        agent.set_current(depth, n);
        if (filter != isa::no_function && call(agent, filter) == 0) {
            continue;
        }
        if (kind == isa::QueryKind::Exists) {
            count = 1;
            break;
        }
        if (kind == isa::QueryKind::Count) {
            ++count;
            continue;
        }
        int32_t v = call(agent, value_function);
        if (v == isa::undefined_value) {
            continue; // an undefined value never wins
        }
        bool lower = kind == isa::QueryKind::Min || kind == isa::QueryKind::ArgMin;
        // Neighbours come in id order, so a strict comparison keeps the lowest id on ties.
        if (best == isa::undefined_value || (lower ? v < best : v > best)) {
            best = v;
            best_neighbour = n;
        }
    }
    agent.set_current(depth, saved);
    switch (kind) {
    case isa::QueryKind::Exists:
    case isa::QueryKind::Count:
        return count;
    case isa::QueryKind::Min:
    case isa::QueryKind::Max:
        return best;
    case isa::QueryKind::ArgMin:
    case isa::QueryKind::ArgMax:
        return best_neighbour;
    }
    return 0;
}

int32_t Interpreter::call(Agent& agent, uint16_t function) const {
    using isa::Opcode;
    namespace s = semantics;
    const FunctionInfo& info = program_.functions[function];
    const uint8_t* pc = program_.code + info.code_offset;
#ifdef DEVO_TARGET_PSISWARM
    // On the robot the operand stack is as deep as the verifier found this function to need,
    // not the ProgramLimits::stack maximum: queries nest calls inside calls on a 1 KB stack,
    // and most functions need two or three entries, not 32. (On the host the fixed array is
    // faster: calls from gradient filters are many.)
    auto* stack = static_cast<int32_t*>(
        __builtin_alloca(sizeof(int32_t) * (info.max_stack > 0 ? info.max_stack : 1)));
#else
    int32_t stack[ProgramLimits::stack];
#endif
    int sp = 0; // next free entry
    int32_t fields[ProgramLimits::fields];
#define POP() (stack[--sp])
#define PUSH(v) (stack[sp++] = (v))
#if DEVO_VM_THREADED
    // Each handler jumps straight to the next one: one indirect jump per handler predicts far
    // better than the switch's single one. The table has a label for every opcode of isa.h, at
    // its byte (isa.h keeps its rows in byte order).
#define DEVO_VM_LABEL(name, byte, format, operands, pops, pushes, meaning) &&op_##name,
    static void* const handlers[] = {DEVO_OPCODES(DEVO_VM_LABEL)};
#undef DEVO_VM_LABEL
#define TARGET(name)                                                                               \
    case Opcode::name:                                                                             \
        op_##name : pc = operand + operand_bytes_of(Opcode::name);
#define DISPATCH()                                                                                 \
    do {                                                                                           \
        operand = pc + 1;                                                                          \
        goto* handlers[*pc];                                                                       \
    } while (0)
#else
#define TARGET(name)                                                                               \
    case Opcode::name:                                                                             \
        pc = operand + operand_bytes_of(Opcode::name);
#define DISPATCH() continue
#endif
    // Each handler sets `pc` to the next instruction from its own operand size, a constant:
    // the address of the next instruction never waits for a load, only the jump does.
    for (;;) {
        auto op = static_cast<Opcode>(*pc);
        const uint8_t* operand = pc + 1;
        switch (op) {
            TARGET(PUSH)
            PUSH(read_i32(operand));
            DISPATCH();
            TARGET(PUSH_SMALL)
            PUSH(static_cast<int8_t>(operand[0]));
            DISPATCH();
            TARGET(LOAD)
            PUSH(agent.load(read_u16(operand)));
            DISPATCH();
            TARGET(STORE)
            agent.store(read_u16(operand), POP());
            DISPATCH();
            TARGET(PARAM)
            PUSH(agent.param(read_u16(operand)));
            DISPATCH();
            TARGET(LOCAL_GET)
            PUSH(agent.local(operand[0]));
            DISPATCH();
            TARGET(LOCAL_SET)
            agent.local(operand[0]) = POP();
            DISPATCH();
            TARGET(NFIELD) {
                int32_t n = POP();
                PUSH(agent.neighbour_field(n, read_u16(operand)));
                DISPATCH();
            }
            TARGET(NFIELD_CURRENT)
            PUSH(agent.neighbour_field(agent.current(0), read_u16(operand)));
            DISPATCH();
            TARGET(LOAD_DEFINED)
            PUSH(s::unary(Opcode::DEFINED, agent.load(read_u16(operand))));
            DISPATCH();
            TARGET(EQ_SMALL)
            stack[sp - 1] = s::binary(Opcode::EQ, stack[sp - 1], static_cast<int8_t>(operand[0]));
            DISPATCH();
            TARGET(NDIST) {
                int32_t n = POP();
                PUSH(agent.neighbour_distance(n));
                DISPATCH();
            }
            TARGET(NANGLE) {
                int32_t n = POP();
                PUSH(agent.neighbour_angle(n));
                DISPATCH();
            }
            TARGET(CURRENT)
            PUSH(agent.current(operand[0]));
            DISPATCH();
            TARGET(SENDER)
            PUSH(agent.sender());
            DISPATCH();
            TARGET(FIELD)
            PUSH(agent.field(operand[0]));
            DISPATCH();
            TARGET(PHASE)
            PUSH(agent.phase());
            DISPATCH();
#define DEVO_VM_BINARY(NAME)                                                                       \
    TARGET(NAME) {                                                                                 \
        int32_t b = POP();                                                                         \
        stack[sp - 1] = s::binary(Opcode::NAME, stack[sp - 1], b);                                 \
        DISPATCH();                                                                                \
    }
#define DEVO_VM_UNARY(NAME)                                                                        \
    TARGET(NAME)                                                                                   \
    stack[sp - 1] = s::unary(Opcode::NAME, stack[sp - 1]);                                         \
    DISPATCH();
            DEVO_VM_BINARY(ADD)
            DEVO_VM_BINARY(SUB)
            DEVO_VM_BINARY(MUL)
            DEVO_VM_BINARY(DIV)
            DEVO_VM_BINARY(MOD)
            DEVO_VM_BINARY(MIN)
            DEVO_VM_BINARY(MAX)
            DEVO_VM_BINARY(HADD)
            DEVO_VM_BINARY(HSUB)
            DEVO_VM_BINARY(HMUL)
            DEVO_VM_BINARY(HDIV)
            DEVO_VM_BINARY(HMOD)
            DEVO_VM_BINARY(HMIN)
            DEVO_VM_BINARY(HMAX)
            DEVO_VM_BINARY(EQ)
            DEVO_VM_BINARY(NE)
            DEVO_VM_BINARY(LT)
            DEVO_VM_BINARY(LE)
            DEVO_VM_BINARY(GT)
            DEVO_VM_BINARY(GE)
            DEVO_VM_BINARY(HLT)
            DEVO_VM_BINARY(HLE)
            DEVO_VM_BINARY(HGT)
            DEVO_VM_BINARY(HGE)
            DEVO_VM_BINARY(DEFINED_OR)
            DEVO_VM_UNARY(NEG)
            DEVO_VM_UNARY(ABS)
            DEVO_VM_UNARY(HNEG)
            DEVO_VM_UNARY(HABS)
            DEVO_VM_UNARY(NOT)
            DEVO_VM_UNARY(DEFINED)
#undef DEVO_VM_BINARY
#undef DEVO_VM_UNARY
            TARGET(IS_CLASS)
            stack[sp - 1] = agent.neighbour_in_class(stack[sp - 1], operand[0]);
            DISPATCH();
            TARGET(LINKED)
            stack[sp - 1] = agent.linked_with(stack[sp - 1], operand[0]);
            DISPATCH();
            TARGET(RANDOM) {
                int32_t high = POP();
                stack[sp - 1] = agent.random(stack[sp - 1], high);
                DISPATCH();
            }
            TARGET(QUERY)
            PUSH(query(agent, operand));
            DISPATCH();
            TARGET(JUMP)
            pc += static_cast<int16_t>(read_u16(operand));
            DISPATCH();
            TARGET(JUMP_IF_FALSE)
            if (POP() == 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            }
            DISPATCH();
            TARGET(JUMP_IF_TRUE)
            if (POP() != 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            }
            DISPATCH();
            TARGET(JUMP_IF_NE_SMALL)
            if (s::binary(Opcode::EQ, POP(), static_cast<int8_t>(operand[2])) == 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            }
            DISPATCH();
            TARGET(JUMP_IF_EQ_SMALL)
            if (s::binary(Opcode::EQ, POP(), static_cast<int8_t>(operand[2])) != 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            }
            DISPATCH();
            TARGET(KEEP_IF_FALSE)
            if (stack[sp - 1] == 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            } else {
                --sp;
            }
            DISPATCH();
            TARGET(KEEP_IF_TRUE)
            if (stack[sp - 1] != 0) {
                pc += static_cast<int16_t>(read_u16(operand));
            } else {
                --sp;
            }
            DISPATCH();
            TARGET(POP)
            --sp;
            DISPATCH();
            TARGET(PORT_OPEN)
            agent.open_port(operand[0]);
            DISPATCH();
            TARGET(PORT_CLOSE)
            agent.close_port(operand[0]);
            DISPATCH();
            TARGET(SOURCE_BECOME)
            agent.become_source(operand[0]);
            DISPATCH();
            TARGET(SOURCE_STOP)
            agent.stop_source(operand[0]);
            DISPATCH();
            TARGET(HANDOVER)
            agent.handover(operand[0], POP());
            DISPATCH();
            TARGET(SEND) {
                sp = pop_fields(stack, sp, operand[0], fields);
                agent.send(operand[0], POP(), fields);
                DISPATCH();
            }
            TARGET(BROADCAST) {
                sp = pop_fields(stack, sp, operand[0], fields);
                agent.broadcast(operand[0], static_cast<uint32_t>(read_i32(operand + 1)), fields);
                DISPATCH();
            }
            TARGET(MOVE)
            agent.move(operand[0]);
            DISPATCH();
            TARGET(RETURN)
            return 0;
            TARGET(RETURN_VALUE)
            return stack[sp - 1];
        case Opcode::Count:
            return 0;
        }
    }
#undef POP
#undef PUSH
#undef TARGET
#undef DISPATCH
}

} // namespace devo::core
