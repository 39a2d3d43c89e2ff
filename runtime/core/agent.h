// The agent core: one robot's genome execution, identical in the simulator and the firmware.
// It keeps the neighbour table, inbox and outbox, ports and links (with the handshake),
// propagates gradients and relays, classifies neighbours, and turns springs into one motion
// command. Freestanding: fixed capacities, no heap, no exceptions, no RTTI.
#pragma once

#include "runtime/core/fixed.h"
#include "runtime/core/program.h"
#include "runtime/core/record.h"
#include "runtime/core/semantics.h"

#include <stdint.h>

#ifndef DEVO_MAX_NEIGHBOURS
#define DEVO_MAX_NEIGHBOURS 16
#endif
#ifndef DEVO_MAX_MESSAGES
#define DEVO_MAX_MESSAGES 32
#endif
#ifndef DEVO_MAX_LINKS
#define DEVO_MAX_LINKS 8
#endif

// The host keeps the slot values of the last broadcast and skips rebuilding an unchanged
// record (most agents of a grown structure change nothing from step to step). The robot has
// no RAM for the copy; the record is the same either way.
#ifndef DEVO_PUBLISH_CACHE
#ifdef DEVO_TARGET_PSISWARM
#define DEVO_PUBLISH_CACHE 0
#else
#define DEVO_PUBLISH_CACHE 1
#endif
#endif

// The host also remembers each neighbour's class while nothing a class condition may read has
// changed: the neighbour's record, this agent's slots, phase and links. Only for genomes whose
// class conditions read nothing else (no distance, bearing, randomness or query; checked at
// start). The classes are the same either way; the robot has no RAM for the memo.
#ifndef DEVO_CLASS_MEMO
#ifdef DEVO_TARGET_PSISWARM
#define DEVO_CLASS_MEMO 0
#else
#define DEVO_CLASS_MEMO 1
#endif
#endif

// And the host skips a step that would repeat the last one: when the agent's last step changed
// none of its state and sent nothing, and its inputs are as they were then (the same neighbours
// with the same records, and no mail), the step is replayed instead of run: the same classes,
// the same motion, the same record, and the springs recomputed from this step's geometry. For a
// genome that reads distances or bearings outside the springs (checked at start), they are
// inputs too. A grown structure and the free agents around it between neighbourhood refreshes
// are mostly at rest. The run is the same either way; the robot has no RAM for the copies.
#ifndef DEVO_STEP_MEMO
#ifdef DEVO_TARGET_PSISWARM
#define DEVO_STEP_MEMO 0
#else
#define DEVO_STEP_MEMO 1
#endif
#endif

