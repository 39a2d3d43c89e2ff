// Reading YAML with diagnostics: yaml-cpp's nodes read as maps, lists and scalars of checked
// kinds, every problem buffered as a diagnostic at the node that has it (file:line:col).
#pragma once

#include "support/diagnostics.h"
#include "support/source.h"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace devo::experiment {

// Whether a scalar is written as a decimal integer / a decimal number (no hex, inf or NaN).
bool looks_integer(std::string_view text);
bool looks_real(std::string_view text);
// Whether a scalar is a name: letters, digits and '_', not starting with a digit.
bool looks_like_name(std::string_view text);

// A value to read: the node, where to point when it has no place of its own (a missing value
// points at its key), and how messages name it. Not assignable: assigning a YAML::Node writes
// through to the node it refers to, which would rewrite the document.
struct Item {
    YAML::Node node;
    Location fallback;
    std::string what;

    Item(YAML::Node node_, Location fallback_, std::string what_)
        : node(std::move(node_)), fallback(fallback_), what(std::move(what_)) {}
    Item(const Item&) = default;
    Item& operator=(const Item&) = delete;
};

// One key of a checked map (not assignable either).
struct Field {
    std::string key;
    YAML::Node value;
    Location key_location;

    Field(std::string key_, YAML::Node value_, Location key_location_)
        : key(std::move(key_)), value(std::move(value_)), key_location(key_location_) {}
    Field(const Field&) = default;
    Field& operator=(const Field&) = delete;

    Item item() const { return {value, key_location, fmt::format("'{}'", key)}; }
};

// A map whose keys were checked: known, unique, scalar.
struct MapView {
    std::vector<Field> fields;
    Location location;
    std::vector<std::string> unknown; // keys reported as unknown

    const Field* get(std::string_view key) const {
        for (const Field& field : fields) {
            if (field.key == key) {
                return &field;
            }
        }
        return nullptr;
    }
    bool has(std::string_view key) const { return get(key) != nullptr; }
};

// A special message for a key that is not allowed but means something to the reader.
struct KeyHint {
    std::string_view key;
    std::string_view message;
};

using Keys = std::initializer_list<std::string_view>;

// The reader's structure and scalars; the experiment format's reader derives from it.
class YamlReader {
  public:
    YamlReader(const SourceFile& source, Diagnostics& diagnostics)
        : source_(source), diagnostics_(diagnostics) {}

    // The buffered diagnostics, in the order of the file.
    void flush();

    // The file's one document, or nullopt (with a diagnostic) if it has none, or several.
    std::optional<YAML::Node> parse();

  protected:
    template <typename... Args>
    void error(Location at, const char* code, fmt::format_string<Args...> format, Args&&... args) {
        buffer_.push_back(
            {Severity::Error, code, fmt::format(format, std::forward<Args>(args)...), at});
    }
    template <typename... Args>
    void warning(Location at, const char* code, fmt::format_string<Args...> format,
                 Args&&... args) {
        buffer_.push_back(
            {Severity::Warning, code, fmt::format(format, std::forward<Args>(args)...), at});
    }

    Location at(const YAML::Mark& mark) const;
    Location where(const Item& item) const;
    Location offset_location(const YAML::Node& scalar, std::size_t offset) const;
    std::string describe(const YAML::Node& node) const;
    void wrong_type(const Item& item, std::string_view expected);

    std::optional<MapView> map_of(const Item& item, std::string_view context,
                                  std::span<const std::string_view> allowed,
                                  std::span<const KeyHint> hints = {});
    std::optional<MapView> map(const Item& item, std::string_view context, Keys allowed,
                               std::span<const KeyHint> hints = {}) {
        return map_of(item, context, std::span(allowed.begin(), allowed.size()), hints);
    }
    void require(const MapView& map, std::string_view context, Keys required);
    std::optional<std::vector<Item>> list(const Item& item, std::string_view expected);

    std::optional<std::string> scalar_text(const Item& item, std::string_view expected);
    std::optional<std::string> name(const Item& item);
    std::optional<double> number(const Item& item);
    std::optional<std::int64_t> integer(const Item& item);
    std::optional<std::int64_t> integer_in(const Item& item, std::int64_t low, std::int64_t high);
    std::optional<double> positive(const Item& item);
    std::optional<double> non_negative(const Item& item);
    std::optional<bool> boolean(const Item& item);
    template <typename T, typename Read>
    std::optional<T> read_key(const MapView& map, std::string_view key, Read read);

    std::size_t errors() const {
        return static_cast<std::size_t>(
            std::count_if(buffer_.begin(), buffer_.end(),
                          [](const Diagnostic& d) { return d.severity == Severity::Error; }));
    }

    const SourceFile& source_;
    Diagnostics& diagnostics_;
    std::vector<Diagnostic> buffer_;
};

// The value of an optional key read with `read`; absent: nullopt without a diagnostic.
template <typename T, typename Read>
std::optional<T> YamlReader::read_key(const MapView& map, std::string_view key, Read read) {
    const Field* f = map.get(key);
    if (!f) {
        return std::nullopt;
    }
    return read(f->item());
}

} // namespace devo::experiment
