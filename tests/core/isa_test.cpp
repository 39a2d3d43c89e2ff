// The instruction set as the wire format fixes it: every opcode's byte pinned (an image sent
// to a robot must mean the same after the table changes), and every opcode of isa.h encoded
// by the bytecode back end and translated by the C++ back end over the test genomes, whose
// instructions then behave the same on the VM and in the generated C++.
#include "compiler/emit_cpp.h"
#include "harness/static_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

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

// Instructions by opcode byte, over every function of a verified program.
devo::OpcodeCounts encoded(const core::Program& p) {
    devo::OpcodeCounts counts{};
    for (std::uint16_t f = 0; f < p.function_count; ++f) {
        const std::uint8_t* code = p.code + p.functions[f].code_offset;
        for (std::uint32_t pc = 0; pc < p.functions[f].code_bytes;) {
            ++counts[code[pc]];
            auto op = static_cast<Opcode>(code[pc]);
            pc += 1 + static_cast<std::uint32_t>(isa::operand_bytes(isa::info(op).format));
        }
    }
    return counts;
}

// POP, which no genome compiles to (the language has no expression statement), in a program
// built by hand: a rule that pushes a value and drops it.
std::vector<std::uint8_t> pop_image() {
    ir::Module m;
    m.name = "pop";
    m.phases = {"main"};
    m.enter_phase = {isa::no_function};
    ir::Function f{"drop", ir::FunctionKind::Body, {}, 0};
    f.code = {{Opcode::PHASE}, {Opcode::POP}, {Opcode::RETURN}};
    m.functions.push_back(f);
    m.rules.push_back({"drop", 0, ir::every_phase});
    return encode_image(m);
}

std::vector<std::filesystem::path> test_genomes() {
    return devo::testing::test_genome_files(DEVO_SOURCE_DIR);
}

TEST(BackEnds, EveryOpcodeIsEncodedAndTranslatedToCpp) {
    std::vector<std::vector<std::uint8_t>> images;
    for (const auto& path : test_genomes()) {
        images.push_back(
            devo::testing::compile_file(path.string(), devo::testing::Engine::Vm).image);
    }
    images.push_back(pop_image());
    devo::OpcodeCounts in_images{};
    devo::OpcodeCounts in_cpp{};
    for (const auto& image : images) {
        core::Program program;
        core::VerifyError error =
            core::load_program(image.data(), static_cast<std::uint32_t>(image.size()), program);
        ASSERT_TRUE(error.ok()) << error.reason;
        devo::OpcodeCounts counts = encoded(program);
        devo::OpcodeCounts emitted{};
        emit_cpp(program, "devo_genome", &emitted);
        for (int op = 0; op < isa::opcode_count; ++op) {
            // Verified code has no unreachable instruction: the C++ back end translates each.
            EXPECT_EQ(emitted[op], counts[op]) << isa::opcode_names[op];
            in_images[op] += counts[op];
            in_cpp[op] += emitted[op];
        }
    }
    for (int op = 0; op < isa::opcode_count; ++op) {
        EXPECT_GT(in_images[op], 0u) << isa::opcode_names[op]
                                     << " is in no test genome's image: add it to one of "
                                        "tests/core/genomes";
        EXPECT_GT(in_cpp[op], 0u) << isa::opcode_names[op] << " was never translated to C++";
    }
}

// Every slot of every agent, after each step; `heard`: whether a message reached its handler.
std::vector<std::int32_t> run_every_opcode(devo::testing::Engine engine, bool& heard) {
    auto g = devo::testing::compile_file(
        std::string(DEVO_SOURCE_DIR) + "/tests/core/genomes/every_opcode.genome", engine);
    std::vector<int> roles = {g.role("origin"), g.role("plain"), g.role("plain"), g.role("plain"),
                              g.role("plain")};
    devo::testing::StaticWorld world(g, {{0, 0}, {1, 0.5}, {2, -0.3}, {2.5, 1}, {3.5, 0.2}},
                                     {{0, 1}, {1, 2}, {1, 3}, {2, 3}, {3, 4}}, roles);
    std::vector<std::int32_t> trace;
    for (int step = 0; step < 24; ++step) {
        if (step == 12) {
            world.set_phase(1);
        }
        world.step();
        for (int a = 0; a < world.size(); ++a) {
            for (int s = 0; s < g.program->slot_count; ++s) {
                trace.push_back(world.agent(a).slot(s));
            }
            heard = heard || world.value(a, "heard") != 0;
        }
    }
    return trace;
}

TEST(BackEnds, EveryOpcodeBehavesTheSameInTheVmAndTheGeneratedCpp) {
    bool heard_vm = false, heard_cpp = false;
    std::vector<std::int32_t> vm = run_every_opcode(devo::testing::Engine::Vm, heard_vm);
    std::vector<std::int32_t> cpp = run_every_opcode(devo::testing::Engine::Cpp, heard_cpp);
    EXPECT_EQ(vm, cpp);
    EXPECT_TRUE(heard_vm) << "no broadcast message reached a handler: BROADCAST and SENDER untried";
    std::set<std::int32_t> values(vm.begin(), vm.end());
    EXPECT_GT(values.size(), 20u) << "the genome computes too little to tell the engines apart";
}

} // namespace
