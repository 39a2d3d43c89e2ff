// The instruction set as the wire format fixes it: every opcode's byte pinned (an image sent
// to a robot must mean the same after the table changes).
#include "runtime/core/isa.h"

#include <gtest/gtest.h>

#include <iterator>
#include <set>

namespace {

using namespace devo;
using isa::Opcode;

struct Pin {
    Opcode op;
    const char* name;
    int byte;
};

// The bytes robots know. Append a row for a new opcode; never change one.
const Pin pinned[] = {
    {Opcode::PUSH, "PUSH", 0},
    {Opcode::PUSH_SMALL, "PUSH_SMALL", 1},
    {Opcode::LOAD, "LOAD", 2},
    {Opcode::STORE, "STORE", 3},
    {Opcode::PARAM, "PARAM", 4},
    {Opcode::LOCAL_GET, "LOCAL_GET", 5},
    {Opcode::LOCAL_SET, "LOCAL_SET", 6},
    {Opcode::NFIELD, "NFIELD", 7},
    {Opcode::NDIST, "NDIST", 8},
    {Opcode::NANGLE, "NANGLE", 9},
    {Opcode::CURRENT, "CURRENT", 10},
    {Opcode::SENDER, "SENDER", 11},
    {Opcode::FIELD, "FIELD", 12},
    {Opcode::PHASE, "PHASE", 13},
    {Opcode::ADD, "ADD", 14},
    {Opcode::SUB, "SUB", 15},
    {Opcode::MUL, "MUL", 16},
    {Opcode::DIV, "DIV", 17},
    {Opcode::MOD, "MOD", 18},
    {Opcode::NEG, "NEG", 19},
    {Opcode::ABS, "ABS", 20},
    {Opcode::MIN, "MIN", 21},
    {Opcode::MAX, "MAX", 22},
    {Opcode::HADD, "HADD", 23},
    {Opcode::HSUB, "HSUB", 24},
    {Opcode::HMUL, "HMUL", 25},
    {Opcode::HDIV, "HDIV", 26},
    {Opcode::HMOD, "HMOD", 27},
    {Opcode::HNEG, "HNEG", 28},
    {Opcode::HABS, "HABS", 29},
    {Opcode::HMIN, "HMIN", 30},
    {Opcode::HMAX, "HMAX", 31},
    {Opcode::EQ, "EQ", 32},
    {Opcode::NE, "NE", 33},
    {Opcode::LT, "LT", 34},
    {Opcode::LE, "LE", 35},
    {Opcode::GT, "GT", 36},
    {Opcode::GE, "GE", 37},
    {Opcode::HLT, "HLT", 38},
    {Opcode::HLE, "HLE", 39},
    {Opcode::HGT, "HGT", 40},
    {Opcode::HGE, "HGE", 41},
    {Opcode::NOT, "NOT", 42},
    {Opcode::DEFINED, "DEFINED", 43},
    {Opcode::DEFINED_OR, "DEFINED_OR", 44},
    {Opcode::IS_CLASS, "IS_CLASS", 45},
    {Opcode::LINKED, "LINKED", 46},
    {Opcode::RANDOM, "RANDOM", 47},
    {Opcode::QUERY, "QUERY", 48},
    {Opcode::JUMP, "JUMP", 49},
    {Opcode::JUMP_IF_FALSE, "JUMP_IF_FALSE", 50},
    {Opcode::JUMP_IF_TRUE, "JUMP_IF_TRUE", 51},
    {Opcode::KEEP_IF_FALSE, "KEEP_IF_FALSE", 52},
    {Opcode::KEEP_IF_TRUE, "KEEP_IF_TRUE", 53},
    {Opcode::POP, "POP", 54},
    {Opcode::PORT_OPEN, "PORT_OPEN", 55},
    {Opcode::PORT_CLOSE, "PORT_CLOSE", 56},
    {Opcode::SOURCE_BECOME, "SOURCE_BECOME", 57},
    {Opcode::SOURCE_STOP, "SOURCE_STOP", 58},
    {Opcode::HANDOVER, "HANDOVER", 59},
    {Opcode::SEND, "SEND", 60},
    {Opcode::BROADCAST, "BROADCAST", 61},
    {Opcode::MOVE, "MOVE", 62},
    {Opcode::RETURN, "RETURN", 63},
    {Opcode::RETURN_VALUE, "RETURN_VALUE", 64},
    {Opcode::LOAD_DEFINED, "LOAD_DEFINED", 65},
    {Opcode::EQ_SMALL, "EQ_SMALL", 66},
    {Opcode::NFIELD_CURRENT, "NFIELD_CURRENT", 67},
    {Opcode::JUMP_IF_NE_SMALL, "JUMP_IF_NE_SMALL", 68},
    {Opcode::JUMP_IF_EQ_SMALL, "JUMP_IF_EQ_SMALL", 69},
};

TEST(Isa, OpcodeBytesArePinned) {
    std::set<int> bytes;
    for (const Pin& pin : pinned) {
        EXPECT_EQ(static_cast<int>(pin.op), pin.byte) << pin.name;
        EXPECT_STREQ(isa::name(pin.op), pin.name) << "byte " << pin.byte;
        EXPECT_TRUE(isa::is_opcode(static_cast<std::uint8_t>(pin.byte))) << pin.name;
        bytes.insert(pin.byte);
    }
    EXPECT_EQ(bytes.size(), std::size(pinned)) << "two pins share a byte";
    EXPECT_EQ(static_cast<int>(std::size(pinned)), isa::opcode_count)
        << "an opcode of isa.h has no pinned byte here: pin it (or a pinned one was removed)";
    for (int byte = isa::opcode_count; byte < 256; ++byte) {
        EXPECT_FALSE(isa::is_opcode(static_cast<std::uint8_t>(byte))) << byte;
    }
}

} // namespace
