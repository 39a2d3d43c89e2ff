// Reading YAML with diagnostics: locations, structure, scalars, and the one document of a file.
#include "experiment/yaml_reader.h"

#include "support/suggest.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace devo::experiment {

namespace {

bool all_digits(std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string_view without_plus(std::string_view text) {
    return !text.empty() && text[0] == '+' ? text.substr(1) : text;
}

} // namespace

bool looks_like_name(std::string_view text) {
    auto head = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
    auto tail = [&](char c) { return head(c) || std::isdigit(static_cast<unsigned char>(c)); };
    return !text.empty() && head(text[0]) && std::all_of(text.begin() + 1, text.end(), tail);
}

// YAML 1.2 core-schema decimal integers: [-+]?[0-9]+.
bool looks_integer(std::string_view text) {
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
        text.remove_prefix(1);
    }
    return all_digits(text);
}

// YAML 1.2 core-schema decimal floats without .inf/.nan: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)
// ([eE][-+]?[0-9]+)?
bool looks_real(std::string_view text) {
    if (!text.empty() && (text[0] == '-' || text[0] == '+')) {
        text.remove_prefix(1);
    }
    std::size_t exponent = text.find_first_of("eE");
    std::string_view mantissa = text.substr(0, exponent);
    std::size_t dot = mantissa.find('.');
    std::string_view whole = mantissa.substr(0, dot);
    std::string_view fraction = dot == std::string_view::npos ? "" : mantissa.substr(dot + 1);
    bool mantissa_ok = dot == std::string_view::npos
                           ? all_digits(whole)
                           : (whole.empty() || all_digits(whole)) &&
                                 (fraction.empty() || all_digits(fraction)) &&
                                 !(whole.empty() && fraction.empty());
    if (!mantissa_ok) {
        return false;
    }
    if (exponent == std::string_view::npos) {
        return true;
    }
    std::string_view power = text.substr(exponent + 1);
    if (!power.empty() && (power[0] == '-' || power[0] == '+')) {
        power.remove_prefix(1);
    }
    return all_digits(power);
}

// ---- Locations, descriptions, the buffer

// yaml-cpp marks are 0-based and count bytes; locations are 1-based and count code points.
Location YamlReader::at(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0 || mark.column < 0) {
        return {};
    }
    auto line = static_cast<std::uint32_t>(mark.line) + 1;
    std::string_view text = source_.line(line);
    auto bytes = static_cast<std::size_t>(mark.column);
    std::size_t shown = count_code_points(text.substr(0, std::min(bytes, text.size())));
    std::size_t beyond = bytes > text.size() ? bytes - text.size() : 0;
    return {line, static_cast<std::uint32_t>(shown + beyond + 1)};
}

Location YamlReader::where(const Item& item) const {
    if (!item.node.IsDefined() || item.node.IsNull()) {
        return item.fallback;
    }
    Location location = at(item.node.Mark());
    return location.valid() ? location : item.fallback;
}

// The location `offset` bytes into a one-line scalar, quoted or not; else the scalar's own.
Location YamlReader::offset_location(const YAML::Node& scalar, std::size_t offset) const {
    YAML::Mark mark = scalar.Mark();
    Location start = at(mark);
    if (!start.valid()) {
        return start;
    }
    std::string_view line = source_.line(start.line);
    auto column = static_cast<std::size_t>(mark.column);
    std::string_view rest = column <= line.size() ? line.substr(column) : std::string_view{};
    const std::string& text = scalar.Scalar();
    bool quoted = !rest.empty() && (rest[0] == '"' || rest[0] == '\'');
    std::string_view body = quoted ? rest.substr(1) : rest;
    if (body.substr(0, text.size()) != text) {
        return start;
    }
    YAML::Mark moved = mark;
    moved.column += static_cast<int>((quoted ? 1 : 0) + std::min(offset, text.size()));
    return at(moved);
}

std::string YamlReader::describe(const YAML::Node& node) const {
    switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
        return "nothing";
    case YAML::NodeType::Sequence:
        return node.size() == 1 ? "a list of 1 item"
                                : fmt::format("a list of {} items", node.size());
    case YAML::NodeType::Map:
        return "a map";
    case YAML::NodeType::Scalar:
        break;
    }
    std::string text = node.Scalar();
    if (count_code_points(text) > 40) {
        text = text.substr(0, 40) + "...";
    }
    return node.Tag() == "!" ? fmt::format("the quoted text \"{}\"", text)
                             : fmt::format("'{}'", text);
}

void YamlReader::wrong_type(const Item& item, std::string_view expected) {
    if (!item.node.IsDefined() || item.node.IsNull()) {
        error(where(item), "missing-value", "{} has no value; expected {}", item.what, expected);
        return;
    }
    error(where(item), "wrong-type", "expected {} for {}, found {}", expected, item.what,
          describe(item.node));
}

void YamlReader::flush() {
    std::stable_sort(buffer_.begin(), buffer_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        auto key = [](const Location& l) { return std::pair(l.line, l.column); };
        return key(a.location) < key(b.location);
    });
    for (Diagnostic& d : buffer_) {
        diagnostics_.add(d.severity, d.location, std::move(d.code), std::move(d.message));
    }
    buffer_.clear();
}

