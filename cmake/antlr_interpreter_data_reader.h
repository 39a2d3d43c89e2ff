// Stands in for ANTLR 4.9's misc/InterpreterDataReader.h in clang builds only (see
// cmake/antlr-clang-overlay.yaml.in): that header does not compile with clang 14 and
// libstdc++ (a const std::vector member without an initializer), and devo never uses it.
#pragma once
