// The shape-tree language of structure expectations: rooted trees written as s-expressions,
// "(a (b c) d)", compared with link graphs by a canonical text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace devo::experiment {

struct TreeNode {
    std::string label;
    std::vector<TreeNode> children;
};

// Parses a tree written as an s-expression, "(a (b c) d)": a node is a name, or a parenthesised
// name followed by its children. Errors give the byte offset into `text`.
struct TreeParseError {
    std::size_t offset;
    std::string message;
};
std::variant<TreeNode, TreeParseError> parse_tree(std::string_view text);

// A canonical text of the unordered rooted tree, labels dropped: two trees are isomorphic
// exactly when their canonical texts are equal.
std::string canonical_tree(const TreeNode& root);
std::size_t tree_size(const TreeNode& root);

// A path of `length` nodes labelled PORT0, PORT1, ... (a leg grown over port `port`).
TreeNode path_of(const std::string& port, std::int64_t length);

} // namespace devo::experiment
