// The agent core's step: sense, fields, handlers, rules, links, motion, broadcast.
#include "runtime/core/agent.h"

#include "runtime/core/agent_detail.h"
#include "runtime/core/semantics.h"
#include "runtime/core/spring_lanes.h"

namespace devo::core {

using detail::for_each_instruction;
using detail::no_class;
using detail::prefetch_lines;
#if DEVO_PUBLISH_CACHE
using detail::copy_slots;
using detail::same_slots;
#endif

namespace {

int32_t spring_value(const int32_t* params, const SpringOperand& o) {
    return o.is_param ? params[o.value] : o.value;
}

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

bool reads_neighbour_geometry(const Program& p) {
    bool reads = false;
    for_each_instruction(p, [&](isa::Opcode op, const uint8_t*) {
        reads = reads || op == isa::Opcode::NDIST || op == isa::Opcode::NANGLE;
    });
    return reads;
}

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
    start_class_memo(program, code);
#endif
#if DEVO_STEP_MEMO
    start_step_memo(program, code);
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
#if DEVO_STEP_MEMO || DEVO_CLASS_MEMO
    prefetch_memos(); // agent_memo.cpp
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
        step_memoised(); // agent_memo.cpp
        return;
    }
#endif
    run_step();
}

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

// 32-bit sums of forces clamped to largest_spring_force.
static_assert(CoreLimits::neighbours < 256 && CoreLimits::neighbours <= fixed::small_divisors,
              "spring sums fit in int32 and divide by their count");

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
        int32_t stretch =
            static_cast<int32_t>(raw_stretch < -largest_spring_force  ? -largest_spring_force
                                 : raw_stretch > largest_spring_force ? largest_spring_force
                                                                      : raw_stretch);
        int32_t force = semantics::clamp(spring_force(stretch, spring.stiffness),
                                         -largest_spring_force, largest_spring_force);
        fixed::Vector v = fixed::polar_fast(entry.angle, force);
        sum.x += v.x;
        sum.y += v.y;
    }
    return sum;
}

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
