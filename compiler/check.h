// Name resolution, type checking, range checks and warnings over a parsed genome.
#pragma once

#include "compiler/ast.h"
#include "support/diagnostics.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace devo {

enum class SymbolKind {
    Param,
    EnumType,
    EnumMember,
    State,
    Relay,
    Def,
    Port,
    Gradient,
    Class,
    Message,
    Phase,
    Role
};

// What a global name refers to: its kind and its index in the Genome's list of that kind
// (for an enum member, `index` is the enum and `member` the member's value).
struct Symbol {
    SymbolKind kind;
    int index;
    int member = -1;
    Location location;
};

// An integer range as declared (`int in 0..10`) or inferred.
struct Range {
    std::int64_t low;
    std::int64_t high;
};

// The checker's findings that later stages need: symbols and resolved declared ranges.
struct CheckedGenome {
    std::unordered_map<std::string, Symbol> symbols;
    std::vector<Range> param_ranges;           // per param (thousandths for real params)
    std::vector<Range> state_ranges;           // per state (bool 0..1, enum 0..members-1)
    std::vector<Range> relay_ranges;           // per relay
    std::vector<std::int64_t> gradient_limits; // per gradient: largest hop count
    std::vector<int> port_capacities;          // per port
};

// Checks `genome` and annotates its expressions with types; reports to `diagnostics`.
CheckedGenome check_genome(ast::Genome& genome, Diagnostics& diagnostics);

std::string_view symbol_kind_name(SymbolKind kind);

} // namespace devo
