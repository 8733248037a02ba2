#pragma once

// Checked reading of YAML files whose errors name "file:line:column: key: expected ..., got ...".
// Shared by the scene loader's format and the experiment suites (experiments/suite.cc), so that
// every file a user writes reports mistakes the same way. Header-only: callers link yaml-cpp.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "algorithms/input_error.h"
#include "environments/scene.h"

namespace oabench {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  SourceMark MarkOf(const YAML::Node& node) const {
    YAML::Mark mark = node.Mark();
    // An empty value ("key:" and nothing after it) carries the mark of whatever comes next, often
    // the start of the next line: its key's place is where the user looks.
    if (node.IsNull()) {
      for (const auto& [value, key_mark] : empty_value_keys_) {
        if (value.is(node)) mark = key_mark;
      }
    }
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }
  SourceMark MarkOf(const YAML::Mark& mark) const {
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }

  [[noreturn]] void Fail(const SourceMark& mark, const std::string& key,
                         const std::string& what) const {
    throw InputError(ToString(mark) + ": " + key + ": " + what);
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    Fail(MarkOf(node), key, what);
  }

  // What a node is, for the "got ..." part of a message.
  static std::string Describe(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null:
        return "nothing (null)";
      case YAML::NodeType::Scalar:
        return "'" + node.Scalar() + "'";
      case YAML::NodeType::Sequence:
        return "a sequence of " + std::to_string(node.size()) +
               (node.size() == 1 ? " element" : " elements");
      case YAML::NodeType::Map:
        return "a map";
      case YAML::NodeType::Undefined:
        break;
    }
    return "nothing";
  }

  // A key as the "key" part of a message: itself when it reads as a name (letters, digits, '_',
  // '-', '.'), else "(key)", so that a key holding ": " or a line break cannot pass for the
  // message's own separators (found by the scene_parser fuzz target: a quoted key starting with
  // ": "); the message's "got ..." part quotes such a key whole.
  static std::string KeyName(const std::string& key) {
    bool plain = !key.empty() && key.size() <= 64;
    for (const char c : key) {
      const bool name_char = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                             (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
      plain = plain && name_char;
    }
    return plain ? key : "(key)";
  }

  static std::string Join(const std::vector<std::string_view>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i > 0) out += ", ";
      out += names[i];
    }
    return out;
  }

  // The fields of a map, checked against the keys it may hold (an empty `valid` accepts any
  // scalar key, for free-form maps such as parameter sets). Unknown and repeated keys fail.
  class Fields {
   public:
    Fields(const YamlReader& reader, const YAML::Node& map, std::string path,
           std::vector<std::string_view> valid)
        : reader_(reader), map_(map), path_(std::move(path)) {
      if (!map.IsMap()) {
        reader.Fail(map, path_.empty() ? "(document)" : path_,
                    (valid.empty() ? std::string("expected a map")
                                   : "expected a map with keys " + Join(valid)) +
                        ", got " + Describe(map));
      }
      for (const auto& entry : map) {
        const YAML::Node& key_node = entry.first;
        const std::string key = key_node.IsScalar() ? key_node.Scalar() : "";
        bool known = valid.empty();
        for (std::string_view name : valid) known = known || name == key;
        if (!key_node.IsScalar() || !known) {
          // A key that is no text (null, a sequence, a map) still gets a readable place.
          reader.Fail(key_node, Child(KeyName(key)),
                      "expected one of the keys " + Join(valid) + ", got unknown key " +
                          Describe(key_node));
        }
        for (const auto& [seen, unused] : entries_) {
          if (seen == key) {
            const std::string name = KeyName(key);
            reader.Fail(key_node, Child(name),
                        "expected each key once, got " +
                            (name == key ? std::string("it") : Describe(key_node)) + " twice");
          }
        }
        if (entry.second.IsNull())
          reader.empty_value_keys_.emplace_back(entry.second, key_node.Mark());
        entries_.emplace_back(key, entry.second);
      }
    }

    const YAML::Node& map() const { return map_; }
    std::string Child(const std::string& key) const {
      return path_.empty() ? key : path_ + "." + key;
    }
    const YAML::Node* Find(std::string_view key) const {
      for (const auto& [name, node] : entries_) {
        if (name == key) return &node;
      }
      return nullptr;
    }
    bool Has(std::string_view key) const { return Find(key) != nullptr; }
    const YAML::Node& Required(std::string_view key) const {
      const YAML::Node* node = Find(key);
      if (node == nullptr) {
        reader_.Fail(map_, Child(std::string(key)),
                     std::string("expected this required key, got ") +
                         (path_.empty() ? "a document" : "a map") + " without it");
      }
      return *node;
    }
    const std::vector<std::pair<std::string, YAML::Node>>& entries() const { return entries_; }

   private:
    const YamlReader& reader_;
    YAML::Node map_;
    std::string path_;
    std::vector<std::pair<std::string, YAML::Node>> entries_;
  };

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "expected a number, got " + Describe(node));
    double value = 0.0;
    // Quoted scalars are strings, even when their text looks like a number.
    if (node.Tag() == "!" || !YAML::convert<double>::decode(node, value)) {
      Fail(node, key, "expected a number, got " + Describe(node));
    }
    if (!std::isfinite(value)) Fail(node, key, "expected a finite number, got " + Describe(node));
    return value;
  }
  double Positive(const YAML::Node& node, const std::string& key) const {
    const double value = Number(node, key);
    if (!(value > 0.0)) Fail(node, key, "expected a number > 0, got " + Describe(node));
    return value;
  }
  double InRange(const YAML::Node& node, const std::string& key, const NumberRange& range) const {
    const double value = Number(node, key);
    if (!range.Contains(value)) {
      Fail(node, key, "expected a number in " + range.ToString() + ", got " + Describe(node));
    }
    return value;
  }
  // A whole number in [low, high].
  long long Integer(const YAML::Node& node, const std::string& key, long long low,
                    long long high) const {
    const double value = Number(node, key);
    if (value != std::floor(value) || value < static_cast<double>(low) ||
        value > static_cast<double>(high)) {
      Fail(node, key,
           "expected a whole number in [" + std::to_string(low) + ", " + std::to_string(high) +
               "], got " + Describe(node));
    }
    return static_cast<long long>(value);
  }
  std::string Text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) {
      Fail(node, key, "expected a non-empty string, got " + Describe(node));
    }
    return node.Scalar();
  }
  bool Boolean(const YAML::Node& node, const std::string& key) const {
    const std::string flag = node.IsScalar() ? node.Scalar() : "";
    if (flag != "true" && flag != "false") {
      Fail(node, key, "expected true or false, got " + Describe(node));
    }
    return flag == "true";
  }

  // Parses `text` as YAML; a syntax error fails with its place and key "(yaml)". A file holds
  // one document: a second one (after `---`) would otherwise be ignored without a word, and a
  // user who appended a scene or suite there would believe it ran.
  YAML::Node Load(const std::string& text) const {
    try {
      YAML::Node document = YAML::Load(text);
      // The parser is asked for one more document, once: YAML::LoadAll, which asks until there is
      // none, never returns on some malformed text (found by the scene parser's fuzz target).
      std::istringstream in(text);
      YAML::Parser parser(in);
      FirstNode second;
      parser.HandleNextDocument(second);  // the first document again
      second = FirstNode{};
      if (parser.HandleNextDocument(second) && second.found) {
        Fail(MarkOf(second.mark), "(document)",
             "expected one YAML document, got a second one (after '---') here");
      }
      return document;
    } catch (const YAML::Exception& e) {
      Fail(MarkOf(e.mark), "(yaml)", "expected valid YAML, got a syntax error: " + e.msg);
    }
  }

 private:
  // Where a document's first node (not a bare null) starts, from the parser's events.
  struct FirstNode : YAML::EventHandler {
    bool found = false;
    YAML::Mark mark;
    void Note(const YAML::Mark& at) {
      if (!found) mark = at;
      found = true;
    }
    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark& at, YAML::anchor_t) override { Note(at); }
    void OnScalar(const YAML::Mark& at, const std::string&, YAML::anchor_t,
                  const std::string&) override {
      Note(at);
    }
    void OnSequenceStart(const YAML::Mark& at, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {
      Note(at);
    }
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark& at, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {
      Note(at);
    }
    void OnMapEnd() override {}
  };

  std::string file_;
  // The empty values Fields has seen, with their keys' marks (MarkOf). Filled while parsing
  // through a const reader: a note on where things are, not part of what the reader reads.
  mutable std::vector<std::pair<YAML::Node, YAML::Mark>> empty_value_keys_;
};

}  // namespace oabench