namespace devo::core {

struct CoreLimits {
    static constexpr int neighbours = DEVO_MAX_NEIGHBOURS;
    static constexpr int inbox = DEVO_MAX_MESSAGES;
    static constexpr int outbox = DEVO_MAX_MESSAGES;
    static constexpr int links = DEVO_MAX_LINKS;
    static constexpr int link_gradients = 4;  // gradients carried over one port
    static constexpr int request_timeout = 3; // steps a link request waits for its answer
};
static_assert(CoreLimits::link_gradients <= ProgramLimits::fields,
              "a link request carries the link gradients in its fields");

using AgentId = uint16_t;
inline constexpr AgentId no_agent = 0xFFFF;

// What a neighbour looks like to this agent: given by the world each step.
struct Neighbour {
    AgentId id;
    uint8_t neighbour_class; // set in the sense stage; 0xFF none
    int32_t angle;           // bearing in bau (1/65536 turn), relative to this agent's heading
    int32_t distance;        // thousandths of a world unit
    uint8_t record[ProgramLimits::broadcast_bytes]; // its last broadcast
};

// A neighbour as the agent keeps it in its table: the record apart, in an array of its own
// where each takes only the program's broadcast bytes (a whole ProgramLimits::broadcast_bytes
// per entry would spread a table of small records over many cache lines).
struct NeighbourEntry {
    AgentId id;
    uint8_t neighbour_class;
    int32_t angle;
    int32_t distance;
};

// A neighbour class's spring with its operands read (parameters are fixed from the start).
struct SpringConstants {
    int32_t stiffness; // clamped to 0..100000
    int32_t length;
};

// The sum of the springs' forces on an agent (thousandths, in its frame) from the neighbours
// of its table in a class with a spring (bit c of `classes` set for class c), and their count:
// each pulls (d > L) or pushes (d < L) with magnitude k * |d - L| / 1000, clamped to 2^23, along
// its bearing (fixed::polar_fast).
struct SpringSum {
    int32_t x;
    int32_t y;
    int count;
};
SpringSum spring_sum(const NeighbourEntry* table, int count, const SpringConstants* springs,
                     uint32_t classes);
// The clamp of a spring's force (thousandths): up to 255 of them sum in int32 (and in
// divide_small's |n| < 2^31). 64-bit division would be a library routine on the robot.
constexpr int32_t largest_spring_force = 1 << 23;
// (On a host with AVX-512, spring_sum_lanes gives the same numbers: spring_lanes.h.)

enum class MessageKind : uint8_t {
    User,        // a genome message; `code` is its index
    LinkRequest, // `code` is the port; fields[0..] are the requester's link gradients
    LinkAccept,  // `code` is the port
    LinkBreak,   // `code` is the port
    Handover,    // `code` is the gradient
};

// Accepts and breaks concern a link, and links outlive contact; a handover has already stopped
// its sender being a source. A world delivers them to their addressee wherever it is (the
// lab's station relays them): a lost one would leave a half-made link, or a gradient with no
// source at all. Other messages need contact.
constexpr bool delivered_out_of_contact(MessageKind kind) {
    return kind == MessageKind::LinkAccept || kind == MessageKind::LinkBreak ||
           kind == MessageKind::Handover;
}

struct Message {
    AgentId from;
    AgentId to;
    MessageKind kind;
    uint8_t code;
    int32_t fields[ProgramLimits::fields];
};

struct Link {
    AgentId peer;
    uint8_t port;
    uint8_t end; // 0: on my P.in (the peer is my parent), 1: on my P.out
    int32_t carried[CoreLimits::link_gradients]; // last values received over it (parent side)
    bool operator==(const Link&) const = default;
};

// One step's motion: what the robot is asked to do.
struct MotionCommand {
    isa::Motion motion;
    int32_t turn;     // bau, relative to the current heading (springs)
    int32_t distance; // thousandths (springs)
};

enum class PortState : int32_t { Closed = 0, Open = 1, Busy = 2 };

class Agent;

// Whether any function of the program reads a neighbour's distance or bearing (`n.dist`,
// `n.angle`).
bool reads_neighbour_geometry(const Program& program);
// Whether a step may read a neighbour's distance or bearing at all: the genome reads them, or a
// neighbour class has a spring. A world may leave both zero in the tables of a program that
// does not (computing them is much of a simulator's sense stage).
bool needs_neighbour_geometry(const Program& program);

// The one narrow interface through which genome code runs: the VM, the generated C++ and
// the JIT each implement it. `call` runs function `function` of the program for `agent`
// and returns its value (0 for body functions).
class GenomeCode {
  public:
    virtual int32_t call(Agent& agent, uint16_t function) const = 0;
    // Whether this engine wants neighbours' classes remembered (DEVO_CLASS_MEMO): both the VM
    // and the generated C++ do, since a remembered class costs a compare of the record's
    // words, less than any condition's call. The classes are the same either way; an engine
    // (or a test) may opt out.
    virtual bool memoise_classes() const { return true; }
    // Whether this engine wants steps at rest replayed (DEVO_STEP_MEMO). The run is the same
    // either way; an engine (or a test) may opt out.
    virtual bool memoise_steps() const { return true; }

  protected:
    ~GenomeCode() = default;
};

class Agent {
  public:
    // Set-up: initial values, then `init` and `init ROLE`. `params` may be null (defaults).
    void start(const Program& program, const GenomeCode& code, AgentId id, uint8_t role,
               uint32_t seed, const int32_t* params);

