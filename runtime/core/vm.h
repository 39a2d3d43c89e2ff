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

    const Program& program_;
};

} // namespace devo::core
