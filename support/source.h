// A genome or experiment file held in memory, with the line index used by diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace devo {

// A position in a source file: 1-based line and column (columns count code points).
struct Location {
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    bool valid() const { return line != 0; }
    friend bool operator==(const Location&, const Location&) = default;
};

class SourceFile {
  public:
    SourceFile(std::string name, std::string text);

    const std::string& name() const { return name_; }
    const std::string& text() const { return text_; }
    std::size_t line_count() const { return line_starts_.size(); }

    // The text of a 1-based line without its line terminator.
    std::string_view line(std::uint32_t line) const;

    // The location of a byte offset into the text.
    Location location_of(std::size_t offset) const;

  private:
    std::string name_;
    std::string text_;
    std::vector<std::size_t> line_starts_;
};

// Files larger than this are refused before parsing (a genome is a few kilobytes).
inline constexpr std::size_t max_source_bytes = 64u << 20;

// Reads `path`; a missing, unreadable or oversized file gives nullptr and the reason in `error`,
// never a throw. `kind` names what the file should hold, for the reasons ("a genome").
std::unique_ptr<SourceFile> read_source(const std::string& path, std::string& error,
                                        const char* kind = "a genome");

// Length of the valid UTF-8 sequence starting at byte `at`, or 0 if the bytes there are invalid.
std::size_t utf8_sequence_length(std::string_view text, std::size_t at);

// Whether `text` is valid UTF-8 throughout.
bool utf8_valid(std::string_view text);

// Counts the code points of UTF-8 text (continuation bytes are not counted).
std::size_t count_code_points(std::string_view text);

} // namespace devo