    // ---- what the world does around a step
    // Replaces the neighbour table (sorted by id; at most CoreLimits::neighbours entries).
    void set_neighbours(const Neighbour* neighbours, int count);
    // The same, written in place: the caller fills the `count` entries returned (sorted by id;
    // `count` at most CoreLimits::neighbours) and each entry's record, replace_record(n).
    NeighbourEntry* replace_neighbours(int count) {
        neighbour_count_ = count < CoreLimits::neighbours ? count : CoreLimits::neighbours;
        return neighbours_;
    }
    // Where entry n's record goes: the program's broadcast bytes, rounded up to 8-byte words
    // (copy_record with program().broadcast_bytes() writes exactly those).
    uint8_t* replace_record(int n) {
        return neighbour_records_ + 8 * program_->broadcast_words() * n;
    }
    bool deliver(const Message& message); // false: the inbox is full and the message is lost
    void set_phase(uint8_t phase);
    void step();
    // The broadcast record published at the end of the step.
    const uint8_t* record() const { return record_; }
    int outbox_size() const { return outbox_count_; }
    const Message& outbox(int i) const { return outbox_[i]; }
    // This step's motion: its primitive, and for the springs the turn and distance toward their
    // pull (spring_pull(), by fixed::to_polar).
    MotionCommand motion() const {
        const fixed::Polar toward = fixed::to_polar(pull_.x, pull_.y);
        return {motion_, toward.angle, toward.length};
    }
    isa::Motion motion_kind() const { return motion_; }
    // The springs' mean force on this agent (thousandths, in its frame; zero but for the springs
    // primitive with a spring). A world of thousands turns these into turns and distances many
    // at once (fixed::to_polar_each), since the rounds of one conversion wait on each other.
    fixed::Vector spring_pull() const { return pull_; }

    // Asks the cache for what the next step will touch, for a world that steps thousands of
    // agents one after another (a hint only: it changes nothing).
    void prefetch_step() const;

    // ---- observation (simulator, tests, traces)
    AgentId id() const { return id_; }
    int32_t slot(int index) const { return slots_[index]; }
    uint8_t phase() const { return phase_; }
    int neighbour_count() const { return neighbour_count_; }
    const NeighbourEntry& neighbour(int i) const { return neighbours_[i]; }
    // Neighbour i's last broadcast (read_record reads its slots).
    const uint8_t* neighbour_record(int i) const {
        return neighbour_records_ + 8 * program_->broadcast_words() * i;
    }
    int link_count() const { return link_count_; }
#if DEVO_CLASS_MEMO
    // Whether this agent remembers neighbours' classes (its engine wants it, and every class
    // condition reads only what the memo is keyed by).
    bool memoises_classes() const {
        return classes_memoisable_;
    }
#endif
#if DEVO_STEP_MEMO
    // Whether this agent replays steps at rest (its engine wants it), and how many it has
    // replayed.
    bool memoises_steps() const {
        return steps_memoisable_;
    }
    uint64_t replayed_steps() const {
        return replayed_steps_;
    }
    // Whether the agent's last step was at rest: the next one is replayed if its inputs are
    // those of the last step.
    bool resting() const {
        return resting_;
    }
    // The step of an agent at rest whose inputs the caller knows to be those of its last step,
    // for a genome that reads no distance or bearing: the same neighbours with the same records
    // (the table left as it was, but for distances and bearings), and no mail. It is replayed
    // without comparing them: the springs are recomputed from the table's geometry.
    void replay_unchanged();
    // What replay_unchanged touches, asked of the cache as prefetch_step does.
    void prefetch_replay() const;
#endif
    int inbox_size() const {
        return inbox_count_;
    }
    const Link& link(int i) const {
        return links_[i];
    }
    const Program& program() const {
        return *program_;
    }
    uint32_t lost_messages() const {
        return lost_messages_;
    }

