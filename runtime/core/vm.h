// The bytecode interpreter: runs a verified program's functions for an agent.
#pragma once

#include "runtime/core/agent.h"

namespace devo::core {

class Interpreter final : public GenomeCode {
  public:
    explicit Interpreter(const Program& program) : program_(program) {}

    int32_t call(Agent& agent, uint16_t function) const override;

  private:
    int32_t query(Agent& agent, const uint8_t* operands) const;
    // Pops message `message`'s fields into `fields` (the last field was on top); the new sp.
    int pop_fields(const int32_t* stack, int sp, uint8_t message, int32_t* fields) const;

    const Program& program_;
};

} // namespace devo::core
