#include "case/yaml_guard.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace isph {

namespace {

/// The keys whose lists have no length fixed by the schema.
bool holds_long_list(const std::string& key) {
  static const std::set<std::string> keys = {"geometry", "probes", "gauges", "points"};
  return keys.count(key) > 0;
}

/// The checking pass: follows the events with a stack of open collections, so that it knows the key path of every
/// node (for messages) and which lists must stay short.
class Guard : public YAML::EventHandler {
 public:
  Guard(const std::string& text, std::string source, std::string root_key)
      : text_(text), source_(std::move(source)), root_key_(std::move(root_key)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      fail(mark,
           "a second YAML document starts here: a case file holds one document (remove the '---' line, or "
           "split the file)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "", nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "", nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string& value) override {
    check_closed(mark);
    node(mark, tag, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark, tag, false);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, tag, true);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Level {
    bool map = false;
    bool short_list = false;  ///< a list whose length the schema fixes
    std::size_t items = 0;
    bool expect_key = true;  ///< in a map: the next node is a key
    std::string key;         ///< in a map: the key whose value comes next
    std::string path;        ///< this collection's key path, for messages
  };

  /// yaml-cpp takes a quoted scalar that is never closed to the end of the file, so that the rest of the file
  /// becomes one string (and an error about it would quote all of it): find the closing quote in the text itself.
  void check_closed(const YAML::Mark& mark) const {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return;
    const char quote = text_[static_cast<std::size_t>(mark.pos)];
    if (quote != '"' && quote != '\'') return;
    for (std::size_t k = static_cast<std::size_t>(mark.pos) + 1; k < text_.size(); ++k) {
      if (quote == '"' && text_[k] == '\\') {
        ++k;  // an escape: \" does not close
      } else if (text_[k] == quote) {
        if (quote == '\'' && k + 1 < text_.size() && text_[k + 1] == '\'') {
          ++k;  // '' is a quote inside a single-quoted string
        } else {
          return;
        }
      }
    }
    fail(mark, std::string("the quote ") + quote +
                   " opened here is never closed (the rest of the file would become one "
                   "string)");
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    throw InputError(source_ + (mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : "") + ": " + message);
  }

  static std::string join(const std::string& path, const std::string& part) {
    return path.empty() ? part : path + "." + part;
  }

  /// Every node: check its tag, and account for it in the collection it belongs to. Returns its key path and
  /// sets `key` to the key it is the value of ("" for a list item, a key, or the root).
  std::string place(const YAML::Mark& mark, const std::string& tag, std::string& key) {
    // yaml-cpp reports "?" for an untagged plain node and "!" for an untagged quoted one; anything else was written.
    if (!tag.empty() && tag != "?" && tag != "!")
      fail(mark, "tag '" + shown(tag) + "' is not part of the case-file schema (remove it)");
    key.clear();
    if (stack_.empty()) {
      key = root_key_;
      return root_key_;
    }
    Level& parent = stack_.back();
    if (parent.map) {
      if (parent.expect_key) return join(parent.path, "(key)");
      key = parent.key;
      return join(parent.path, parent.key);
    }
    const std::size_t index = parent.items++;
    if (parent.short_list && parent.items > max_fixed_list_length)
      fail(mark, "key '" + shown(parent.path) + "': a list of more than " + std::to_string(max_fixed_list_length) +
                     " items; only geometry, probes, gauges and points hold longer lists (docs/case-files.md)");
    return join(parent.path, std::to_string(index));
  }

  /// After a node: a map alternates key and value.
  void placed(const std::string* scalar) {
    if (stack_.empty() || !stack_.back().map) return;
    Level& parent = stack_.back();
    if (parent.expect_key) parent.key = scalar ? shown(*scalar) : "?";
    parent.expect_key = !parent.expect_key;
  }

  void node(const YAML::Mark& mark, const std::string& tag, const std::string* scalar) {
    std::string key;
    place(mark, tag, key);
    placed(scalar);
  }

  void open(const YAML::Mark& mark, const std::string& tag, bool map) {
    std::string key;
    Level level;
    level.path = place(mark, tag, key);
    placed(nullptr);
    if (static_cast<int>(stack_.size()) >= max_yaml_depth)
      fail(mark, "nesting deeper than " + std::to_string(max_yaml_depth) +
                     " levels (the case-file schema needs at most 5); is a bracket or an indentation wrong?");
    level.map = map;
    level.short_list = !map && !holds_long_list(key);
    // A new level is pushed after its parent counted it, so that `placed` above saw the parent.
    stack_.push_back(level);
  }

  const std::string& text_;
  std::string source_;
  std::string root_key_;
  int documents_ = 0;
  std::vector<Level> stack_;
};

}  // namespace

YAML::Node load_guarded_yaml(const std::string& text, const std::string& source, const std::string& what,
                             const std::string& root_key) {
  const auto nul = text.find('\0');
  if (nul != std::string::npos)
    throw InputError(source + ": " + what + " contains a NUL byte (at byte " + std::to_string(nul) +
                     "): it is binary, not YAML text");
  const auto bad = invalid_utf8_offset(text);
  if (bad != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
    throw InputError(source + ":" + std::to_string(line) + ": byte " + std::to_string(bad) +
                     " is not valid UTF-8 (save the file as UTF-8 text)");
  }
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    Guard guard(text, source, root_key);
    // The first document, then whether a second one starts (the guard refuses it at its first event).
    if (parser.HandleNextDocument(guard)) parser.HandleNextDocument(guard);
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    if (!root_key.empty()) throw InputError(source + ": " + what + " is not valid YAML (" + e.msg + ")");
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": malformed YAML: " + e.msg);
  }
}

}  // namespace isph
