// The host's memos of the agent core's step (the robot has no RAM for them; agent.h):
// neighbours' classes remembered while nothing a class condition reads has changed
// (DEVO_CLASS_MEMO), and steps at rest replayed (DEVO_STEP_MEMO). The run is the same with or
// without them; agent.cpp is the step itself.
#include "runtime/core/agent.h"
#include "runtime/core/agent_detail.h"

namespace devo::core {

using detail::copy_slots;
using detail::for_each_instruction;
using detail::no_class;
using detail::prefetch_lines;
using detail::same_slots;

#if DEVO_CLASS_MEMO
namespace {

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

} // namespace

// Whether the classes can be remembered, and what the memo compares (agent.h).
void Agent::start_class_memo(const Program& program, const GenomeCode& code) {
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
}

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

// Whether steps at rest can be replayed, and which gradients' values alone may change at rest.
void Agent::start_step_memo(const Program& program, const GenomeCode& code) {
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
}

// A step that replays the one at rest if its inputs are the same, and otherwise runs and
// remembers whether it was at rest.
void Agent::step_memoised() {
    const InputChange change = resting_ && inbox_count_ == 0 ? input_change() : InputChange::Other;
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
}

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

#if DEVO_STEP_MEMO || DEVO_CLASS_MEMO
// What the memos read of a step, asked for ahead of it (Agent::prefetch_step).
void Agent::prefetch_memos() const {
    [[maybe_unused]] const Program& p = *program_;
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
#endif

} // namespace devo::core