    // ---- what genome code reaches (the GenomeCode implementations call these)
    int32_t load(uint16_t slot) const {
        return slots_[slot];
    }
    void store(uint16_t slot, int32_t value) {
        const SlotInfo& s = program_->slots[slot];
        slots_[slot] = semantics::clamp(value, s.low, s.high);
    }
    // Stores a value the caller has already clamped to the slot's range.
    void store_in_range(uint16_t slot, int32_t value) {
        slots_[slot] = value;
    }
    int32_t param(uint16_t index) const {
        return params_[index];
    }
    int32_t& local(uint8_t index) {
        return locals_[index];
    }
    int32_t neighbour_field(int32_t neighbour, uint16_t slot) const;
    bool is_neighbour(int32_t neighbour) const {
        return neighbour >= 0 && neighbour < neighbour_count_;
    }
    int32_t neighbour_distance(int32_t neighbour) const;
    int32_t neighbour_angle(int32_t neighbour) const;
    bool neighbour_in_class(int32_t neighbour, uint8_t cls) const {
        return is_neighbour(neighbour) && neighbours_[neighbour].neighbour_class == cls;
    }
    bool linked_with(int32_t neighbour, uint8_t selector) const;
    int32_t current(uint8_t depth) const {
        return current_[depth];
    }
    void set_current(uint8_t depth, int32_t neighbour) {
        current_[depth] = neighbour;
    }
    int32_t sender() const {
        return sender_;
    }
    int32_t field(uint8_t index) const {
        return handled_ ? handled_->fields[index] : 0;
    }
    int32_t random(int32_t low, int32_t high);
    void open_port(uint8_t end);
    void close_port(uint8_t end);
    void become_source(uint8_t gradient);
    void stop_source(uint8_t gradient);
    void handover(uint8_t gradient, int32_t neighbour);
    void send(uint8_t message, int32_t neighbour, const int32_t* fields);
    void broadcast(uint8_t message, uint32_t classes, const int32_t* fields);
    void move(uint8_t motion) {
        motion_ = static_cast<isa::Motion>(motion);
    }

    // A fingerprint of this class's layout: its size and the offsets of its members. Code
    // compiled apart from the executable (the generated C++, loaded at run time) is refused if
    // it was compiled against another layout, which the size alone need not show.
    static constexpr uint32_t layout_signature();

  private:
    // The stages of a step, in order.
    void run_step();
    void sense();
    uint8_t classify(int n);
    void fields();
    void handlers();
    void rules();
    void links();
    void compute_motion();
    void publish();

    void update_gradient(const GradientInfo& gradient);
    int32_t next_gradient_value(const GradientInfo& gradient);
    void update_relay(const RelayInfo& relay);
    int32_t link_offer(Link& link, const GradientInfo& gradient, int carried_index);
    int carried_index(uint8_t port, uint8_t gradient) const;
    int find_neighbour(AgentId id) const;
    int links_on(uint8_t end) const;
    void add_link(AgentId peer, uint8_t port, uint8_t end, const int32_t* carried);
    void remove_link(int index);
    void refresh_port_state(uint8_t end);
    void handle_link_message(const Message& m);
    void request_links(uint8_t port);
    void queue(const Message& m);
    bool runs_in_phase(uint8_t phase) const {
        return phase == 0xFF || phase == phase_;
    }

