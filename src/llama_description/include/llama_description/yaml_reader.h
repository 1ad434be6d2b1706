#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "llama_description/status.h"

namespace llama_description {

/// Reads the keys of one YAML map for a loader, with one rule for every loader of the stack:
///  - a key the loader gives a default (optional()) may be omitted; a key without one (required())
///    must be present, or the error is "missing key 'x'";
///  - a key the loader does not read (finish()), a key given twice and a key that is not a plain
///    string are errors;
///  - a value of the wrong type or a number that is not finite is an error naming the key.
/// No exception escapes: every problem is a one-line Status prefixed with the context (the file,
/// or "file: footprint" for a nested map).
class YamlReader {
 public:
  /// Parses @p file, whose document must be a map (an empty file is an empty map); @p what names
  /// the expected content in the error ("a map of planner parameters").
  static Status open(const std::string& file, YamlReader* out, const std::string& what = "a map of parameters");
  /// The map @p node (an error unless it is one, or if a key is repeated or not a plain string).
  static Status of(const YAML::Node& node, const std::string& context, YamlReader* out);

  YamlReader() = default;

  // The value of @p key: double, int, bool, std::uint64_t, std::string or std::vector<double>.
  template <class T>
  Status required(const std::string& key, T* out) {
    if (!has(key)) return fail("missing key '" + key + "'");
    return read(key, out);
  }
  /// @p out keeps its value (the default) when the key is absent.
  template <class T>
  Status optional(const std::string& key, T* out) {
    return has(key) ? read(key, out) : Status::success();
  }
  /// An enumeration read as text and converted by @p parse, whose error names the allowed values.
  template <class E>
  Status optional(const std::string& key, E* out, Status (*parse)(const std::string&, E*)) {
    if (!has(key)) return Status::success();
    std::string text;
    LLAMA_RETURN_IF_ERROR(read(key, &text));
    const Status s = parse(text, out);
    return s.ok() ? s : fail(s.error);
  }
  /// The nested map at @p key as a reader whose context adds the key; @p present is false (and
  /// the reader empty) when the key is absent.
  Status child(const std::string& key, YamlReader* out, bool* present);
  /// The raw node at @p key (undefined, false, when absent), marked as read: for lists the loader
  /// walks itself.
  YAML::Node node(const std::string& key);

  bool has(const std::string& key) const { return keys_.count(key) > 0; }
  /// The map's keys in the file's order.
  const std::vector<std::string>& keys() const { return order_; }
  /// An error for the first key nothing read.
  Status finish() const;
  /// @p what prefixed with the context.
  Status fail(const std::string& what) const;
  const std::string& context() const { return context_; }

 private:
  void use(const std::string& key) { used_.insert(key); }
  Status read(const std::string& key, double* out);
  Status read(const std::string& key, int* out);
  Status read(const std::string& key, bool* out);
  Status read(const std::string& key, std::uint64_t* out);
  Status read(const std::string& key, std::string* out);
  Status read(const std::string& key, std::vector<double>* out);
  /// The scalar text of @p key (marked as read), or an error naming @p expected.
  Status scalar(const std::string& key, const char* expected, std::string* text);

  YAML::Node node_;
  std::string context_;
  std::set<std::string> keys_, used_;
  std::vector<std::string> order_;
};

}  // namespace llama_description
