#pragma once
// Typed, located reading of a YAML tree for the scenario loader: every value
// is read through a key path, and every failure becomes a one-line
// ScenarioError "file:line:col: key.path: expected X, found Y" (or, for a value
// that came from a --set override, "--set key.path=value: key.path: ...").
// Private to the core library.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace asvsim::scenario_detail {

/// An interval of allowed numbers; infinite bounds mean "no bound".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static constexpr Range any() { return {}; }
  static constexpr Range closed(double a, double b) { return {a, b, false, false}; }
  static constexpr Range openClosed(double a, double b) { return {a, b, true, false}; }
  static constexpr Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static constexpr Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  bool contains(double v) const;
  /// "a number in (0, 1]", "a number > 0", "a finite number".
  std::string text() const;
};

/// Shortest text that reads back as the same double ("0.05", "1e7").
std::string formatNumber(double v);

/// How a node looks, for "found ...": "a map", "a list", "null", "'abc'", "600".
std::string describe(const YAML::Node& node);

/// "a", "a or b", "a, b or c".
std::string wordList(const std::vector<std::string_view>& words);

/// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c".
std::string joinPath(const std::string& path, std::string_view key);
std::string joinPath(const std::string& path, std::size_t index);

/// One --set override, parsed.
struct Override {
  std::string text;   ///< as given: "key.path=value"
  std::string path;   ///< "key.path"
  std::vector<std::string> segments;
  YAML::Node value;
};

/// Parses "key.path=value" (value in YAML syntax). Throws ScenarioError.
Override parseOverride(const std::string& text);

/// Sets the value at the override's path in `root`, creating missing maps;
/// list elements are addressed by index. Throws ScenarioError.
void applyOverride(YAML::Node& root, const Override& o);

/// Where the tree came from: turns a node and a key path into an error location.
class Context {
 public:
  Context(std::string source, std::vector<Override> overrides)
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  /// Throws ScenarioError located at `at` (or at the --set override that wrote `path`).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& what) const;

  const std::string& source() const { return source_; }

  /// The scenario seed, once read: numbers given as distributions draw from it.
  void setSeed(std::uint64_t seed) { seed_ = seed; }
  const std::optional<std::uint64_t>& seed() const { return seed_; }

 private:
  std::string source_;
  std::vector<Override> overrides_;
  std::optional<std::uint64_t> seed_;
};

// typed readers of one node; `path` names it in messages
double readNumber(const Context& ctx, const YAML::Node& node, const std::string& path, const Range& range,
                  std::string_view unit = {});
bool readBool(const Context& ctx, const YAML::Node& node, const std::string& path);
std::string readString(const Context& ctx, const YAML::Node& node, const std::string& path);
std::uint64_t readUint64(const Context& ctx, const YAML::Node& node, const std::string& path);
int readInt(const Context& ctx, const YAML::Node& node, const std::string& path, int lo, int hi);

/// A map node whose keys have been checked: a map, scalar keys, each key once.
/// `allow` then rejects keys outside the schema.
class MapView {
 public:
  MapView(const Context& ctx, const YAML::Node& node, std::string path);
  /// An absent map: no keys; messages are located at `parent`.
  static MapView absent(const Context& ctx, const YAML::Node& parent, std::string path);

  /// Fails on the first key not in `keys`; `note` qualifies the message ("in mode direct").
  void allow(const std::vector<std::string_view>& keys, std::string_view note = {}) const;

  bool has(std::string_view key) const;
  /// The value node of a key that `has` (asserted).
  YAML::Node value(std::string_view key) const;
  std::string path(std::string_view key) const { return joinPath(path_, key); }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const Context& context() const { return *ctx_; }

  double number(std::string_view key, double def, const Range& range, std::string_view unit = {}) const;
  std::optional<double> optionalNumber(std::string_view key, const Range& range, std::string_view unit = {}) const;
  /// A number that must be given; `why` says when ("in mode manual").
  double requiredNumber(std::string_view key, const Range& range, std::string_view why = {}) const;
  bool boolean(std::string_view key, bool def) const;
  std::string string(std::string_view key, const std::string& def) const;
  std::uint64_t uint64(std::string_view key, std::uint64_t def) const;
  int integer(std::string_view key, int def, int lo, int hi) const;

  /// One of a fixed set of words.
  template <class E>
  E choice(std::string_view key, E def, std::initializer_list<std::pair<std::string_view, E>> options) const {
    if (!has(key)) return def;
    const YAML::Node v = value(key);
    std::vector<std::string_view> words;
    for (const auto& option : options) words.push_back(option.first);
    if (v.IsScalar()) {
      for (const auto& [word, e] : options) {
        if (v.Scalar() == word) return e;
      }
    }
    fail(key, "expected " + wordList(words) + ", found " + describe(v));
  }

  /// The same over a table's words (a list of (word, value) pairs).
  template <class E>
  E choice(std::string_view key, E def, const std::vector<std::pair<std::string_view, E>>& options) const {
    if (!has(key)) return def;
    const YAML::Node v = value(key);
    std::vector<std::string_view> words;
    for (const auto& option : options) words.push_back(option.first);
    if (v.IsScalar()) {
      for (const auto& [word, e] : options) {
        if (v.Scalar() == word) return e;
      }
    }
    fail(key, "expected " + wordList(words) + ", found " + describe(v));
  }

  /// A nested map; absent -> an empty view (defaults apply).
  MapView map(std::string_view key) const;

  /// Fails at a key's value (at the key itself when the value is null).
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  /// Fails at the map itself.
  [[noreturn]] void failHere(const std::string& what) const { ctx_->fail(where_, path_, what); }

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };
  const Entry* find(std::string_view key) const;

  MapView(const Context& ctx, std::string path, const YAML::Node& where);

  const Context* ctx_;
  YAML::Node node_;
  YAML::Node where_;  // where messages about the map itself point
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace asvsim::scenario_detail