    // Members in the order a step touches them, hot ones first: with thousands of agents a
    // step is bound by memory, so what every step reads shares as few cache lines as it can.
    const Program* program_ = nullptr;
    const GenomeCode* code_ = nullptr;
    int neighbour_count_ = 0;
    int inbox_count_ = 0;
    int outbox_count_ = 0;
    int link_count_ = 0;
    isa::Motion motion_ = isa::Motion::Springs;
    fixed::Vector pull_{0, 0};
    AgentId id_ = no_agent;
    uint8_t phase_ = 0;
    bool entered_ = false; // the current phase's `on enter` has run
    uint32_t random_state_ = 1;
    int32_t sender_ = isa::nobody;
    const Message* handled_ = nullptr;
    int32_t current_[ProgramLimits::query_depth];
    // Per port: the neighbour asked for a link on P.out, and for how many steps.
    AgentId asked_[ProgramLimits::ports];
    uint8_t asked_age_[ProgramLimits::ports];
    uint32_t lost_messages_ = 0;
#if DEVO_CLASS_MEMO
    uint32_t links_version_ = 0;      // counts link changes
    bool classes_memoisable_ = false; // every class condition reads only memo-keyed inputs
    bool memo_valid_ = false;
    uint8_t memo_phase_ = 0;
    int memo_count_ = 0;
    int memo_current_ = 0;
    int memo_words_ = 0; // 8-byte words of a remembered record
    int memo_own_count_ = 0;
    uint32_t memo_links_version_ = 0;
#endif
    alignas(8) uint8_t record_[ProgramLimits::broadcast_bytes];
    int32_t slots_[ProgramLimits::slots];
    int32_t params_[ProgramLimits::params];
    // Each class's spring: bit c of spring_classes_ is set if class c has one.
    uint32_t spring_classes_ = 0;
    SpringConstants springs_[ProgramLimits::classes];
    Link links_[CoreLimits::links];
#if DEVO_PUBLISH_CACHE
    bool published_valid_ = false;
    int32_t published_[ProgramLimits::slots]; // slots_ as of the last rebuilt record
#endif
#if DEVO_CLASS_MEMO
    // Last step's and this step's memo, each sorted by id: neighbour n's id and class, and
    // its record in words n * memo_words_ .. (n + 1) * memo_words_ - 1 (packed, so that a
    // small record costs one word, not a whole ProgramLimits::broadcast_bytes).
    struct ClassMemo {
        AgentId id;
        uint8_t neighbour_class;
    };
    ClassMemo memo_[2][CoreLimits::neighbours + 1]; // + a sentinel
    uint64_t memo_records_[2][CoreLimits::neighbours * ProgramLimits::broadcast_bytes / 8];
    // The memo's keys: the bits of a neighbour's record and this agent's slots that some
    // class condition reads (nothing else can change a class), and their last values.
    uint64_t memo_record_mask_[ProgramLimits::broadcast_bytes / 8];
    uint16_t memo_own_[ProgramLimits::slots];
    int32_t memo_slots_[ProgramLimits::slots];
    void start_class_memo(const Program& program, const GenomeCode& code); // agent_memo.cpp
    void sense_memoised();
    template <int Words>
    int remember_classes(bool self_same, uint8_t* unknown);
#endif
#if DEVO_STEP_MEMO
    // The state a step may change, as the last step began (slots, links and the few scalars
    // below), and the inputs of the last step if it was at rest: each neighbour's id, class
    // and record (packed, rest_words_ words each), and its geometry if the genome reads it.
    struct StepState {
        uint32_t random_state;
        int32_t sender;
        int link_count;
        uint8_t phase;
        bool entered;
        AgentId asked[ProgramLimits::ports];
        uint8_t asked_age[ProgramLimits::ports];
        // The cursors of nested queries; not depth 0, which the sense stage sets from this
        // step's neighbours before anything reads it.
        int32_t nested[ProgramLimits::query_depth - 1];
        bool operator==(const StepState&) const = default;
    };
    bool steps_memoisable_ = false;
    bool resting_ = false;       // the last step changed nothing and sent nothing
    bool rest_geometry_ = false; // the genome reads distances or bearings: they are inputs
    int rest_words_ = 0;         // 8-byte words of a remembered record
    int rest_count_ = 0;         // neighbours of the step at rest
    uint64_t replayed_steps_ = 0;
    StepState rest_state_;
    int32_t rest_slots_[ProgramLimits::slots];
    Link rest_links_[CoreLimits::links];
    int32_t rest_locals_[ProgramLimits::locals];
    AgentId rest_ids_[CoreLimits::neighbours];
    uint8_t rest_classes_[CoreLimits::neighbours];
    int32_t rest_angles_[CoreLimits::neighbours];
    int32_t rest_distances_[CoreLimits::neighbours];
    uint64_t rest_records_[CoreLimits::neighbours * ProgramLimits::broadcast_bytes / 8];
    void start_step_memo(const Program& program, const GenomeCode& code); // agent_memo.cpp
    void step_memoised();
    StepState step_state() const;
    void save_state();
    bool same_state() const;
    // How this step's inputs differ from those of the step at rest: not at all, only in bits
    // of records that no more than their own gradient reads (rest_field_mask_), or otherwise.
    enum class InputChange : uint8_t { None, FieldsOnly, Other };
    InputChange input_change() const;
    bool same_inputs() const {
        return input_change() == InputChange::None;
    }
    void remember_inputs();
    void remember_records();
    bool fields_at_rest(bool& changed);
    // The gradients over classes whose neighbours' values nothing but the gradient itself
    // reads (no field read of any function), and their bits of a record: when only those bits
    // changed, the step repeats the one at rest if each such gradient keeps its value, or (if
    // `value_free`: no function reads its value, only whether it is defined) stays defined or
    // undefined.
    struct FieldGradient {
        uint8_t gradient;
        bool value_free;
    };
    FieldGradient field_gradients_[ProgramLimits::gradients];
    int field_gradient_count_ = 0;
    // The value slots of the gradients over classes whose value no function reads (only
    // whether it is defined): a step that changed one of them but not whether it is defined is
    // still at rest, since the value it took is its update's fixed point.
    uint8_t value_free_slots_[ProgramLimits::gradients];
    int value_free_count_ = 0;
    bool same_slots_but_values() const;
    uint64_t rest_field_mask_[ProgramLimits::broadcast_bytes / 8];
#endif
#if DEVO_STEP_MEMO || DEVO_CLASS_MEMO
    void prefetch_memos() const; // what the memos read of a step (agent_memo.cpp)
#endif
    NeighbourEntry neighbours_[CoreLimits::neighbours];
    // Entry n's record at 8 * program_->broadcast_words() * n. A field is read with an 8-byte
    // access when it starts 8 bytes before ProgramLimits::broadcast_bytes (record.h): past a record
    // of fewer words that reads into the next ones, or into the rest of the array, never out of it.
    uint8_t neighbour_records_[CoreLimits::neighbours * ProgramLimits::broadcast_bytes];
    int32_t locals_[ProgramLimits::locals];
    Message inbox_[CoreLimits::inbox];
    Message outbox_[CoreLimits::outbox];
};

constexpr uint32_t Agent::layout_signature() {
    Fnv1a32 h; // over each size and offset's four bytes
    auto mix = [&h](uint32_t v) { h.add_little_endian(v, 4); };
    mix(sizeof(Agent));
    mix(__builtin_offsetof(Agent, neighbour_count_));
    mix(__builtin_offsetof(Agent, motion_));
    mix(__builtin_offsetof(Agent, random_state_));
    mix(__builtin_offsetof(Agent, current_));
    mix(__builtin_offsetof(Agent, lost_messages_));
    mix(__builtin_offsetof(Agent, record_));
    mix(__builtin_offsetof(Agent, slots_));
    mix(__builtin_offsetof(Agent, params_));
    mix(__builtin_offsetof(Agent, springs_));
    mix(__builtin_offsetof(Agent, links_));
    mix(__builtin_offsetof(Agent, neighbours_));
    mix(__builtin_offsetof(Agent, neighbour_records_));
    mix(__builtin_offsetof(Agent, locals_));
    mix(__builtin_offsetof(Agent, inbox_));
    mix(__builtin_offsetof(Agent, outbox_));
#if DEVO_CLASS_MEMO
    mix(__builtin_offsetof(Agent, memo_));
    mix(__builtin_offsetof(Agent, memo_records_));
#endif
#if DEVO_STEP_MEMO
    mix(__builtin_offsetof(Agent, rest_state_));
    mix(__builtin_offsetof(Agent, rest_records_));
#endif
    mix(sizeof(NeighbourEntry));
    mix(sizeof(Link));
    mix(sizeof(Message));
    return h.value();
}

// How slot `slot` is read from broadcast records.
inline FieldReader slot_reader(const Program& program, uint16_t slot) {
    const SlotInfo& s = program.slots[slot];
    return field_reader(s.bit_offset, s.bit_width, s.low, s.kind == SlotKind::GradientValue);
}
// Reads slot `slot` from a broadcast record (UNDEFINED for an undefined gradient value).
inline int32_t read_record(const Program& program, const uint8_t* record, uint16_t slot) {
    return slot_reader(program, slot).read(record);
}
// Writes `value` into slot `slot` of a broadcast record.
inline void write_record(const Program& program, uint8_t* record, uint16_t slot, int32_t value) {
    const SlotInfo& s = program.slots[slot];
    write_field(record, s.bit_offset, s.bit_width, s.low, s.kind == SlotKind::GradientValue, value);
}

inline int32_t Agent::neighbour_field(int32_t neighbour, uint16_t slot) const {
    if (!is_neighbour(neighbour)) {
        return program_->slots[slot].kind == SlotKind::GradientValue ? isa::undefined_value : 0;
    }
    return read_record(*program_, neighbour_record(neighbour), slot);
}

} // namespace devo::core