// ---- Structure: maps, lists, scalars

std::optional<MapView> YamlReader::map_of(const Item& item, std::string_view context,
                                          std::span<const std::string_view> allowed,
                                          std::span<const KeyHint> hints) {
    if (!item.node.IsMap()) {
        wrong_type(item, fmt::format("a map ({})", context));
        return std::nullopt;
    }
    MapView view{{}, where(item), {}};
    std::vector<std::pair<std::string, Location>> seen;
    for (const auto& entry : item.node) {
        Location key_location = at(entry.first.Mark());
        if (!entry.first.IsScalar()) {
            error(key_location, "wrong-type", "a key in {} must be a name, found {}", context,
                  describe(entry.first));
            continue;
        }
        std::string key = entry.first.Scalar();
        auto first =
            std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == key; });
        if (first != seen.end()) {
            error(key_location, "duplicate-key", "'{}' is given twice in {} (first on line {})",
                  key, context, first->second.line);
            continue;
        }
        seen.emplace_back(key, key_location);
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) {
            view.fields.emplace_back(key, entry.second, key_location);
            continue;
        }
        view.unknown.push_back(key);
        auto hint = std::find_if(hints.begin(), hints.end(),
                                 [&](const KeyHint& h) { return h.key == key; });
        if (hint != hints.end()) {
            error(key_location, "unknown-key", "unknown key '{}' in {}: {}", key, context,
                  hint->message);
        } else {
            error(key_location, "unknown-key", "unknown key '{}' in {}{}", key, context,
                  did_you_mean_or_expected(key, allowed));
        }
    }
    return view;
}

// A missing key that a misspelt one already stands for is not reported twice.
void YamlReader::require(const MapView& map, std::string_view context, Keys required) {
    for (std::string_view key : required) {
        bool misspelt =
            std::any_of(map.unknown.begin(), map.unknown.end(),
                        [&](const std::string& wrong) { return edit_distance(wrong, key) <= 2; });
        if (!map.has(key) && !misspelt) {
            error(map.location, "missing-key", "{} needs '{}'", context, key);
        }
    }
}

std::optional<std::vector<Item>> YamlReader::list(const Item& item, std::string_view expected) {
    if (!item.node.IsSequence()) {
        wrong_type(item, expected);
        return std::nullopt;
    }
    std::vector<Item> items;
    Location list_location = where(item);
    for (std::size_t i = 0; i < item.node.size(); ++i) {
        items.push_back(
            {item.node[i], list_location, fmt::format("item {} of {}", i + 1, item.what)});
    }
    return items;
}

std::optional<std::string> YamlReader::scalar_text(const Item& item, std::string_view expected) {
    if (!item.node.IsScalar()) {
        wrong_type(item, expected);
        return std::nullopt;
    }
    return item.node.Scalar();
}

std::optional<std::string> YamlReader::name(const Item& item) {
    auto text = scalar_text(item, "a name");
    if (text && !looks_like_name(*text)) {
        error(where(item), "wrong-type",
              "expected a name (letters, digits and '_', not starting with a digit) for {}, "
              "found {}",
              item.what, describe(item.node));
        return std::nullopt;
    }
    return text;
}

std::optional<double> YamlReader::number(const Item& item) {
    if (!item.node.IsScalar() || item.node.Tag() == "!" || !looks_real(item.node.Scalar())) {
        wrong_type(item, "a number");
        return std::nullopt;
    }
    std::string_view text = without_plus(item.node.Scalar());
    double value = 0;
    auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (status != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
        error(where(item), "out-of-range", "{} is too large: {}", item.what, describe(item.node));
        return std::nullopt;
    }
    return value;
}

std::optional<std::int64_t> YamlReader::integer(const Item& item) {
    bool scalar = item.node.IsScalar() && item.node.Tag() != "!";
    if (scalar && !looks_integer(item.node.Scalar()) && looks_real(item.node.Scalar())) {
        error(where(item), "wrong-type", "expected a whole number for {}, found {}", item.what,
              describe(item.node));
        return std::nullopt;
    }
    if (!scalar || !looks_integer(item.node.Scalar())) {
        wrong_type(item, "a whole number");
        return std::nullopt;
    }
    std::string_view text = without_plus(item.node.Scalar());
    std::int64_t value = 0;
    auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (status != std::errc{} || end != text.data() + text.size()) {
        error(where(item), "out-of-range", "{} is too large: {}", item.what, describe(item.node));
        return std::nullopt;
    }
    return value;
}

std::optional<std::int64_t> YamlReader::integer_in(const Item& item, std::int64_t low,
                                                   std::int64_t high) {
    auto value = integer(item);
    if (value && *value < low) {
        error(where(item), "out-of-range", "{} must be at least {}, found {}", item.what, low,
              *value);
        return std::nullopt;
    }
    if (value && *value > high) {
        error(where(item), "out-of-range", "{} must be at most {}, found {}", item.what, high,
              *value);
        return std::nullopt;
    }
    return value;
}

