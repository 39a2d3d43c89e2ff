// The agent core's step: sense, fields, handlers, rules, links, motion, broadcast.
#include "runtime/core/agent.h"

#include "runtime/core/semantics.h"

#if DEVO_SPRING_LANES
#include <immintrin.h>
#endif
#include <stddef.h>

namespace devo::core {

namespace {

constexpr uint8_t no_class = 0xFF;

int32_t spring_value(const int32_t* params, const SpringOperand& o) {
    return o.is_param ? params[o.value] : o.value;
}

#if DEVO_CLASS_MEMO
// Whether function `f`, a class condition, reads only what the class memo is keyed by (this
// agent's slots, phase and links, parameters, and neighbour n's id and record) and has no
// effect, so that skipping it changes nothing. A whitelist: neighbour n may be used only as
// the operand of a field read or a link test right after CURRENT 0, where no jump lands, so
// that no other neighbour, nor n's place in the table, is ever read.
//
// What it reads is added to `keys`: this agent's slots (LOAD), and the bits of neighbour n's
// record (field reads), so that the memo compares only those.
struct MemoKeys {
    bool own[ProgramLimits::slots];
    uint64_t record[ProgramLimits::broadcast_bytes / 8];
};

void key_field(const Program& p, uint16_t slot, MemoKeys& keys) {
    const SlotInfo& s = p.slots[slot];
    for (int bit = s.bit_offset; bit < s.bit_offset + s.bit_width; ++bit) {
        keys.record[bit / 64] |= uint64_t{1} << (bit % 64);
    }
}

bool memoisable(const Program& p, uint16_t f, MemoKeys& keys) {
    using isa::Opcode;
    const FunctionInfo& info = p.functions[f];
    const uint8_t* code = p.code + info.code_offset;
    auto u16_at = [&](uint32_t pc) {
        return static_cast<uint16_t>(code[pc + 1] | code[pc + 2] << 8);
    };
    auto size_at = [&](uint32_t pc) {
        return 1 + static_cast<uint32_t>(
                       isa::operand_bytes(isa::info(static_cast<Opcode>(code[pc])).format));
    };
    auto jumped_to = [&](uint32_t at) {
        for (uint32_t pc = 0; pc < info.code_bytes; pc += size_at(pc)) {
            if (isa::is_jump(static_cast<Opcode>(code[pc])) &&
                pc + size_at(pc) + static_cast<uint32_t>(static_cast<int16_t>(u16_at(pc))) == at) {
                return true;
            }
        }
        return false;
    };
    for (uint32_t pc = 0; pc < info.code_bytes; pc += size_at(pc)) {
        auto op = static_cast<Opcode>(code[pc]);
        if (isa::is_jump(op)) {
            continue; // control flow only
        }
        switch (op) {
        case Opcode::CURRENT: {
            uint32_t next = pc + size_at(pc);
            auto use = next < info.code_bytes ? static_cast<Opcode>(code[next]) : Opcode::RETURN;
            if (code[pc + 1] != 0 || (use != Opcode::NFIELD && use != Opcode::LINKED) ||
                jumped_to(next)) {
                return false;
            }
            if (use == Opcode::NFIELD) {
                key_field(p, u16_at(next), keys);
            }
            pc = next; // the read of n goes with it
            break;
        }
        case Opcode::NFIELD_CURRENT:
            key_field(p, u16_at(pc), keys);
            break;
        case Opcode::LOAD:
        case Opcode::LOAD_DEFINED:
            keys.own[u16_at(pc)] = true;
            break;
        case Opcode::PUSH:
        case Opcode::PUSH_SMALL:
        case Opcode::PARAM:
        case Opcode::PHASE:
        case Opcode::ADD:
        case Opcode::SUB:
        case Opcode::MUL:
        case Opcode::DIV:
        case Opcode::MOD:
        case Opcode::NEG:
        case Opcode::ABS:
        case Opcode::MIN:
        case Opcode::MAX:
        case Opcode::HADD:
        case Opcode::HSUB:
        case Opcode::HMUL:
        case Opcode::HDIV:
        case Opcode::HMOD:
        case Opcode::HNEG:
        case Opcode::HABS:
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
        case Opcode::NOT:
        case Opcode::DEFINED:
        case Opcode::DEFINED_OR:
        case Opcode::EQ_SMALL:
        case Opcode::POP:
        case Opcode::RETURN_VALUE:
            break;
        default: // another neighbour, geometry, randomness, messages, locals, effects
            return false;
        }
    }
    return true;
}

#endif

#if DEVO_PUBLISH_CACHE || DEVO_STEP_MEMO
// The publish cache's copy of the slots (a few dozen bytes: inline loops, two slots at a time, not
// library calls).
bool same_slots(const int32_t* a, const int32_t* b, int count) {
    uint64_t diff = count % 2 == 0 ? 0 : static_cast<uint32_t>(a[count - 1] ^ b[count - 1]);
    for (int s = 0; s + 1 < count; s += 2) {
        uint64_t x;
        uint64_t y;
        __builtin_memcpy(&x, a + s, 8);
        __builtin_memcpy(&y, b + s, 8);
        diff |= x ^ y;
    }
    return diff == 0;
}
void copy_slots(int32_t* to, const int32_t* from, int count) {
    for (int s = 0; s + 1 < count; s += 2) {
        uint64_t x;
        __builtin_memcpy(&x, from + s, 8);
        __builtin_memcpy(to + s, &x, 8);
    }
    if (count % 2 != 0) {
        to[count - 1] = from[count - 1];
    }
}
#endif

// k * stretch / 1000, truncated toward zero (k in 0..100000 thousandths). On the robot in 32
// bits, since 64-bit division is a library routine there; the host's 64-bit product gives the
// same number (q*k*1000 + r*k over 1000 is q*k + r*k/1000 when r*k has the sign of q).
int32_t spring_force(int32_t stretch, int32_t k) {
#ifdef DEVO_TARGET_PSISWARM
    return stretch / 1000 * k + (stretch % 1000) * k / 1000;
#else
    return static_cast<int32_t>(static_cast<int64_t>(stretch) * k / 1000);
#endif
}

} // namespace

namespace {
// Calls visit(op, code + pc) for each instruction of each function of a verified program.
template <typename Visit>
void for_each_instruction(const Program& p, Visit&& visit) {
    for (int f = 0; f < p.function_count; ++f) {
        const FunctionInfo& info = p.functions[f];
        const uint8_t* code = p.code + info.code_offset;
        for (uint32_t pc = 0; pc < info.code_bytes;) {
            auto op = static_cast<isa::Opcode>(code[pc]);
            visit(op, code + pc);
            pc += 1 + static_cast<uint32_t>(isa::operand_bytes(isa::info(op).format));
        }
    }
}
} // namespace

bool reads_neighbour_geometry(const Program& p) {
    bool reads = false;
    for_each_instruction(p, [&](isa::Opcode op, const uint8_t*) {
        reads = reads || op == isa::Opcode::NDIST || op == isa::Opcode::NANGLE;
    });
    return reads;
}

#if DEVO_STEP_MEMO
namespace {
// Which slots the functions read: of a neighbour (NFIELD, NFIELD_CURRENT), and their values
// on this agent (LOAD; not LOAD_DEFINED, which reads only whether it is defined).
struct SlotsRead {
    bool of_neighbours[ProgramLimits::slots];
    bool values[ProgramLimits::slots];
};

void slots_read(const Program& p, SlotsRead& read) {
    for_each_instruction(p, [&](isa::Opcode op, const uint8_t* at) {
        auto slot = [&] { // verified
            return static_cast<unsigned>(at[1] | at[2] << 8) % ProgramLimits::slots;
        };
        if (op == isa::Opcode::NFIELD || op == isa::Opcode::NFIELD_CURRENT) {
            read.of_neighbours[slot()] = true;
        } else if (op == isa::Opcode::LOAD) {
            read.values[slot()] = true;
        }
    });
}
} // namespace
#endif

bool needs_neighbour_geometry(const Program& p) {
    for (int c = 0; c < p.class_count; ++c) {
        if (p.classes[c].spring) {
            return true;
        }
    }
    return reads_neighbour_geometry(p);
}

// ---------------------------------------------------------------- set-up and the world

void Agent::start(const Program& program, const GenomeCode& code, AgentId id, uint8_t role,
                  uint32_t seed, const int32_t* params) {
    program_ = &program;
    code_ = &code;
    id_ = id;
#if DEVO_PUBLISH_CACHE
    published_valid_ = false;
#endif
#if DEVO_CLASS_MEMO
    links_version_ = 0;
    classes_memoisable_ = code.memoise_classes();
    MemoKeys keys{};
    for (int c = 0; c < program.class_count; ++c) {
        classes_memoisable_ =
            classes_memoisable_ && memoisable(program, program.classes[c].condition, keys);
    }
    memo_valid_ = false;
    memo_count_ = 0;
    memo_words_ = program.broadcast_words();
    memo_[0][0].id = memo_[1][0].id = no_agent; // the sentinels of the empty memo
    for (int w = 0; w < ProgramLimits::broadcast_bytes / 8; ++w) {
        memo_record_mask_[w] = keys.record[w];
    }
    memo_own_count_ = 0;
    for (uint16_t slot = 0; slot < program.slot_count; ++slot) {
        if (keys.own[slot]) {
            memo_own_[memo_own_count_++] = slot;
        }
    }
#endif
#if DEVO_STEP_MEMO
    steps_memoisable_ = code.memoise_steps();
    rest_geometry_ = reads_neighbour_geometry(program);
    resting_ = false;
    rest_words_ = program.broadcast_words();
    replayed_steps_ = 0;
    // A gradient over classes whose neighbours' values no function reads: only its own update
    // does (a relay, a port or a gradient over links has slots of its own).
    SlotsRead read{};
    slots_read(program, read);
    for (uint64_t& word : rest_field_mask_) {
        word = 0;
    }
    field_gradient_count_ = 0;
    value_free_count_ = 0;
    for (int g = 0; g < program.gradient_count; ++g) {
        const GradientInfo& info = program.gradients[g];
        const SlotInfo& slot = program.slots[info.value_slot];
        if (!info.over_link && !read.values[info.value_slot]) {
            value_free_slots_[value_free_count_++] = info.value_slot;
        }
        if (info.over_link || !slot.broadcast || read.of_neighbours[info.value_slot]) {
            continue;
        }
        field_gradients_[field_gradient_count_++] = {static_cast<uint8_t>(g),
                                                     !read.values[info.value_slot]};
        for (int bit = slot.bit_offset; bit < slot.bit_offset + slot.bit_width; ++bit) {
            rest_field_mask_[bit / 64] |= uint64_t{1} << (bit % 64);
        }
    }
#endif
    random_state_ = (seed ^ (0x9E3779B9u * (static_cast<uint32_t>(id) + 1))) | 1u;
    phase_ = 0;
    entered_ = false;
    neighbour_count_ = inbox_count_ = outbox_count_ = link_count_ = 0;
    lost_messages_ = 0;
    for (int i = 0; i < program.param_count; ++i) {
        params_[i] = params ? params[i] : program.params[i].value;
    }
    static_assert(ProgramLimits::classes <= 32, "a class's spring is a bit of a word");
    spring_classes_ = 0;
    for (int c = 0; c < program.class_count; ++c) {
        const ClassInfo& info = program.classes[c];
        springs_[c] = {semantics::clamp(spring_value(params_, info.stiffness), 0, 100000),
                       spring_value(params_, info.length)};
        spring_classes_ |= info.spring ? uint32_t{1} << c : 0;
    }
    for (int i = 0; i < program.slot_count; ++i) {
        slots_[i] = program.slot_init(i);
    }
    for (int i = 0; i < ProgramLimits::ports; ++i) {
        asked_[i] = no_agent;
        asked_age_[i] = 0;
    }
    for (int i = 0; i < ProgramLimits::locals; ++i) {
        locals_[i] = 0;
    }
    // Records are read 8 bytes at a time (record.h): no byte of them is ever indeterminate.
    for (NeighbourEntry& n : neighbours_) {
        n = NeighbourEntry{};
    }
    for (uint8_t& byte : neighbour_records_) {
        byte = 0;
    }
    for (uint8_t& byte : record_) {
        byte = 0;
    }
    for (int i = 0; i < ProgramLimits::query_depth; ++i) {
        current_[i] = isa::nobody; // CURRENT outside its query reads nobody, never garbage
    }
    motion_ = isa::Motion::Springs;
    pull_ = {0, 0};
    if (program.init_all != isa::no_function) {
        code.call(*this, program.init_all);
    }
    if (role < program.role_count && program.init_role[role] != isa::no_function) {
        code.call(*this, program.init_role[role]);
    }
    publish();
    outbox_count_ = 0; // set-up sends nothing
}

void Agent::set_neighbours(const Neighbour* neighbours, int count) {
    NeighbourEntry* table = replace_neighbours(count);
    for (int i = 0; i < neighbour_count_; ++i) {
        const Neighbour& n = neighbours[i];
        table[i] = {n.id, n.neighbour_class, n.angle, n.distance};
        copy_record(replace_record(i), n.record, program_->broadcast_bytes());
    }
}

namespace {
// Asks the cache for every 64-byte line that [start, start + bytes) touches.
void prefetch_lines(const void* start, int bytes) {
    const char* first = static_cast<const char*>(start);
    const char* last = first + bytes - 1;
    for (const char* at = first; at <= last; at += 64) {
        __builtin_prefetch(at);
    }
    if (bytes > 0) {
        __builtin_prefetch(last);
    }
}
} // namespace

void Agent::prefetch_step() const {
    const Program& p = *program_;
    // The members before record_ are what every step reads first (agent.h).
    prefetch_lines(this, static_cast<int>(reinterpret_cast<const char*>(record_) -
                                          reinterpret_cast<const char*>(this)));
    prefetch_lines(record_, p.broadcast_bytes());
    prefetch_lines(slots_, 4 * p.slot_count);
    prefetch_lines(params_, 4 * p.param_count);
    prefetch_lines(links_, static_cast<int>(sizeof(Link)) * link_count_);
    prefetch_lines(neighbours_, static_cast<int>(sizeof(NeighbourEntry)) * neighbour_count_);
    prefetch_lines(neighbour_records_, 8 * p.broadcast_words() * neighbour_count_);
#if DEVO_PUBLISH_CACHE
    prefetch_lines(published_, 4 * p.slot_count);
#endif
#if DEVO_STEP_MEMO
    if (steps_memoisable_) {
        // What deciding whether the step is at rest reads, and a step run saves.
        prefetch_lines(rest_ids_, static_cast<int>(sizeof(AgentId)) * neighbour_count_);
        prefetch_lines(rest_classes_, neighbour_count_);
        prefetch_lines(rest_records_, 8 * rest_words_ * neighbour_count_);
        if (rest_geometry_) {
            prefetch_lines(rest_angles_, 4 * neighbour_count_);
            prefetch_lines(rest_distances_, 4 * neighbour_count_);
        }
        prefetch_lines(&rest_state_, static_cast<int>(sizeof(rest_state_)));
        prefetch_lines(rest_slots_, 4 * p.slot_count);
    }
#endif
#if DEVO_CLASS_MEMO
    if (classes_memoisable_) {
        prefetch_lines(memo_slots_, 4 * p.slot_count);
        for (int m = 0; m < 2; ++m) {
            prefetch_lines(memo_[m], static_cast<int>(sizeof(ClassMemo)) * CoreLimits::neighbours);
            prefetch_lines(memo_records_[m], 8 * memo_words_ * neighbour_count_);
        }
    }
#endif
}

bool Agent::deliver(const Message& message) {
    if (inbox_count_ == CoreLimits::inbox) {
        ++lost_messages_;
        return false;
    }
    inbox_[inbox_count_++] = message;
    return true;
}

void Agent::set_phase(uint8_t phase) {
    if (phase < program_->phase_count && phase != phase_) {
        phase_ = phase;
        entered_ = false;
#if DEVO_STEP_MEMO
        resting_ = false; // a new phase: its `on enter` and its rules have not run
#endif
    }
}

void Agent::step() {
#if DEVO_STEP_MEMO
    if (steps_memoisable_) {
        const InputChange change =
            resting_ && inbox_count_ == 0 ? input_change() : InputChange::Other;
        if (change != InputChange::Other) {
            // The step would repeat the last one, which changed nothing and sent nothing: the
            // same classes, motion and record; only the springs see the geometry move. (When
            // only gradients' values changed, and only their own updates read them: if each
            // keeps its value, or stays defined where only that is read; fields_at_rest.)
            for (int n = 0; n < neighbour_count_; ++n) {
                neighbours_[n].neighbour_class = rest_classes_[n];
            }
            bool changed = false;
            if (change == InputChange::None || fields_at_rest(changed)) {
                if (change == InputChange::FieldsOnly) {
                    remember_records();
                }
                outbox_count_ = 0;
                compute_motion();
                if (changed) {
                    publish();
                }
                ++replayed_steps_;
                return;
            }
        }
        const bool quiet = inbox_count_ == 0;
        save_state();
        run_step();
        resting_ = quiet && outbox_count_ == 0 && same_state();
        if (resting_) {
            remember_inputs();
#ifndef NDEBUG
            // A value-free gradient's new value is its update's fixed point (same_state).
            const uint32_t random_before = random_state_;
            for (int g = 0; g < program_->gradient_count; ++g) {
                const GradientInfo& info = program_->gradients[g];
                if (!info.over_link && next_gradient_value(info) != slots_[info.value_slot]) {
                    __builtin_trap();
                }
            }
            random_state_ = random_before;
#endif
        }
        return;
    }
#endif
    run_step();
}

#if DEVO_STEP_MEMO
void Agent::replay_unchanged() {
#ifndef NDEBUG
    // The caller's word, checked in debug builds.
    if (!steps_memoisable_ || !resting_ || inbox_count_ != 0 || rest_geometry_ || !same_inputs()) {
        __builtin_trap();
    }
    for (int n = 0; n < neighbour_count_; ++n) {
        if (neighbours_[n].neighbour_class != rest_classes_[n]) {
            __builtin_trap();
        }
    }
#endif
    // The table's classes are last step's, which are the step at rest's; a step at rest sent
    // nothing (so the outbox is empty) and changed nothing.
    compute_motion();
    ++replayed_steps_;
}

void Agent::prefetch_replay() const {
    // The members before record_ (the counts, the motion, the memo's flags), and for the springs
    // the table's entries and the springs' constants.
    __builtin_prefetch(this);
    if (motion_ == isa::Motion::Springs) {
        prefetch_lines(neighbours_, static_cast<int>(sizeof(NeighbourEntry)) * neighbour_count_);
        __builtin_prefetch(springs_);
    }
}
#endif

void Agent::run_step() {
    outbox_count_ = 0;
    motion_ = isa::Motion::Springs;
    pull_ = {0, 0};
    sense();
    fields();
    handlers();
    rules();
    links();
    compute_motion();
    publish();
    inbox_count_ = 0;
}

#if DEVO_STEP_MEMO
Agent::StepState Agent::step_state() const {
    StepState state{};
    state.random_state = random_state_;
    state.sender = sender_;
    state.link_count = link_count_;
    state.phase = phase_;
    state.entered = entered_;
    for (int i = 0; i < ProgramLimits::ports; ++i) {
        state.asked[i] = asked_[i];
        state.asked_age[i] = asked_age_[i];
    }
    for (int i = 1; i < ProgramLimits::query_depth; ++i) {
        state.nested[i - 1] = current_[i];
    }
    return state;
}

// Everything of this agent that a step reads and may change, besides its inputs: its slots,
// links, locals, generator, phase, port requests and query cursors. (The record, the published
// copy and the class memo follow from these and the inputs.)
void Agent::save_state() {
    const Program& p = *program_;
    rest_state_ = step_state();
    copy_slots(rest_slots_, slots_, p.slot_count);
    for (int l = 0; l < link_count_; ++l) {
        rest_links_[l] = links_[l];
    }
    for (int i = 0; i < p.locals; ++i) {
        rest_locals_[i] = locals_[i];
    }
}

bool Agent::same_state() const {
    const Program& p = *program_;
    if (step_state() != rest_state_ ||
        (!same_slots(rest_slots_, slots_, p.slot_count) && !same_slots_but_values())) {
        return false;
    }
    for (int l = 0; l < link_count_; ++l) {
        if (rest_links_[l] != links_[l]) {
            return false;
        }
    }
    for (int i = 0; i < p.locals; ++i) {
        if (rest_locals_[i] != locals_[i]) {
            return false;
        }
    }
    return true;
}

// The inputs of a step at rest: the neighbours' ids, classes and records (whole words of the
// broadcast bytes, packed, so that a small record is one word; a record is zero past them),
// and their geometry (compared only if the genome reads it).
void Agent::remember_inputs() {
    rest_count_ = neighbour_count_;
    for (int n = 0; n < neighbour_count_; ++n) {
        rest_ids_[n] = neighbours_[n].id;
        rest_classes_[n] = neighbours_[n].neighbour_class;
    }
    remember_records();
    if (rest_geometry_) { // else nothing reads them (nor asks the cache for them: prefetch_step)
        for (int n = 0; n < neighbour_count_; ++n) {
            rest_angles_[n] = neighbours_[n].angle;
            rest_distances_[n] = neighbours_[n].distance;
        }
    }
}

// The slots as the step began but for value-free gradients' values that stayed defined (or
// undefined). Such a value changed in the fields stage alone, to the best offer, which
// supports it: with the same inputs the next update keeps it, and the rest of the step reads
// only whether it is defined.
bool Agent::same_slots_but_values() const {
    const Program& p = *program_;
    bool same = true;
    for (int s = 0; s < p.slot_count && same; ++s) {
        same = slots_[s] == rest_slots_[s];
        for (int v = 0; v < value_free_count_ && !same; ++v) {
            same = value_free_slots_[v] == s &&
                   (slots_[s] == isa::undefined_value) == (rest_slots_[s] == isa::undefined_value);
        }
    }
    return same;
}

// The neighbours' records (remember_inputs, or alone where only records changed).
void Agent::remember_records() {
    const int words = rest_words_;
    for (int n = 0; n < neighbour_count_; ++n) {
        for (int w = 0; w < words; ++w) {
            rest_records_[n * words + w] =
                detail::load_le64(neighbour_records_ + 8 * (words * n + w));
        }
    }
}

Agent::InputChange Agent::input_change() const {
    if (neighbour_count_ != rest_count_) {
        return InputChange::Other;
    }
    const int words = rest_words_;
    uint64_t other = 0;
    uint64_t fields = 0;
    for (int n = 0; n < neighbour_count_; ++n) {
        other |= static_cast<uint64_t>(neighbours_[n].id ^ rest_ids_[n]);
        for (int w = 0; w < words; ++w) {
            const uint64_t diff = detail::load_le64(neighbour_records_ + 8 * (words * n + w)) ^
                                  rest_records_[n * words + w];
            other |= diff & ~rest_field_mask_[w];
            fields |= diff & rest_field_mask_[w];
        }
    }
    if (rest_geometry_) {
        for (int n = 0; n < neighbour_count_; ++n) {
            other |= static_cast<uint32_t>(neighbours_[n].angle ^ rest_angles_[n]) |
                     static_cast<uint32_t>(neighbours_[n].distance ^ rest_distances_[n]);
        }
    }
    return other != 0    ? InputChange::Other
           : fields != 0 ? InputChange::FieldsOnly
                         : InputChange::None;
}

// With the classes of the step at rest in the table and only the bits of field_gradients_
// changed in the records: whether the step would repeat the one at rest, but for the values of
// those gradients, which it then takes (`changed` says if one did). Their updates are the
// step's, in a state that is the rest's, so the answer is exact. The step repeats if each keeps
// its value, or, for a value-free one, stays defined or undefined: the rest of the step reads
// only that of it. (A `where` that draws a random number changes the state: the step runs.)
bool Agent::fields_at_rest(bool& changed) {
    const uint32_t random_before = random_state_;
    int32_t next[ProgramLimits::gradients];
    bool repeats = true;
    for (int i = 0; i < field_gradient_count_ && repeats; ++i) {
        const FieldGradient& f = field_gradients_[i];
        const int32_t value = slots_[program_->gradients[f.gradient].value_slot];
        next[i] = next_gradient_value(program_->gradients[f.gradient]);
        repeats = next[i] == value || (f.value_free && (next[i] == isa::undefined_value) ==
                                                           (value == isa::undefined_value));
    }
    repeats = repeats && random_state_ == random_before;
    random_state_ = random_before;
    if (!repeats) {
        return false;
    }
    for (int i = 0; i < field_gradient_count_; ++i) {
        int32_t& value = slots_[program_->gradients[field_gradients_[i].gradient].value_slot];
        changed = changed || next[i] != value;
        value = next[i];
    }
#ifndef NDEBUG
    // The values taken are the update's fixed point (a defined value that moved is the best
    // offer, which supports it), so that the next step with the same inputs repeats this one,
    // as World::sense's replay of unchanged agents assumes.
    for (int i = 0; i < field_gradient_count_; ++i) {
        const GradientInfo& g = program_->gradients[field_gradients_[i].gradient];
        if (random_state_ == random_before && next_gradient_value(g) != slots_[g.value_slot]) {
            __builtin_trap();
        }
    }
    random_state_ = random_before;
#endif
    return true;
}
#endif

// ---------------------------------------------------------------- sense

// Each neighbour is placed in the first class whose condition holds for it.
uint8_t Agent::classify(int n) {
    const Program& p = *program_;
    neighbours_[n].neighbour_class = no_class; // a condition's query sees it unclassified
    current_[0] = n;
    for (uint8_t c = 0; c < p.class_count; ++c) {
        if (code_->call(*this, p.classes[c].condition) != 0) {
            return c;
        }
    }
    return no_class;
}

#if DEVO_CLASS_MEMO
// A neighbour keeps last step's class if it has the same id and record and this agent's slots,
// phase and links are as they were: a memoisable condition reads nothing else. Both memo tables
// are sorted by id and end in a no_agent sentinel, so one cursor walks last step's. Records are
// remembered packed and masked to broadcast_bytes, so that a small record is one word.
// Returns how many neighbours are left to classify, listed in `unknown`.
template <int Words>
int Agent::remember_classes(bool self_same, uint8_t* unknown) {
    const ClassMemo* last = memo_[memo_current_ ^ 1];
    ClassMemo* next = memo_[memo_current_];
    const uint64_t* last_records = memo_records_[memo_current_ ^ 1];
    uint64_t* next_records = memo_records_[memo_current_];
    const int words = Words > 0 ? Words : memo_words_;
    const uint64_t* mask = memo_record_mask_;
    const int last_count = memo_count_;
    const int count = neighbour_count_;
    int unknown_count = 0;
    int cursor = 0;
    for (int n = 0; n < count; ++n) {
        NeighbourEntry& neighbour = neighbours_[n];
        const AgentId id = neighbour.id;
        while (last[cursor].id < id) {
            ++cursor;
        }
        uint64_t* record = next_records + n * words;
        for (int w = 0; w < words; ++w) {
            record[w] = detail::load_le64(neighbour_records_ + 8 * (words * n + w)) & mask[w];
        }
        next[n].id = id;
        const int at = cursor;
        const bool found = last[at].id == id && at < last_count;
        cursor += found ? 1 : 0; // the next neighbour's id is larger
        if (self_same && found) {
            const uint64_t* remembered = last_records + at * words;
            uint64_t diff = 0;
            for (int w = 0; w < words; ++w) {
                diff |= record[w] ^ remembered[w];
            }
            if (diff == 0) {
                neighbour.neighbour_class = next[n].neighbour_class = last[at].neighbour_class;
                continue;
            }
        }
        unknown[unknown_count++] = static_cast<uint8_t>(n);
    }
    next[count].id = no_agent;
    return unknown_count;
}

void Agent::sense_memoised() {
    bool self_same = memo_valid_ && phase_ == memo_phase_ && links_version_ == memo_links_version_;
    for (int k = 0; k < memo_own_count_; ++k) { // the slots the conditions read
        const uint16_t slot = memo_own_[k];
        self_same = self_same && memo_slots_[slot] == slots_[slot];
        memo_slots_[slot] = slots_[slot];
    }
    memo_phase_ = phase_;
    memo_links_version_ = links_version_;
    memo_current_ ^= 1; // this step's memo is written over the one before last
    // First the remembered classes, in a loop without calls; then the conditions of the rest
    // (a memoisable condition reads no other neighbour's class, so the order does not matter).
    uint8_t unknown[CoreLimits::neighbours];
    static_assert(ProgramLimits::broadcast_bytes % 8 == 0, "records are whole 8-byte words");
    int unknown_count = 0;
    switch (memo_words_) {
    case 0: // no broadcast: nothing to compare, so a zero word stands for the record
    case 1:
        unknown_count = remember_classes<1>(self_same, unknown);
        break;
    case 2:
        unknown_count = remember_classes<2>(self_same, unknown);
        break;
    default:
        unknown_count = remember_classes<0>(self_same, unknown);
        break;
    }
    for (int u = 0; u < unknown_count; ++u) {
        const int n = unknown[u];
        memo_[memo_current_][n].neighbour_class = neighbours_[n].neighbour_class = classify(n);
    }
    memo_count_ = neighbour_count_;
    memo_valid_ = true;
    if (neighbour_count_ > 0) {
        current_[0] = neighbour_count_ - 1; // as if every condition had run
    }
}
#endif

void Agent::sense() {
    // The query cursor of depth 0 is this step's: the last neighbour classified, or nobody.
    current_[0] = isa::nobody;
#if DEVO_CLASS_MEMO
    if (classes_memoisable_) {
        sense_memoised();
        return;
    }
#endif
    for (int n = 0; n < neighbour_count_; ++n) {
        neighbours_[n].neighbour_class = classify(n);
    }
}

// ---------------------------------------------------------------- fields

int Agent::carried_index(uint8_t port, uint8_t gradient) const {
    int index = 0;
    for (uint8_t g = 0; g < program_->gradient_count; ++g) {
        const GradientInfo& info = program_->gradients[g];
        if (info.over_link && info.port == port) {
            if (g == gradient) {
                return index < CoreLimits::link_gradients ? index : -1;
            }
            ++index;
        }
    }
    return -1;
}

// The value a parent offers over `link`: from its broadcast while in contact, else the last
// one it offered (links persist when agents lose sight of each other).
int32_t Agent::link_offer(Link& link, const GradientInfo& gradient, int carried) {
    int n = find_neighbour(link.peer);
    if (n >= 0 && carried >= 0) {
        link.carried[carried] = read_record(*program_, neighbour_record(n), gradient.value_slot);
    }
    return carried >= 0 ? link.carried[carried] : isa::undefined_value;
}

void Agent::update_gradient(const GradientInfo& g) {
    slots_[g.value_slot] = next_gradient_value(g);
}

// The value of gradient g after this step's update (section 2.4 of docs/language.md).
int32_t Agent::next_gradient_value(const GradientInfo& g) {
    const int32_t value = slots_[g.value_slot];
    if (slots_[g.source_slot] != 0) {
        return 0;
    }
    bool any_offer = false;
    bool supported = false;
    int32_t best = isa::undefined_value;
    auto offer = [&](int32_t neighbour_value) {
        if (neighbour_value == isa::undefined_value || neighbour_value >= g.limit) {
            return;
        }
        int32_t offered = neighbour_value + 1;
        any_offer = true;
        supported = supported || offered == value;
        best = best == isa::undefined_value || offered < best ? offered : best;
    };
    if (g.over_link) {
        int carried = carried_index(g.port, static_cast<uint8_t>(&g - program_->gradients));
        for (int l = 0; l < link_count_; ++l) {
            if (links_[l].port == g.port && links_[l].end == 0) {
                offer(link_offer(links_[l], g, carried));
            }
        }
    } else {
        const FieldReader reader = slot_reader(*program_, g.value_slot);
        const uint32_t classes = g.classes;
        const int count = neighbour_count_;
        const int stride = 8 * program_->broadcast_words(); // of neighbour_records_
        auto in_classes = [&](int n) {
            uint8_t c = neighbours_[n].neighbour_class;
            return c != no_class && (classes >> c & 1u) != 0;
        };
        if (g.filter == isa::no_function) { // the common case: a loop without calls
            for (int n = 0; n < count; ++n) {
                if (in_classes(n)) {
                    offer(reader.read(neighbour_records_ + stride * n));
                }
            }
        } else {
            for (int n = 0; n < count; ++n) {
                if (in_classes(n)) {
                    current_[0] = n;
                    if (code_->call(*this, g.filter) != 0) {
                        offer(reader.read(neighbour_records_ + stride * n));
                    }
                }
            }
        }
    }
    if (!any_offer || (value != isa::undefined_value && !supported)) {
        return isa::undefined_value; // nothing received, or the support was lost
    }
    return value == isa::undefined_value || value > best ? best : value;
}

void Agent::update_relay(const RelayInfo& r) {
    int32_t& value = slots_[r.slot];
    const SlotInfo& s = program_->slots[r.slot];
    const FieldReader reader = slot_reader(*program_, r.slot);
    const int stride = 8 * program_->broadcast_words(); // of neighbour_records_
    for (int n = 0; n < neighbour_count_; ++n) {
        uint8_t c = neighbours_[n].neighbour_class;
        if (c == no_class || !(r.classes >> c & 1u)) {
            continue;
        }
        // Clamped: a record that came over the radio may hold anything its bits can.
        int32_t other =
            semantics::clamp(reader.read(neighbour_records_ + stride * n), s.low, s.high);
        value = r.by_max ? semantics::max(value, other) : semantics::min(value, other);
    }
}

void Agent::fields() {
    for (int g = 0; g < program_->gradient_count; ++g) {
        update_gradient(program_->gradients[g]);
    }
    for (int r = 0; r < program_->relay_count; ++r) {
        update_relay(program_->relays[r]);
    }
}

// ---------------------------------------------------------------- handlers and rules

void Agent::handlers() {
    const Program& p = *program_;
    if (!entered_) {
        entered_ = true;
        if (phase_ < p.phase_count && p.enter_phase[phase_] != isa::no_function) {
            code_->call(*this, p.enter_phase[phase_]);
        }
    }
    for (int i = 0; i < inbox_count_; ++i) {
        const Message& m = inbox_[i];
        if (m.kind == MessageKind::Handover) {
            if (m.code < p.gradient_count) {
                become_source(m.code);
            }
            continue;
        }
        if (m.kind != MessageKind::User) {
            continue; // link messages belong to the links stage
        }
        handled_ = &m;
        sender_ = find_neighbour(m.from);
        for (int h = 0; h < p.handler_count; ++h) {
            if (p.handlers[h].message == m.code && runs_in_phase(p.handlers[h].phase)) {
                code_->call(*this, p.handlers[h].function);
            }
        }
        handled_ = nullptr;
        sender_ = isa::nobody;
    }
}

void Agent::rules() {
    const Program& p = *program_;
    for (int r = 0; r < p.rule_count; ++r) {
        if (runs_in_phase(p.rules[r].phase)) {
            code_->call(*this, p.rules[r].function);
        }
    }
}

// ---------------------------------------------------------------- links

int Agent::links_on(uint8_t end) const {
    int count = 0;
    for (int l = 0; l < link_count_; ++l) {
        count += (links_[l].port * 2 + links_[l].end == end) ? 1 : 0;
    }
    return count;
}

void Agent::refresh_port_state(uint8_t end) {
    const PortInfo& port = program_->ports[end / 2];
    int32_t& state = slots_[end % 2 == 0 ? port.in_slot : port.out_slot];
    if (state == static_cast<int32_t>(PortState::Closed)) {
        return;
    }
    state =
        static_cast<int32_t>(links_on(end) >= port.capacity ? PortState::Busy : PortState::Open);
}

void Agent::add_link(AgentId peer, uint8_t port, uint8_t end, const int32_t* carried) {
    if (link_count_ == CoreLimits::links) {
        return;
    }
    Link& link = links_[link_count_++];
#if DEVO_CLASS_MEMO
    ++links_version_;
#endif
    link.peer = peer;
    link.port = port;
    link.end = end;
    for (int i = 0; i < CoreLimits::link_gradients; ++i) {
        link.carried[i] = carried ? carried[i] : isa::undefined_value;
    }
    refresh_port_state(static_cast<uint8_t>(port * 2 + end));
}

void Agent::remove_link(int index) {
    uint8_t end = static_cast<uint8_t>(links_[index].port * 2 + links_[index].end);
    links_[index] = links_[--link_count_];
#if DEVO_CLASS_MEMO
    ++links_version_;
#endif
    refresh_port_state(end);
}

void Agent::handle_link_message(const Message& m) {
    const Program& p = *program_;
    if (m.code >= p.port_count) {
        return;
    }
    switch (m.kind) {
    case MessageKind::LinkRequest: {
        // Several requests for one port: the inbox is in sender-id order per step, so the
        // first one wins; the others time out and ask elsewhere.
        if (slots_[p.ports[m.code].in_slot] != static_cast<int32_t>(PortState::Open)) {
            return;
        }
        for (int l = 0; l < link_count_; ++l) {
            if (links_[l].peer == m.from) {
                return; // already linked with this agent
            }
        }
        add_link(m.from, m.code, 0, m.fields);
        queue({id_, m.from, MessageKind::LinkAccept, m.code, {}});
        break;
    }
    case MessageKind::LinkAccept:
        if (asked_[m.code] == m.from &&
            slots_[p.ports[m.code].out_slot] == static_cast<int32_t>(PortState::Open)) {
            add_link(m.from, m.code, 1, nullptr);
        } else {
            queue({id_, m.from, MessageKind::LinkBreak, m.code, {}});
        }
        if (asked_[m.code] == m.from) {
            asked_[m.code] = no_agent;
        }
        break;
    case MessageKind::LinkBreak:
        for (int l = link_count_ - 1; l >= 0; --l) {
            if (links_[l].peer == m.from && links_[l].port == m.code) {
                remove_link(l);
            }
        }
        break;
    default:
        break;
    }
}

// An open P.out asks one neighbour at a time: the next one by id after the last one asked,
// among those showing an open P.in, in a class with messages, and not already linked to it.
void Agent::request_links(uint8_t port) {
    const Program& p = *program_;
    const PortInfo& info = p.ports[port];
    if (slots_[info.out_slot] != static_cast<int32_t>(PortState::Open)) {
        asked_[port] = no_agent;
        return;
    }
    if (asked_[port] != no_agent && ++asked_age_[port] < CoreLimits::request_timeout) {
        return; // still waiting for the answer
    }
    AgentId last = asked_[port];
    int chosen = -1;
    int first = -1;
    for (int n = 0; n < neighbour_count_; ++n) {
        const NeighbourEntry& nb = neighbours_[n];
        bool eligible = nb.neighbour_class != no_class && p.classes[nb.neighbour_class].messages &&
                        read_record(p, neighbour_record(n), info.in_slot) ==
                            static_cast<int32_t>(PortState::Open) &&
                        !linked_with(n, isa::any_port);
        if (!eligible) {
            continue;
        }
        if (first < 0) {
            first = n;
        }
        if (last == no_agent || nb.id > last) {
            chosen = n;
            break;
        }
    }
    if (chosen < 0) {
        chosen = first;
    }
    asked_[port] = no_agent;
    asked_age_[port] = 0;
    if (chosen < 0) {
        return;
    }
    Message request{id_, neighbours_[chosen].id, MessageKind::LinkRequest, port, {}};
    for (int i = 0; i < ProgramLimits::fields; ++i) {
        request.fields[i] = isa::undefined_value;
    }
    for (uint8_t g = 0; g < p.gradient_count; ++g) {
        int carried = carried_index(port, g);
        if (p.gradients[g].over_link && p.gradients[g].port == port && carried >= 0) {
            request.fields[carried] = slots_[p.gradients[g].value_slot];
        }
    }
    asked_[port] = neighbours_[chosen].id;
    queue(request);
}

void Agent::links() {
    for (int i = 0; i < inbox_count_; ++i) {
        const Message& m = inbox_[i];
        if (m.kind == MessageKind::LinkRequest || m.kind == MessageKind::LinkAccept ||
            m.kind == MessageKind::LinkBreak) {
            handle_link_message(m);
        }
    }
    for (uint8_t port = 0; port < program_->port_count; ++port) {
        request_links(port);
    }
}

// ---------------------------------------------------------------- motion and broadcast

// Springs: each neighbour in a class with a spring pulls (d > L) or pushes (d < L) with
// magnitude k * |d - L|; the agent averages them, turns to the result and drives its length.
void Agent::compute_motion() {
    if (motion_ != isa::Motion::Springs) {
        return;
    }
#if DEVO_SPRING_LANES
    const SpringSum sum =
        spring_sum_lanes(neighbours_, neighbour_count_, springs_, spring_classes_);
#else
    const SpringSum sum = spring_sum(neighbours_, neighbour_count_, springs_, spring_classes_);
#endif
    pull_ = sum.count == 0 ? fixed::Vector{0, 0}
                           : fixed::Vector{fixed::divide_small(sum.x, sum.count),
                                           fixed::divide_small(sum.y, sum.count)};
}

// 32-bit sums: a force is clamped to +-2^23 thousandths, and up to 255 of them fit in int32 (and
// in divide_small's |n| < 2^31). 64-bit division would be a library routine on the robot.
static_assert(CoreLimits::neighbours < 256 && CoreLimits::neighbours <= fixed::small_divisors,
              "spring sums fit in int32 and divide by their count");
constexpr int32_t largest_force = 1 << 23;

SpringSum spring_sum(const NeighbourEntry* table, int count, const SpringConstants* springs,
                     uint32_t classes) {
    // The neighbours with a spring first, listed without a branch (which class each neighbour
    // is in is data, and a mispredicted branch per neighbour costs more than the listing).
    uint8_t with_spring[CoreLimits::neighbours];
    int listed = 0;
    for (int n = 0; n < count; ++n) {
        const uint8_t c = table[n].neighbour_class;
        with_spring[listed] = static_cast<uint8_t>(n);
        listed += c < ProgramLimits::classes && (classes >> (c & 31) & 1) != 0;
    }
    SpringSum sum{0, 0, listed};
    for (int l = 0; l < listed; ++l) {
        const NeighbourEntry& entry = table[with_spring[l]];
        const SpringConstants& spring = springs[entry.neighbour_class];
        // In 64 bits: a verified image may still carry any 32-bit free length.
        int64_t raw_stretch = static_cast<int64_t>(entry.distance) - spring.length;
        int32_t stretch = static_cast<int32_t>(raw_stretch < -largest_force  ? -largest_force
                                               : raw_stretch > largest_force ? largest_force
                                                                             : raw_stretch);
        int32_t force = semantics::clamp(spring_force(stretch, spring.stiffness), -largest_force,
                                         largest_force);
        fixed::Vector v = fixed::polar_fast(entry.angle, force);
        sum.x += v.x;
        sum.y += v.y;
    }
    return sum;
}

#if DEVO_SPRING_LANES
namespace {
// Word i of the sine table in each 16-bit lane of `index` (0..257), from registers: four
// two-register permutations cover entries 0..255, and 256 and 257 are the same value.
struct SineRegisters {
    __m512i words[8]; // entries 32 r .. 32 r + 31 in words[r]
    __m512i last;     // entry 256 in every lane
};
SineRegisters sine_registers(int offset) {
    SineRegisters r;
    const int16_t* table = fixed::detail::sine_table.q15 + offset;
    for (int k = 0; k < 8; ++k) {
        r.words[k] = _mm512_loadu_si512(table + 32 * k);
    }
    r.last = _mm512_set1_epi16(fixed::detail::sine_table.q15[256]);
    return r;
}
__m512i sine_words(const SineRegisters& r, __m512i index) {
    const __m512i from0 = _mm512_permutex2var_epi16(r.words[0], index, r.words[1]);
    const __m512i from1 = _mm512_permutex2var_epi16(r.words[2], index, r.words[3]);
    const __m512i from2 = _mm512_permutex2var_epi16(r.words[4], index, r.words[5]);
    const __m512i from3 = _mm512_permutex2var_epi16(r.words[6], index, r.words[7]);
    const __mmask32 odd_block = _mm512_test_epi16_mask(index, _mm512_set1_epi16(64));
    const __mmask32 high_half = _mm512_test_epi16_mask(index, _mm512_set1_epi16(128));
    const __mmask32 past = _mm512_cmpge_epu16_mask(index, _mm512_set1_epi16(256));
    const __m512i low = _mm512_mask_blend_epi16(odd_block, from0, from1);
    const __m512i high = _mm512_mask_blend_epi16(odd_block, from2, from3);
    return _mm512_mask_blend_epi16(past, _mm512_mask_blend_epi16(high_half, low, high), r.last);
}
} // namespace

// Per lane the operations of spring_sum and polar_fast, a mask for each branch. The table's
// entries come from three registers by permutations, the classes' springs from two, and the
// sine table's (and the next entry's, for the interpolation) from eight each (sine_words).
// k * stretch / 1000 is taken in doubles: |k * stretch| < 2^40 is exact in one, and the
// quotient, below 2^30, rounds to within 2^-23 of itself, while a quotient that is not a whole
// number lies at least 1/1000 from one: truncating the double truncates the quotient.
// (GCC 12's intrinsics leave the unused merge operand of their masked forms undefined, and
// warn that it is: GCC bug 105593.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
SpringSum spring_sum_lanes(const NeighbourEntry* table, int count, const SpringConstants* springs,
                           uint32_t classes) {
    static_assert(sizeof(NeighbourEntry) == 12 && offsetof(NeighbourEntry, neighbour_class) == 2 &&
                      offsetof(NeighbourEntry, angle) == 4 &&
                      offsetof(NeighbourEntry, distance) == 8,
                  "an entry is three 32-bit words: id and class, bearing, distance");
    static_assert(CoreLimits::neighbours <= 16 && ProgramLimits::classes == 16 &&
                      sizeof(SpringConstants) == 8,
                  "one register of 32-bit lanes holds a table's field, two the springs");
    const __m512i zero = _mm512_setzero_si512();
    // The table's words 0..47, as far as it goes.
    const int words = 3 * count;
    const auto* base = reinterpret_cast<const int32_t*>(table);
    auto first = [](int n) {
        return static_cast<__mmask16>(n <= 0 ? 0 : n >= 16 ? 0xFFFF : (1u << n) - 1);
    };
    const __m512i w0 = _mm512_maskz_loadu_epi32(first(words), base);
    const __m512i w1 = _mm512_maskz_loadu_epi32(first(words - 16), base + 16);
    const __m512i w2 = _mm512_maskz_loadu_epi32(first(words - 32), base + 32);
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i third = _mm512_mullo_epi32(lane, _mm512_set1_epi32(3));
    // Word 3 n + k of the table in lane n (the words past 31 from the third register).
    auto field = [&](int k) {
        const __m512i at = _mm512_add_epi32(third, _mm512_set1_epi32(k));
        const __m512i low = _mm512_permutex2var_epi32(w0, at, w1);
        const __m512i high = _mm512_permutexvar_epi32(at, w2); // at - 32, modulo 16
        return _mm512_mask_blend_epi32(_mm512_cmpge_epi32_mask(at, _mm512_set1_epi32(32)), low,
                                       high);
    };
    const __mmask16 present = first(count);
    const __m512i head = field(0);
    const __m512i angle = field(1);
    const __m512i distance = field(2);
    const __m512i cls = _mm512_and_si512(_mm512_srli_epi32(head, 16), _mm512_set1_epi32(0xFF));
    const __mmask16 spring =
        present & _mm512_cmplt_epu32_mask(cls, _mm512_set1_epi32(ProgramLimits::classes)) &
        _mm512_test_epi32_mask(_mm512_srlv_epi32(_mm512_set1_epi32(static_cast<int>(classes)), cls),
                               _mm512_set1_epi32(1));
    const __m512i low_springs = _mm512_loadu_si512(springs);
    const __m512i high_springs = _mm512_loadu_si512(springs + 8);
    const __m512i constant = _mm512_slli_epi32(cls, 1); // class c's stiffness at word 2c
    const __m512i k = _mm512_permutex2var_epi32(low_springs, constant, high_springs);
    const __m512i length = _mm512_permutex2var_epi32(
        low_springs, _mm512_add_epi32(constant, _mm512_set1_epi32(1)), high_springs);
    // The force, in two halves of 64-bit lanes.
    const __m512i limit = _mm512_set1_epi64(largest_force);
    const __m512i minus_limit = _mm512_set1_epi64(-largest_force);
    auto force_of = [&](__m256i k32, __m256i length32, __m256i distance32) {
        const __m512i raw =
            _mm512_sub_epi64(_mm512_cvtepi32_epi64(distance32), _mm512_cvtepi32_epi64(length32));
        const __m512i stretch = _mm512_max_epi64(_mm512_min_epi64(raw, limit), minus_limit);
        const __m512i product = _mm512_mullo_epi64(stretch, _mm512_cvtepi32_epi64(k32));
        const __m512i quotient =
            _mm512_cvttpd_epi64(_mm512_div_pd(_mm512_cvtepi64_pd(product), _mm512_set1_pd(1000.0)));
        return _mm512_max_epi64(_mm512_min_epi64(quotient, limit), minus_limit);
    };
    const __m512i force_low = force_of(_mm512_castsi512_si256(k), _mm512_castsi512_si256(length),
                                       _mm512_castsi512_si256(distance));
    const __m512i force_high =
        force_of(_mm512_extracti64x4_epi64(k, 1), _mm512_extracti64x4_epi64(length, 1),
                 _mm512_extracti64x4_epi64(distance, 1));
    // fixed::detail::sine_cosine_q15: the entries at `within` (up) and at its complement
    // (down), and the next ones, in the 16-bit lanes of one register each (up in the low half).
    const __m512i a = _mm512_and_si512(angle, _mm512_set1_epi32(fixed::full_turn - 1));
    const __m512i quadrant = _mm512_srli_epi32(a, 14);
    const __m512i within = _mm512_and_si512(a, _mm512_set1_epi32(0x3FFF));
    const __m512i complement = _mm512_sub_epi32(_mm512_set1_epi32(0x4000), within);
    const __m512i index = _mm512_inserti64x4(
        _mm512_castsi256_si512(_mm512_cvtepi32_epi16(_mm512_srli_epi32(within, 6))),
        _mm512_cvtepi32_epi16(_mm512_srli_epi32(complement, 6)), 1);
    static const SineRegisters entries = sine_registers(0);
    static const SineRegisters next = sine_registers(1);
    const __m512i lows = sine_words(entries, index);
    const __m512i highs = sine_words(next, index);
    // An entry and the next (one half of `lows` and `highs`), interpolated at `at`.
    auto interpolate = [&](__m256i low16, __m256i high16, __m512i at) {
        const __m512i low = _mm512_cvtepi16_epi32(low16);
        const __m512i high = _mm512_cvtepi16_epi32(high16);
        const __m512i step = _mm512_mullo_epi32(_mm512_sub_epi32(high, low),
                                                _mm512_and_si512(at, _mm512_set1_epi32(63)));
        return _mm512_add_epi32(
            low, _mm512_srai_epi32(_mm512_add_epi32(step, _mm512_set1_epi32(32)), 6));
    };
    const __m512i up =
        interpolate(_mm512_castsi512_si256(lows), _mm512_castsi512_si256(highs), within);
    const __m512i down = interpolate(_mm512_extracti64x4_epi64(lows, 1),
                                     _mm512_extracti64x4_epi64(highs, 1), complement);
    const __mmask16 odd = _mm512_test_epi32_mask(quadrant, _mm512_set1_epi32(1));
    __m512i sine = _mm512_mask_blend_epi32(odd, up, down);
    __m512i cosine = _mm512_mask_blend_epi32(odd, down, up);
    const __mmask16 sine_negative = _mm512_cmpge_epu32_mask(quadrant, _mm512_set1_epi32(2));
    const __mmask16 cosine_negative = _mm512_cmpeq_epi32_mask(quadrant, _mm512_set1_epi32(1)) |
                                      _mm512_cmpeq_epi32_mask(quadrant, _mm512_set1_epi32(2));
    sine = _mm512_mask_sub_epi32(sine, sine_negative, zero, sine);
    cosine = _mm512_mask_sub_epi32(cosine, cosine_negative, zero, cosine);
    // fixed::polar_fast, summed over the lanes with a spring.
    const __m512i half = _mm512_set1_epi64(1 << 14);
    auto component = [&](__m512i force, __m256i unit, __mmask8 with_spring) {
        const __m512i product = _mm512_mul_epi32(force, _mm512_cvtepi32_epi64(unit));
        return _mm512_maskz_srai_epi64(with_spring, _mm512_add_epi64(product, half), 15);
    };
    const auto spring_low = static_cast<__mmask8>(spring);
    const auto spring_high = static_cast<__mmask8>(spring >> 8);
    const __m512i x =
        _mm512_add_epi64(component(force_low, _mm512_castsi512_si256(cosine), spring_low),
                         component(force_high, _mm512_extracti64x4_epi64(cosine, 1), spring_high));
    const __m512i y =
        _mm512_add_epi64(component(force_low, _mm512_castsi512_si256(sine), spring_low),
                         component(force_high, _mm512_extracti64x4_epi64(sine, 1), spring_high));
    return {static_cast<int32_t>(_mm512_reduce_add_epi64(x)),
            static_cast<int32_t>(_mm512_reduce_add_epi64(y)), __builtin_popcount(spring)};
}
#pragma GCC diagnostic pop
#endif

void Agent::publish() {
    const Program& p = *program_;
#if DEVO_PUBLISH_CACHE
    // The record is a function of the broadcast slots alone: unchanged slots, unchanged record.
    if (published_valid_ && same_slots(published_, slots_, p.slot_count)) {
        return;
    }
    copy_slots(published_, slots_, p.slot_count);
    published_valid_ = true;
#endif
    for (int i = 0; i < p.broadcast_bytes(); ++i) {
        record_[i] = 0;
    }
    for (uint16_t s = 0; s < p.slot_count; ++s) {
        if (p.slots[s].broadcast) {
            write_record(p, record_, s, slots_[s]);
        }
    }
}

// ---------------------------------------------------------------- genome actions

int Agent::find_neighbour(AgentId id) const {
    int low = 0;
    int high = neighbour_count_ - 1;
    while (low <= high) { // the table is sorted by id
        int mid = (low + high) / 2;
        if (neighbours_[mid].id == id) {
            return mid;
        }
        if (neighbours_[mid].id < id) {
            low = mid + 1;
        } else {
            high = mid - 1;
        }
    }
    return -1;
}

int32_t Agent::neighbour_distance(int32_t neighbour) const {
    return neighbour >= 0 && neighbour < neighbour_count_ ? neighbours_[neighbour].distance : 0;
}

int32_t Agent::neighbour_angle(int32_t neighbour) const {
    return neighbour >= 0 && neighbour < neighbour_count_
               ? fixed::bau_to_degrees(neighbours_[neighbour].angle)
               : 0;
}

bool Agent::linked_with(int32_t neighbour, uint8_t selector) const {
    if (neighbour < 0 || neighbour >= neighbour_count_) {
        return false;
    }
    AgentId peer = neighbours_[neighbour].id;
    for (int l = 0; l < link_count_; ++l) {
        const Link& link = links_[l];
        if (link.peer != peer) {
            continue;
        }
        if (selector == isa::any_port ||
            ((selector & isa::link_any_end_of) ? (selector & 0x7F) == link.port
                                               : selector == link.port * 2 + link.end)) {
            return true;
        }
    }
    return false;
}

// xorshift32: the only randomness of a genome, seeded per agent.
int32_t Agent::random(int32_t low, int32_t high) {
    if (high < low) {
        return low;
    }
    random_state_ ^= random_state_ << 13;
    random_state_ ^= random_state_ >> 17;
    random_state_ ^= random_state_ << 5;
    uint32_t span = static_cast<uint32_t>(high) - static_cast<uint32_t>(low) + 1u;
    return span == 0 ? static_cast<int32_t>(random_state_)
                     : static_cast<int32_t>(static_cast<uint32_t>(low) + random_state_ % span);
}

void Agent::open_port(uint8_t end) {
    const PortInfo& port = program_->ports[end / 2];
    int32_t& state = slots_[end % 2 == 0 ? port.in_slot : port.out_slot];
    if (state == static_cast<int32_t>(PortState::Closed)) {
        state = static_cast<int32_t>(PortState::Open);
        refresh_port_state(end);
    }
}

void Agent::close_port(uint8_t end) {
    const PortInfo& port = program_->ports[end / 2];
    slots_[end % 2 == 0 ? port.in_slot : port.out_slot] = static_cast<int32_t>(PortState::Closed);
    for (int l = link_count_ - 1; l >= 0; --l) {
        if (links_[l].port * 2 + links_[l].end == end) {
            queue({id_, links_[l].peer, MessageKind::LinkBreak, links_[l].port, {}});
            remove_link(l);
        }
    }
    if (end % 2 == 1) {
        asked_[end / 2] = no_agent;
    }
}

void Agent::become_source(uint8_t gradient) {
    const GradientInfo& g = program_->gradients[gradient];
    slots_[g.source_slot] = 1;
    slots_[g.value_slot] = 0;
}

void Agent::stop_source(uint8_t gradient) {
    slots_[program_->gradients[gradient].source_slot] = 0;
}

void Agent::handover(uint8_t gradient, int32_t neighbour) {
    if (neighbour < 0 || neighbour >= neighbour_count_) {
        return;
    }
    stop_source(gradient);
    queue({id_, neighbours_[neighbour].id, MessageKind::Handover, gradient, {}});
}

void Agent::queue(const Message& m) {
    if (outbox_count_ == CoreLimits::outbox) {
        ++lost_messages_;
        return;
    }
    outbox_[outbox_count_++] = m;
}

void Agent::send(uint8_t message, int32_t neighbour, const int32_t* values) {
    if (neighbour < 0 || neighbour >= neighbour_count_) {
        return;
    }
    uint8_t c = neighbours_[neighbour].neighbour_class;
    if (c == no_class || !program_->classes[c].messages) {
        return; // messages do not flow to this neighbour
    }
    const MessageInfo& info = program_->messages[message];
    Message m{id_, neighbours_[neighbour].id, MessageKind::User, message, {}};
    for (int f = 0; f < info.field_count; ++f) {
        m.fields[f] = semantics::clamp(values[f], info.low[f], info.high[f]);
    }
    queue(m);
}

void Agent::broadcast(uint8_t message, uint32_t classes, const int32_t* values) {
    for (int n = 0; n < neighbour_count_; ++n) {
        uint8_t c = neighbours_[n].neighbour_class;
        if (c != no_class && (classes >> c & 1u)) {
            send(message, n, values);
        }
    }
}

} // namespace devo::core
