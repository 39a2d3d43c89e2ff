// The shape-tree language of structure expectations: s-expressions of port paths, parsed with
// positions for diagnostics, and their canonical form.
#include "experiment/shape_tree.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string>

namespace devo::experiment {

namespace {

constexpr std::size_t max_tree_depth = 256;

class TreeParser {
  public:
    explicit TreeParser(std::string_view text) : text_(text) {}

    std::variant<TreeNode, TreeParseError> parse() {
        TreeNode root;
        skip_space();
        if (at_end()) {
            return TreeParseError{pos_, "the tree is empty"};
        }
        if (!node(root, 0)) {
            return *error_;
        }
        skip_space();
        if (!at_end()) {
            return TreeParseError{pos_, "unexpected text after the tree's closing ')'"};
        }
        return root;
    }

  private:
    bool at_end() const { return pos_ >= text_.size(); }
    void skip_space() {
        while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            ++pos_;
        }
    }
    bool fail(std::size_t at, std::string message) {
        error_ = TreeParseError{at, std::move(message)};
        return false;
    }
    std::string name() {
        std::size_t start = pos_;
        while (!at_end() && text_[pos_] != '(' && text_[pos_] != ')' &&
               !std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            ++pos_;
        }
        return std::string(text_.substr(start, pos_ - start));
    }
    // A name, or '(' name tree* ')'.
    bool node(TreeNode& out, std::size_t depth) {
        if (text_[pos_] == ')') {
            return fail(pos_, "unexpected ')'");
        }
        if (text_[pos_] != '(') {
            out.label = name();
            return true;
        }
        std::size_t open = pos_++;
        if (depth >= max_tree_depth) {
            return fail(open, fmt::format("nested more than {} deep", max_tree_depth));
        }
        skip_space();
        if (at_end() || text_[pos_] == '(' || text_[pos_] == ')') {
            return at_end() ? fail(open, "this '(' is never closed")
                            : fail(pos_, "expected the node's name after '('");
        }
        out.label = name();
        for (;;) {
            skip_space();
            if (at_end()) {
                return fail(open, "this '(' is never closed");
            }
            if (text_[pos_] == ')') {
                ++pos_;
                return true;
            }
            out.children.emplace_back();
            if (!node(out.children.back(), depth + 1)) {
                return false;
            }
        }
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::optional<TreeParseError> error_;
};

} // namespace

std::variant<TreeNode, TreeParseError> parse_tree(std::string_view text) {
    return TreeParser(text).parse();
}

std::string canonical_tree(const TreeNode& root) {
    std::vector<std::string> children;
    for (const TreeNode& child : root.children) {
        children.push_back(canonical_tree(child));
    }
    std::sort(children.begin(), children.end());
    std::string out = "(";
    for (const std::string& child : children) {
        out += child;
    }
    return out + ")";
}

std::size_t tree_size(const TreeNode& root) {
    std::size_t size = 1;
    for (const TreeNode& child : root.children) {
        size += tree_size(child);
    }
    return size;
}

TreeNode path_of(const std::string& port, std::int64_t length) {
    TreeNode tail{fmt::format("{}{}", port, length), {}};
    for (std::int64_t i = length - 1; i >= 1; --i) {
        TreeNode node{fmt::format("{}{}", port, i), {}};
        node.children.push_back(std::move(tail));
        tail = std::move(node);
    }
    return tail;
}

} // namespace devo::experiment