std::optional<double> YamlReader::positive(const Item& item) {
    auto value = number(item);
    if (value && *value <= 0) {
        error(where(item), "out-of-range", "{} must be greater than 0, found {}", item.what,
              *value);
        return std::nullopt;
    }
    return value;
}

std::optional<double> YamlReader::non_negative(const Item& item) {
    auto value = number(item);
    if (value && *value < 0) {
        error(where(item), "out-of-range", "{} must not be negative, found {}", item.what, *value);
        return std::nullopt;
    }
    return value;
}

// YAML 1.2 core booleans only: 'yes', 'on' and friends are text, not truth values.
std::optional<bool> YamlReader::boolean(const Item& item) {
    if (item.node.IsScalar() && item.node.Tag() != "!") {
        const std::string& text = item.node.Scalar();
        if (text == "true" || text == "True" || text == "TRUE") {
            return true;
        }
        if (text == "false" || text == "False" || text == "FALSE") {
            return false;
        }
    }
    wrong_type(item, "true or false");
    return std::nullopt;
}

// ---- The document

namespace {

// Walks the documents of `text` without building them. yaml-cpp 0.7's LoadAll loops forever on
// a stray token such as a top-level ',' (its parser returns the same empty document again and
// again: yaml-cpp issue 1040), and Load silently drops what follows the first document; so the
// documents are counted here, at most three, and a repeated empty document at one place is
// reported as the syntax error it is.
class DocumentProbe : public YAML::EventHandler {
  public:
    void OnDocumentStart(const YAML::Mark&) override {
        depth_ = 0;
        first_.reset();
        null_root_ = false;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
        null_root_ = depth_ == 0 && !first_;
        seen(mark);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { seen(mark); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  const std::string&) override {
        seen(mark);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
        seen(mark);
        ++depth_;
    }
    void OnSequenceEnd() override { --depth_; }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
        seen(mark);
        ++depth_;
    }
    void OnMapEnd() override { --depth_; }

    std::optional<YAML::Mark> first() const { return first_; }
    bool null_root() const { return null_root_; }

  private:
    void seen(const YAML::Mark& mark) {
        if (!first_) {
            first_ = mark;
        }
    }
    int depth_ = 0;
    std::optional<YAML::Mark> first_;
    bool null_root_ = false;
};

void probe_documents(const std::string& text, std::optional<YAML::Mark>& stuck,
                     std::optional<YAML::Mark>& second) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentProbe probe;
    std::optional<YAML::Mark> previous_null;
    for (int document = 0; document < 3 && parser.HandleNextDocument(probe); ++document) {
        std::optional<YAML::Mark> first = probe.first();
        if (probe.null_root() && previous_null && first && first->pos == previous_null->pos) {
            stuck = first;
            return;
        }
        previous_null = probe.null_root() ? first : std::nullopt;
        if (document == 1 && !second) {
            second = first.value_or(YAML::Mark());
        }
    }
}

} // namespace

std::optional<YAML::Node> YamlReader::parse() {
    const std::string& text = source_.text();
    if (!utf8_valid(text)) {
        std::size_t bad = 0;
        while (bad < text.size() && utf8_sequence_length(text, bad) != 0) {
            bad += utf8_sequence_length(text, bad);
        }
        error(source_.location_of(bad), "invalid-utf8", "the file is not valid UTF-8");
        return std::nullopt;
    }
    std::optional<YAML::Mark> stuck;
    std::optional<YAML::Mark> second;
    YAML::Node root;
    try {
        probe_documents(text, stuck, second);
        if (!stuck) {
            root = YAML::Load(text);
        }
    } catch (const YAML::Exception& e) {
        error(at(e.mark), "yaml-syntax", "invalid YAML: {}", e.msg);
        return std::nullopt;
    } catch (const std::exception& e) {
        error({}, "yaml-syntax", "invalid YAML: {}", e.what());
        return std::nullopt;
    }
    if (stuck) {
        Location location = at(*stuck);
        std::string_view line = source_.line(location.line);
        auto column = static_cast<std::size_t>(stuck->column);
        char c = column < line.size() ? line[column] : ' ';
        if (std::isgraph(static_cast<unsigned char>(c))) {
            error(location, "yaml-syntax", "invalid YAML: unexpected '{}'", c);
        } else {
            error(location, "yaml-syntax", "invalid YAML: unexpected text");
        }
        return std::nullopt;
    }
    if (second) {
        // Point at the '---' that starts the second document, when there is one.
        Location location = at(*second);
        for (std::uint32_t line = location.line; line > 1; --line) {
            if (source_.line(line - 1).substr(0, 3) == "---") {
                location = {line - 1, 1};
                break;
            }
        }
        error(location, "multiple-documents",
              "an experiment file holds one YAML document; this is a second one");
        return std::nullopt;
    }
    if (!root.IsDefined() || root.IsNull()) {
        error({}, "empty-file",
              "the file holds no experiment; it needs 'experiment', 'genome', 'robots' and "
              "'steps'");
        return std::nullopt;
    }
    return root;
}

} // namespace devo::experiment
