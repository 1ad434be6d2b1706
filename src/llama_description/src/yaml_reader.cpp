#include "llama_description/yaml_reader.h"

#include <cmath>

#include "llama_description/files.h"

namespace llama_description {

Status YamlReader::open(const std::string& file, YamlReader* out, const std::string& what) {
  LLAMA_RETURN_IF_ERROR(refuseNonRegularFile(file));
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    return Status::failure(file + ": " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file: no keys
  if (!root.IsMap()) return Status::failure(file + ": expected " + what);
  return of(root, file, out);
}

Status YamlReader::of(const YAML::Node& node, const std::string& context, YamlReader* out) {
  YamlReader r;
  r.node_ = node;
  r.context_ = context;
  if (!node.IsMap()) return r.fail("expected a map");
  for (const auto& entry : node) {
    // yaml-cpp keeps both entries of a repeated key and answers lookups with the first.
    if (!entry.first.IsScalar()) return r.fail("a key is not a plain string");
    const std::string& key = entry.first.Scalar();
    if (!r.keys_.insert(key).second) return r.fail("duplicate key '" + key + "'");
    r.order_.push_back(key);
  }
  *out = std::move(r);
  return Status::success();
}

Status YamlReader::child(const std::string& key, YamlReader* out, bool* present) {
  use(key);
  *present = has(key);
  if (!*present) {
    *out = YamlReader();
    return Status::success();
  }
  if (!node_[key].IsMap()) return fail("'" + key + "' must be a map");
  return of(node_[key], context_.empty() ? key : context_ + ": " + key, out);
}

YAML::Node YamlReader::node(const std::string& key) {
  use(key);
  const YAML::Node& map = node_;  // the const lookup: an absent key is an undefined node, not inserted
  return map[key];
}

Status YamlReader::finish() const {
  for (const std::string& key : order_) {
    if (!used_.count(key)) return fail("unknown key '" + key + "'");
  }
  return Status::success();
}

Status YamlReader::fail(const std::string& what) const {
  return Status::failure(context_.empty() ? what : context_ + ": " + what);
}

Status YamlReader::scalar(const std::string& key, const char* expected, std::string* text) {
  use(key);
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) return fail("'" + key + "' must be " + expected);
  *text = n.Scalar();
  return Status::success();
}

namespace {

/// yaml-cpp's conversion of a scalar, without the exception of as<T>().
template <class T>
bool decode(const std::string& text, T* out) {
  return YAML::convert<T>::decode(YAML::Node(text), *out);
}

}  // namespace

Status YamlReader::read(const std::string& key, double* out) {
  std::string text;
  LLAMA_RETURN_IF_ERROR(scalar(key, "a number", &text));
  double v;
  if (!decode(text, &v)) return fail("'" + key + "' must be a number, got '" + text + "'");
  if (!std::isfinite(v)) return fail("'" + key + "' is not a finite number");
  *out = v;
  return Status::success();
}

Status YamlReader::read(const std::string& key, int* out) {
  std::string text;
  LLAMA_RETURN_IF_ERROR(scalar(key, "an integer", &text));
  if (!decode(text, out)) return fail("'" + key + "' must be an integer, got '" + text + "'");
  return Status::success();
}

Status YamlReader::read(const std::string& key, std::uint64_t* out) {
  std::string text;
  LLAMA_RETURN_IF_ERROR(scalar(key, "a non-negative integer", &text));
  if (text.empty() || text[0] == '-' || !decode(text, out)) {
    return fail("'" + key + "' must be a non-negative integer, got '" + text + "'");
  }
  return Status::success();
}

Status YamlReader::read(const std::string& key, bool* out) {
  std::string text;
  LLAMA_RETURN_IF_ERROR(scalar(key, "true or false", &text));
  if (!decode(text, out)) return fail("'" + key + "' must be true or false, got '" + text + "'");
  return Status::success();
}

Status YamlReader::read(const std::string& key, std::string* out) { return scalar(key, "a string", out); }

Status YamlReader::read(const std::string& key, std::vector<double>* out) {
  use(key);
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) return fail("'" + key + "' must be a list of numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v;
    if (!n[i].IsScalar() || !decode(n[i].Scalar(), &v)) {
      return fail("'" + key + "[" + std::to_string(i) + "]' must be a number");
    }
    if (!std::isfinite(v)) return fail("'" + key + "[" + std::to_string(i) + "]' is not a finite number");
    values.push_back(v);
  }
  *out = std::move(values);
  return Status::success();
}

}  // namespace llama_description
