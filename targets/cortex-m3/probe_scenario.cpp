// The probe's scene: see probe_scenario.h.
#include "targets/cortex-m3/probe_scenario.h"

namespace devo_probe {

using devo::core::AgentId;
using devo::core::Message;
using devo::core::MessageKind;
using devo::core::Neighbour;
using devo::core::SlotKind;

devo::core::Program program;
devo::core::Agent agent;

namespace {

devo::core::Interpreter interpreter{program};

constexpr int scene_size = 3;
constexpr AgentId self = 5;
constexpr AgentId scene_ids[scene_size] = {3, 7, 9}; // sorted, as the core requires
constexpr int max_replies = 4;

Neighbour scene[scene_size];
Message replies[max_replies]; // delivered at the start of the next step
int reply_count = 0;
devo::core::Fnv1a32 hash;

void mix(uint32_t value) {
    hash.add_little_endian(value, 4);
}

// What neighbour `k` broadcasts in slot `s` at step `n`: the first neighbour carries every
// gradient at 0 (it looks like the seed), the second one joins the gradients at step 8, the
// third never does; ports show open; other slots walk through their range.
int32_t scene_value(int k, const devo::core::SlotInfo& s, uint32_t n) {
    switch (s.kind) {
    case SlotKind::GradientValue:
        if (k == 0) {
            return 0;
        }
        return k == 1 && n >= 8 ? 1 : devo::isa::undefined_value;
    case SlotKind::PortEnd:
        return static_cast<int32_t>(devo::core::PortState::Open);
    default: {
        uint32_t span = static_cast<uint32_t>(s.high) - static_cast<uint32_t>(s.low) + 1u;
        uint32_t walk = n / 4 + static_cast<uint32_t>(k);
        return static_cast<int32_t>(static_cast<uint32_t>(s.low) +
                                    (span == 0 ? walk : walk % span));
    }
    }
}

void build_scene(uint32_t n) {
    for (int k = 0; k < scene_size; ++k) {
        Neighbour& nb = scene[k];
        nb.id = scene_ids[k];
        // Bearings a third of a turn apart, turning slowly; distances breathing 0.6 .. 1.2.
        nb.angle = static_cast<int32_t>((21845u * static_cast<uint32_t>(k) + 300u * n) & 0xFFFFu) -
                   devo::fixed::half_turn;
        nb.distance = 600 + 150 * k + static_cast<int32_t>(n % 16u) * 25;
        nb.neighbour_class = 0xFF;
        for (int b = 0; b < devo::core::ProgramLimits::broadcast_bytes; ++b) {
            nb.record[b] = 0;
        }
        for (uint16_t s = 0; s < program.slot_count; ++s) {
            if (program.slots[s].broadcast) {
                devo::core::write_record(program, nb.record, s,
                                         scene_value(k, program.slots[s], n));
            }
        }
    }
}

bool in_scene(AgentId id) {
    for (AgentId known : scene_ids) {
        if (known == id) {
            return true;
        }
    }
    return false;
}

void reply(const Message& m) {
    if (reply_count < max_replies) {
        replies[reply_count++] = m;
    }
}

// The inbox must come in sender-id order.
void deliver_replies() {
    for (int i = 1; i < reply_count; ++i) {
        for (int j = i; j > 0 && replies[j].from < replies[j - 1].from; --j) {
            Message t = replies[j];
            replies[j] = replies[j - 1];
            replies[j - 1] = t;
        }
    }
    for (int i = 0; i < reply_count; ++i) {
        agent.deliver(replies[i]);
    }
    reply_count = 0;
}

} // namespace

const char* setup() {
    devo::core::VerifyError error =
        devo::core::load_program(genome_image, genome_image_size, program);
    if (!error.ok()) {
        return error.reason;
    }
    agent.start(program, interpreter, self, 1, 20240601u, nullptr);
    return nullptr;
}

void step(uint32_t n) {
    build_scene(n);
    agent.set_neighbours(scene, scene_size);
    if (n == 2 && program.port_count > 0) {
        // The first neighbour asks to link on port 0, offering its link gradients at 0.
        Message request{scene_ids[0], self, MessageKind::LinkRequest, 0, {}};
        for (int32_t& f : request.fields) {
            f = 0;
        }
        reply(request);
    }
    deliver_replies();
    agent.step();

    const devo::core::MotionCommand& m = agent.motion();
    mix(static_cast<uint32_t>(m.motion));
    mix(static_cast<uint32_t>(m.turn));
    mix(static_cast<uint32_t>(m.distance));
    for (int b = 0; b < program.broadcast_bytes(); ++b) {
        mix(agent.record()[b]);
    }
    for (int i = 0; i < agent.outbox_size(); ++i) {
        const Message& out = agent.outbox(i);
        mix(out.to);
        mix(static_cast<uint32_t>(out.kind) << 8 | out.code);
        if (out.kind == MessageKind::LinkRequest && in_scene(out.to)) {
            reply({out.to, self, MessageKind::LinkAccept, out.code, {}});
        }
    }
}

uint32_t digest() {
    return hash.value();
}

namespace {

char* put(char* out, const char* text) {
    while (*text != 0) {
        *out++ = *text++;
    }
    return out;
}

char* put_unsigned(char* out, uint32_t v) {
    char digits[10];
    int count = 0;
    do {
        digits[count++] = static_cast<char>('0' + v % 10u);
        v /= 10u;
    } while (v != 0);
    while (count > 0) {
        *out++ = digits[--count];
    }
    return out;
}

char* put_signed(char* out, int32_t v) {
    if (v < 0) {
        *out++ = '-';
        return put_unsigned(out, 0u - static_cast<uint32_t>(v));
    }
    return put_unsigned(out, static_cast<uint32_t>(v));
}

char* put_hex(char* out, uint32_t v) {
    for (int shift = 28; shift >= 0; shift -= 4) {
        *out++ = "0123456789abcdef"[(v >> shift) & 0xFu];
    }
    return out;
}

} // namespace

void trace_line(uint32_t n, char* out) {
    const devo::core::MotionCommand& m = agent.motion();
    out = put(out, "step ");
    out = put_unsigned(out, n);
    out = put(out, " motion ");
    out = put_unsigned(out, static_cast<uint32_t>(m.motion));
    out = put(out, " turn ");
    out = put_signed(out, m.turn);
    out = put(out, " distance ");
    out = put_signed(out, m.distance);
    out = put(out, " links ");
    out = put_unsigned(out, static_cast<uint32_t>(agent.link_count()));
    out = put(out, " out ");
    out = put_unsigned(out, static_cast<uint32_t>(agent.outbox_size()));
    out = put(out, " record ");
    out = put_hex(out, devo::core::fnv1a(agent.record(), program.broadcast_bytes()));
    out = put(out, " digest ");
    out = put_hex(out, hash.value());
    *out++ = '\n';
    *out = 0;
}

} // namespace devo_probe
